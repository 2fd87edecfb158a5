'use strict';
// The mutation operators that change one token: relational flips, arithmetic, && <-> ||,
// true <-> false, and literal changes (integers, floats, hex/binary bit masks). Each returns the
// replacement text of one token, or nothing where the token is not a place for that operator.

const { endsOperand } = require('./scanner');

const RELATIONAL = { '<': '<=', '<=': '<', '>': '>=', '>=': '>', '==': '!=', '!=': '==', '===': '!==', '!==': '===' };
const ARITHMETIC = { '+': '-', '-': '+', '*': '/', '/': '*', '+=': '-=', '-=': '+=', '*=': '/=', '/=': '*=', '++': '--', '--': '++' };
const LOGICAL = { '&&': '||', '||': '&&' };
const BOOLEAN = { true: 'false', false: 'true' };
// Written only between two operands; in C/C++ also only with white space on both sides, which
// leaves alone templates (std::array<float, 3>), pointers (float* p) and references (T&& x).
const BINARY_ONLY = new Set(['<', '>', '<=', '>=', '+', '-', '*', '/', '&&', '||']);

function isSpace(c) { return c === ' ' || c === '\t' || c === '\n' || c === '\r'; }

function binaryPlace(tokens, k, text, lang) {
  const tok = tokens[k];
  const before = (j) => { while (j >= 0 && tokens[j].kind === 'comment') j--; return j; };
  let j = before(k - 1);
  // A postfix ++/-- (n-- > 0) ends an operand too.
  if (j >= 0 && tokens[j].kind === 'punct' && (tokens[j].text === '++' || tokens[j].text === '--')) j = before(j - 1);
  if (j < 0 || !endsOperand(tokens[j])) return false;
  if (lang === 'c') return isSpace(text[tok.start - 1] || '') && isSpace(text[tok.end] || '');
  return true;
}

// Integer: 0 -> 1, 1 -> 0, n -> n+1. Float: x.y -> 2 * x.y (0.0 -> 1.0). Hex or binary: flips
// the lowest clear bit within the written digits (0x03 -> 0x07), or bit 0 when all are set.
function numberMutation(text) {
  const plain = text.replace(/['_]/g, '');
  let m = /^(0[xX])([0-9a-fA-F]+)([uUlLzZn]*)$/.exec(plain);
  if (m) return { operator: 'bitmask', replacement: flipBit(m[1], m[2], 16, 4) + m[3] };
  m = /^(0[bB])([01]+)([uUlLzZn]*)$/.exec(plain);
  if (m) return { operator: 'bitmask', replacement: flipBit(m[1], m[2], 2, 1) + m[3] };
  m = /^([0-9]+)([uUlLzZn]*)$/.exec(plain);
  if (m) {
    if (m[1].length > 1 && m[1][0] === '0') return null; // octal
    const v = BigInt(m[1]);
    const r = v === 0n ? 1n : v === 1n ? 0n : v + 1n;
    return { operator: 'integer', replacement: r.toString() + m[2] };
  }
  m = /^((?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?)([fFlL]?)$/.exec(plain);
  if (m && /[.eE]/.test(m[1])) {
    const v = Number(m[1]);
    const r = v === 0 ? 1 : v * 2;
    if (!Number.isFinite(r)) return null;
    let s = String(r);
    if (!/[.eE]/.test(s)) s += '.0';
    return { operator: 'float', replacement: s + m[2] };
  }
  return null;
}

function flipBit(prefix, digits, base, bitsPerDigit) {
  const width = digits.length * bitsPerDigit;
  const v = BigInt('0' + prefix[1].toLowerCase() + digits);
  let bit = 0;
  while (bit < width && (v >> BigInt(bit)) & 1n) bit++;
  const r = bit < width ? v | (1n << BigInt(bit)) : v ^ 1n;
  let out = r.toString(base).padStart(digits.length, '0');
  if (/[A-F]/.test(digits)) out = out.toUpperCase();
  return prefix + out;
}

// Every one-token mutant of a scanned file: { start, end, operator, replacement }.
function tokenMutants(tokens, text, lang) {
  const out = [];
  tokens.forEach((tok, k) => {
    const add = (operator, replacement) => out.push({ start: tok.start, end: tok.end, operator, replacement });
    if (tok.kind === 'number') {
      const m = numberMutation(tok.text);
      if (m) add(m.operator, m.replacement);
      return;
    }
    if (tok.kind === 'ident') {
      if (tok.text in BOOLEAN) add('boolean', BOOLEAN[tok.text]);
      return;
    }
    if (tok.kind !== 'punct') return;
    const t = tok.text;
    if (BINARY_ONLY.has(t) && !binaryPlace(tokens, k, text, lang)) return;
    if (t in RELATIONAL && (lang === 'js' || (t !== '===' && t !== '!=='))) add('relational', RELATIONAL[t]);
    else if (t in ARITHMETIC) add('arithmetic', ARITHMETIC[t]);
    else if (t in LOGICAL) add('logical', LOGICAL[t]);
  });
  return out;
}

module.exports = { tokenMutants, numberMutation };
