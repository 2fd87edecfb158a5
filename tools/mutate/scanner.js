'use strict';
// The source scanner: splits C/C++ or JavaScript text into tokens and tells code from what is not
// code. Only 'ident', 'number' and 'punct' tokens are code the operators may change; comments,
// string/char/template text, regular expressions and preprocessor lines (#include, #define, #if...)
// are tokens of their own kinds, so no operator ever looks inside them. The code of a template
// literal's ${...} is scanned as code.

const PUNCTS = [
  '>>>=', '...', '<<=', '>>=', '>>>', '===', '!==', '**=', '<=>', '->*', '&&=', '||=', '??=',
  '=>', '==', '!=', '<=', '>=', '&&', '||', '++', '--', '+=', '-=', '*=', '/=', '%=', '&=', '|=',
  '^=', '<<', '>>', '->', '::', '**', '??', '?.',
];
const C_STRING_PREFIXES = new Set(['L', 'u', 'U', 'u8', 'R', 'LR', 'uR', 'UR', 'u8R']);

const isIdentStart = (c) => /[A-Za-z_$]/.test(c);
const isIdentPart = (c) => /[\w$]/.test(c);
const isDigit = (c) => c >= '0' && c <= '9';

// Keywords after which a '/' starts a regular expression (JavaScript) and a '+', '-', '*' is unary.
const NOT_OPERAND_KEYWORDS = new Set([
  'return', 'typeof', 'instanceof', 'in', 'of', 'new', 'delete', 'void', 'throw', 'case', 'do',
  'else', 'yield', 'await', 'sizeof', 'operator', 'template', 'co_return', 'co_yield', 'export',
  'import', 'default', 'extends',
]);

// A token after which an expression has ended, so that what follows is a binary operator.
function endsOperand(tok) {
  if (!tok) return false;
  if (tok.kind === 'number' || tok.kind === 'string' || tok.kind === 'template' || tok.kind === 'regex') return true;
  if (tok.kind === 'ident') return !NOT_OPERAND_KEYWORDS.has(tok.text);
  return tok.kind === 'punct' && (tok.text === ')' || tok.text === ']');
}

function scan(text, lang) {
  const tokens = [];
  let i = 0;
  const lastCode = () => {
    for (let k = tokens.length - 1; k >= 0; k--) if (tokens[k].kind !== 'comment') return tokens[k];
    return null;
  };
  const push = (kind, start, end) => tokens.push({ kind, text: text.slice(start, end), start, end });
  const atLineStart = (pos) => {
    for (let k = pos - 1; k >= 0 && text[k] !== '\n'; k--) if (text[k] !== ' ' && text[k] !== '\t') return false;
    return true;
  };

  function quoted(start, quote) { // from the opening quote; returns the end (past the closing one)
    let k = start + 1;
    while (k < text.length && text[k] !== quote && text[k] !== '\n') k += text[k] === '\\' ? 2 : 1;
    return Math.min(k + 1, text.length);
  }

  function rawString(start) { // start at R"delim( ... )delim"
    const open = text.indexOf('(', start);
    const delim = text.slice(start + 2, open);
    const close = text.indexOf(')' + delim + '"', open);
    return close < 0 ? text.length : close + delim.length + 2;
  }

  function regex(start) {
    let k = start + 1;
    let inClass = false;
    while (k < text.length && text[k] !== '\n') {
      const c = text[k];
      if (c === '\\') { k += 2; continue; }
      if (c === '[') inClass = true;
      else if (c === ']') inClass = false;
      else if (c === '/' && !inClass) break;
      k++;
    }
    k++;
    while (k < text.length && /[a-z]/.test(text[k])) k++;
    return k;
  }

  function number(start) {
    const hex = /^0[xX]/.test(text.slice(start, start + 2));
    let k = start;
    while (k < text.length) {
      const c = text[k];
      if (isIdentPart(c) || c === '.') k++;
      else if ((c === '+' || c === '-') && (hex ? /[pP]/ : /[eE]/).test(text[k - 1])) k++;
      else if (c === "'" && lang === 'c' && k + 1 < text.length && /[0-9a-fA-F]/.test(text[k + 1])) k++;
      else break;
    }
    return k;
  }

  // Scans code from i; with inTemplate, stops after the '}' that closes a template's '${'.
  function code(inTemplate) {
    let depth = 0;
    while (i < text.length) {
      const c = text[i];
      const two = text.slice(i, i + 2);
      if (c === ' ' || c === '\t' || c === '\n' || c === '\r') { i++; continue; }
      if (two === '//') { const e = text.indexOf('\n', i); const end = e < 0 ? text.length : e; push('comment', i, end); i = end; continue; }
      if (two === '/*') { const e = text.indexOf('*/', i + 2); const end = e < 0 ? text.length : e + 2; push('comment', i, end); i = end; continue; }
      if (lang === 'c' && c === '#' && atLineStart(i)) {
        let k = i;
        while (k < text.length && text[k] !== '\n') k += text[k] === '\\' ? 2 : 1;
        push('preproc', i, k); i = k; continue;
      }
      if (c === '"' || (c === "'" && lang === 'c')) { const end = quoted(i, c); push('string', i, end); i = end; continue; }
      if (lang === 'js' && c === "'") { const end = quoted(i, c); push('string', i, end); i = end; continue; }
      if (lang === 'js' && c === '`') { template(); continue; }
      if (isDigit(c) || (c === '.' && isDigit(text[i + 1] || ''))) { const end = number(i); push('number', i, end); i = end; continue; }
      if (isIdentStart(c)) {
        let k = i + 1;
        while (k < text.length && isIdentPart(text[k])) k++;
        const word = text.slice(i, k);
        if (lang === 'c' && C_STRING_PREFIXES.has(word) && (text[k] === '"' || text[k] === "'")) {
          const end = word.endsWith('R') && text[k] === '"' ? rawString(k - 1) : quoted(k, text[k]);
          push('string', i, end); i = end; continue;
        }
        push('ident', i, k); i = k; continue;
      }
      if (lang === 'js' && c === '/' && !endsOperand(lastCode()) && !(lastCode() && lastCode().text === '}')) {
        const end = regex(i); push('regex', i, end); i = end; continue;
      }
      if (c === '{') depth++;
      if (c === '}') {
        if (inTemplate && depth === 0) { i++; return; }
        depth--;
      }
      const p = PUNCTS.find((s) => text.startsWith(s, i)) || c;
      push('punct', i, i + p.length);
      i += p.length;
    }
  }

  function template() { // at the opening backquote
    let start = i;
    i++;
    while (i < text.length && text[i] !== '`') {
      if (text[i] === '\\') { i += 2; continue; }
      if (text.startsWith('${', i)) {
        push('template', start, i + 2);
        i += 2;
        code(true);
        start = i - 1;
        continue;
      }
      i++;
    }
    i = Math.min(i + 1, text.length);
    push('template', start, i);
  }

  code(false);
  return tokens;
}

// 1-based line and column of a position.
function lineStarts(text) {
  const starts = [0];
  for (let k = 0; k < text.length; k++) if (text[k] === '\n') starts.push(k + 1);
  return starts;
}
function locate(starts, pos) {
  let lo = 0;
  let hi = starts.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (starts[mid] <= pos) lo = mid; else hi = mid - 1;
  }
  return { line: lo + 1, column: pos - starts[lo] + 1 };
}

function languageOf(file) {
  if (/\.(m|c)?js$/.test(file)) return 'js';
  if (/\.(c|cc|cpp|cxx|h|hh|hpp|hxx|ino)$/.test(file)) return 'c';
  return null;
}

module.exports = { scan, endsOperand, lineStarts, locate, languageOf, NOT_OPERAND_KEYWORDS };
