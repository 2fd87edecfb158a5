'use strict';
// The scanner and the operators, in-process: what is code and what is not, and what each
// operator writes. (The other test files run the real scripts/mutate.)

const test = require('node:test');
const assert = require('node:assert');
const { scan } = require('../scanner');
const { numberMutation } = require('../operators');
const { fileMutants } = require('../mutants');

const mutantsOf = (text, lang) => fileMutants({ path: 'x', lang, text, ranges: null })
  .map((m) => `${m.line}:${m.column} ${m.operator} ${m.original} -> ${m.replacement}`);

test('JavaScript: comments, strings, template text, regexes and imports give no mutant', () => {
  const text = [
    "import { a } from './a.js';",
    "export { b } from './b.js';",
    '// x < 1 && y',
    '/* 2 * 3 */',
    "const s = 'a < b' + \"1 - 2\";",
    'const t = `x > ${n * 2} || y`;',
    'const r = /a+b*[<>]\\/c/g.test(q);',
    'const d = q / 2;',
  ].join('\n');
  assert.deepStrictEqual(mutantsOf(text, 'js'), [
    '5:19 arithmetic + -> -',
    '6:20 arithmetic * -> /',
    '6:22 integer 2 -> 3',
    '8:13 arithmetic / -> *',
    '8:15 integer 2 -> 3',
  ]);
  assert.deepStrictEqual(scan("a / b / c; x = /re/;", 'js').map((t) => t.kind),
    ['ident', 'punct', 'ident', 'punct', 'ident', 'punct', 'ident', 'punct', 'regex', 'punct']);
});

test('C++: #include/#define lines, strings, raw strings and char literals give no mutant', () => {
  const text = [
    '#include <vector>',
    '#define LIMIT (1 + 2)',
    'const char *s = "a < b", c = \'<\';',
    'auto r = R"x(1 + ")" 2)x";',
    'int y = a + b;',
  ].join('\n');
  assert.deepStrictEqual(mutantsOf(text, 'c'), ['5:11 arithmetic + -> -']);
});

test('literals: 0 <-> 1, n -> n+1, x.y -> 2 x.y, one bit of a mask', () => {
  const cases = { 0: '1', 1: '0', 41: '42', '100UL': '101UL', '0.5': '1.0', '1.5f': '3.0f', '0.0f': '1.0f', '1e-3': '0.002',
    '0x03': '0x07', '0xFF': '0xFE', '0x80u': '0x81u', '0b101': '0b111', '3n': '4n' };
  for (const [from, to] of Object.entries(cases)) assert.strictEqual(numberMutation(from).replacement, to, from);
  assert.strictEqual(numberMutation('0755'), null, 'octal is left alone');
});

test('statements: expression statements are deleted, declarations are not; returns are negated', () => {
  const text = [
    'void f() {',
    '  float x = 1;',
    '  std::vector<int> v;',
    '  Foo foo(2);',
    '  obj.set(3);',
    '  x += 2;',
    '  if (x) g();',
    '  return x > 1;',
    '}',
  ].join('\n');
  const statementMutants = mutantsOf(text, 'c').filter((m) => / (delete-statement|negate-return) /.test(m));
  assert.deepStrictEqual(statementMutants, [
    '5:3 delete-statement obj.set(3); -> ',
    '6:3 delete-statement x += 2; -> ',
    '7:10 delete-statement g(); -> {}',
    '8:10 negate-return x > 1 -> !(x > 1)',
  ]);
});

test('booleans, && and ||, an operator after a postfix -- or a comment, and one at a line start in C++', () => {
  assert.deepStrictEqual(mutantsOf('x = a-- > b /* c */ || !true && false;', 'js'), [
    '1:1 delete-statement x = a-- > b /* c */ || !true && false; -> ',
    '1:6 arithmetic -- -> ++',
    '1:9 relational > -> >=',
    '1:21 logical || -> &&',
    '1:25 boolean true -> false',
    '1:30 logical && -> ||',
    '1:33 boolean false -> true',
  ]);
  assert.deepStrictEqual(mutantsOf('y = f(a /* c */ + b,\n      c\n      - d);', 'c').slice(1), [
    '1:17 arithmetic + -> -',
    '3:7 arithmetic - -> +',
  ]);
  // A unary minus is not arithmetic; a line end of a CRLF file is white space.
  assert.deepStrictEqual(mutantsOf('y = g(-x) + h[-1];', 'js').slice(1), ['1:11 arithmetic + -> -', '1:16 integer 1 -> 0']);
  assert.deepStrictEqual(mutantsOf('y = a +\r\n  b;', 'c').slice(1), ['1:7 arithmetic + -> -']);
  assert.deepStrictEqual(mutantsOf('y = a\t*\tb;', 'c').slice(1), ['1:7 arithmetic * -> /']);
  // The very first token is an operand too.
  assert.deepStrictEqual(mutantsOf('a + b;', 'js'), ['1:3 arithmetic + -> -']);
});

test('C++: no return of *this or of a constructed object is negated (it would only fail to build)', () => {
  const text = 'Q& f() { return *this; }\nQ g() const { return Q(1, 2); }\nbool h() { return Q(1) == b; }';
  assert.deepStrictEqual(mutantsOf(text, 'c').filter((m) => m.includes('negate-return')), ['3:19 negate-return Q(1) == b -> !(Q(1) == b)']);
});
