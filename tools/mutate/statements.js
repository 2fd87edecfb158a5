'use strict';
// The mutation operators that change a whole statement: deleting an expression statement
// (a call, an assignment, an increment) and negating what a `return` returns. Also finds the
// JavaScript import/re-export statements, which no operator touches.

const ASSIGN = new Set(['=', '+=', '-=', '*=', '/=', '%=', '&=', '|=', '^=', '<<=', '>>=', '>>>=', '**=', '&&=', '||=', '??=', '++', '--']);

// A '{' after one of these opens a block (if (...) {, else {, a function body); after anything else
// (=, (, =>, a name) it is part of an expression (an object literal, an arrow function's body)
// and the statement around it goes on after its '}'.
const BLOCK_AFTER_PUNCT = new Set([')', ';', '{', '}', ':']);
const BLOCK_AFTER_WORD = new Set(['else', 'do', 'try', 'finally', 'const', 'override', 'noexcept', 'final']);

// Statements start after ';', a block's '{' or '}', when the innermost open bracket is a brace (or
// none): the ';' of a for (;;) header does not start one. Yields [first, last] token indexes, last
// being the ';'.
function statements(tokens) {
  const out = [];
  const open = []; // { text, first (of the statement around it), block }
  let first = 0;
  let prev = null;
  for (let k = 0; k < tokens.length; k++) {
    const t = tokens[k];
    if (t.kind === 'comment' || t.kind === 'preproc') { if (first === k) first = k + 1; continue; }
    const inBraces = open.length === 0 || open[open.length - 1].text === '{';
    if (t.kind === 'punct' && (t.text === '(' || t.text === '[')) open.push({ text: t.text, first });
    else if (t.kind === 'punct' && t.text === '{') {
      const block = inBraces && (!prev || (prev.kind === 'punct' ? BLOCK_AFTER_PUNCT.has(prev.text) : prev.kind === 'ident' && BLOCK_AFTER_WORD.has(prev.text)));
      open.push({ text: '{', first, block });
      first = k + 1;
    } else if (t.kind === 'punct' && (t.text === ')' || t.text === ']')) open.pop();
    else if (t.kind === 'punct' && t.text === '}') {
      const o = open.pop();
      first = !o || o.block ? k + 1 : o.first;
    } else if (t.kind === 'punct' && t.text === ';' && inBraces) {
      out.push([first, k]);
      first = k + 1;
    }
    prev = t;
  }
  return out;
}

// Skips a leading `case X:`, `default:`, `else`, `if (...)`, `while (...)`, `for (...)` so that
// `case 1: f();` is seen as `f();` and `if (x < lo) return lo;` as `return lo;`.
function skipLabels(tokens, k, last) {
  for (;;) {
    const t = tokens[k];
    if (t.kind === 'ident' && t.text === 'else') { k++; continue; }
    if (t.kind === 'ident' && /^(if|while|for)$/.test(t.text) && tokens[k + 1] && tokens[k + 1].text === '(') {
      k = closing(tokens, k + 1) + 1;
      if (k >= last) return last;
      continue;
    }
    if (t.kind === 'ident' && (t.text === 'case' || t.text === 'default')) {
      let j = k + 1;
      while (j < last && !(tokens[j].kind === 'punct' && tokens[j].text === ':')) j++;
      if (j >= last) return k;
      k = j + 1;
      continue;
    }
    return k;
  }
}

function closing(tokens, k) { // index of the bracket that closes tokens[k]
  let depth = 0;
  for (let j = k; j < tokens.length; j++) {
    const t = tokens[j];
    if (t.kind !== 'punct') continue;
    if (t.text === '(' || t.text === '[' || t.text === '{') depth++;
    else if (t.text === ')' || t.text === ']' || t.text === '}') if (--depth === 0) return j;
  }
  return tokens.length - 1;
}

// An expression statement: a chain a.b->c::d[i](x) followed by an assignment, ++/-- or, when the
// chain ends in a call, the ';'. A declaration (float x = 1; Foo f(2); std::vector<int> v;) has
// two names in a row or a '<', so it is not one.
function isExpressionStatement(tokens, k, last) {
  let j = k;
  const t0 = tokens[j];
  if (t0.kind === 'punct' && (t0.text === '++' || t0.text === '--' || t0.text === '*')) return tokens[j + 1] && tokens[j + 1].kind === 'ident';
  if (t0.kind !== 'ident') return false;
  if (/^(return|break|continue|goto|const|let|var|static|using|typedef|namespace|throw|delete|new|auto|struct|class|enum|union|friend|public|private|protected|import|export|extern|inline|constexpr|virtual|template|function|async|await|yield|if|while|for|do|switch|try|catch|sizeof)$/.test(t0.text)) return false;
  j++;
  let endedInCall = false;
  while (j < last) {
    const t = tokens[j];
    if (t.kind !== 'punct') return false;
    if (t.text === '.' || t.text === '->' || t.text === '::' || t.text === '?.') {
      if (!tokens[j + 1] || tokens[j + 1].kind !== 'ident') return false;
      j += 2; endedInCall = false; continue;
    }
    if (t.text === '(' || t.text === '[') { endedInCall = t.text === '('; j = closing(tokens, j) + 1; continue; }
    return ASSIGN.has(t.text);
  }
  return endedInCall;
}

function statementMutants(tokens, text, lang) {
  const out = [];
  for (const [first, last] of statements(tokens)) {
    if (first >= last) continue;
    const k = skipLabels(tokens, first, last);
    if (k >= last) continue;
    const t = tokens[k];
    if (t.kind === 'ident' && t.text === 'return') {
      if (k + 1 >= last) continue;
      const a = tokens[k + 1];
      const b = tokens[last - 1];
      if (k + 2 === last && a.kind === 'ident' && (a.text === 'true' || a.text === 'false')) continue; // the boolean operator's
      if (a.kind === 'punct' && a.text === '{') continue;
      const expr = text.slice(a.start, b.end);
      // C++: *this and a constructed object (Quaternion(...), Vec{...}: a capitalised name, as the
      // project names types) have no operator!; such a mutant would only cost a failing build.
      if (lang === 'c' && (expr === '*this' || /^[A-Z]\w*\s*[({]/.test(expr) && closing(tokens, k + 2) === last - 1)) continue;
      out.push({ start: a.start, end: b.end, operator: 'negate-return', replacement: `!(${expr})` });
    } else if (isExpressionStatement(tokens, k, last)) {
      // The body of an if/for/while/else without braces becomes {} (an empty ';' body is a warning in C++).
      out.push({ start: t.start, end: tokens[last].end, operator: 'delete-statement', replacement: k === first ? '' : '{}' });
    }
  }
  return out;
}

// Position ranges [start, end) of `import ... ;` / `export ... from '...';` statements (JavaScript).
function importRanges(tokens) {
  const out = [];
  for (const [first, last] of statements(tokens)) {
    const t = tokens[first];
    if (!t || t.kind !== 'ident') continue;
    const next = tokens[first + 1];
    const isImport = t.text === 'import' && next && !(next.kind === 'punct' && (next.text === '(' || next.text === '.'));
    const isReexport = t.text === 'export' && next && next.kind === 'punct' && (next.text === '{' || next.text === '*') &&
      tokens.slice(first, last).some((x) => x.kind === 'ident' && x.text === 'from');
    if (isImport || isReexport) out.push([t.start, tokens[last].end]);
  }
  return out;
}

module.exports = { statementMutants, importRanges, statements };
