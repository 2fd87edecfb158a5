// Builds one text line in a caller-provided buffer: labels, integers and fixed-point numbers.
//
// Numbers are formatted with integer arithmetic on the float's bits (no printf, no float
// division, no double, no heap), so the result is the exact decimal value of the float rounded to
// the requested number of decimals:
//   - rounding is to nearest, ties away from zero (0.0625 at 3 decimals → "0.063", −0.0625 → "-0.063");
//   - a value that rounds to zero prints without a sign: −0.0f and −0.0004 at 3 decimals → "0.000";
//   - any finite float prints in full, however large (3.4e38 prints all 39 integer digits);
//   - NaN prints as "nan" (never signed), ±infinity as "inf" / "-inf".
#ifndef VRDUINO_LINE_WRITER_H
#define VRDUINO_LINE_WRITER_H

#include <stddef.h>
#include <stdint.h>

#include "VrduinoScalar.h"

class LineWriter {
 public:
  // Most decimals fixed() accepts; more are treated as this many.
  static const int kMaxDecimals = 9;
  // Longest text fixed(v, d) can write: a sign, 39 integer digits (FLT_MAX), the point, d digits.
  static constexpr size_t maxNumberChars(int decimals) { return 1 + 39 + 1 + static_cast<size_t>(decimals); }
  static const size_t kMaxNumberChars = 1 + 39 + 1 + kMaxDecimals;

  // Writes into buf[0 .. capacity−1]; the text is always NUL-terminated (capacity ≥ 1).
  LineWriter(char* buf, size_t capacity);

  LineWriter& text(const char* s);
  LineWriter& character(char c);
  LineWriter& space() { return character(' '); }
  LineWriter& unsignedInt(uint32_t v);
  LineWriter& hexByte(uint8_t v);                  // two upper-case hex digits, e.g. "0A"
  LineWriter& fixed(Scalar v, int decimals);       // see the rules at the top of this file

  // Ends the line with '\n'. Returns its length in characters (without the NUL), or 0 when it did
  // not fit the buffer: the buffer then holds an empty string, never a truncated line.
  size_t finishLine();

  size_t length() const { return len; }
  bool overflowed() const { return overflow; }
  const char* c_str() const { return buf; }

 private:
  void put(const char* s, size_t n);

  char* buf;
  size_t cap;
  size_t len;
  bool overflow;
};

// The same number rules for a single number, NUL-terminated; returns its length, or 0 when it did
// not fit (capacity must be > the length; kMaxNumberChars + 1 always suffices).
size_t formatFixed(char* buf, size_t capacity, Scalar v, int decimals);

#endif
