#include "VrduinoLineWriter.h"

#include <string.h>

namespace {

const uint32_t kPow10[LineWriter::kMaxDecimals + 1] = {
    1u, 10u, 100u, 1000u, 10000u, 100000u, 1000000u, 10000000u, 100000000u, 1000000000u};

// Writes the decimal digits of v into the end of tmp (which must hold 20 chars); returns where
// they start. Uses 32-bit division whenever the value allows (the Cortex-M4 divides 32-bit words
// in hardware, 64-bit ones in a library routine).
char* digits64(uint64_t v, char* end) {
  char* p = end;
  while (v > 0xFFFFFFFFull) {
    const uint64_t q = v / 1000000000u;
    uint32_t chunk = static_cast<uint32_t>(v - q * 1000000000u);
    for (int i = 0; i < 9; ++i) {
      *--p = static_cast<char>('0' + chunk % 10u);
      chunk /= 10u;
    }
    v = q;
  }
  uint32_t w = static_cast<uint32_t>(v);
  do {
    *--p = static_cast<char>('0' + w % 10u);
    w /= 10u;
  } while (w != 0);
  return p;
}

// Decimal digits of m · 2^shift (m < 2^24, shift ≤ 104: below 2^128) into the end of tmp
// (which must hold 40 chars). Only floats ≥ 2^64 take this path.
char* digitsBig(uint32_t m, int shift, char* end) {
  uint32_t word[4] = {0, 0, 0, 0};  // little-endian 128-bit integer
  const int wordIndex = shift / 32;
  const int bit = shift % 32;
  const uint64_t wide = static_cast<uint64_t>(m) << bit;
  word[wordIndex] = static_cast<uint32_t>(wide);
  if (wordIndex + 1 < 4) word[wordIndex + 1] = static_cast<uint32_t>(wide >> 32);
  char* p = end;
  bool nonZero = true;
  while (nonZero) {
    // Divide the 128-bit number by 10^9, keeping the remainder: 9 more digits.
    uint64_t rem = 0;
    nonZero = false;
    for (int i = 3; i >= 0; --i) {
      const uint64_t cur = (rem << 32) | word[i];
      word[i] = static_cast<uint32_t>(cur / 1000000000u);
      rem = cur % 1000000000u;
      if (word[i] != 0) nonZero = true;
    }
    uint32_t chunk = static_cast<uint32_t>(rem);
    for (int i = 0; i < 9; ++i) {
      *--p = static_cast<char>('0' + chunk % 10u);
      chunk /= 10u;
    }
  }
  while (*p == '0' && p + 1 < end) ++p;  // the last chunk's leading zeros
  return p;
}

}  // namespace

const int LineWriter::kMaxDecimals;
const size_t LineWriter::kMaxNumberChars;

LineWriter::LineWriter(char* buffer, size_t capacity) : buf(buffer), cap(capacity), len(0), overflow(false) {
  if (cap > 0) buf[0] = '\0';
}

void LineWriter::put(const char* s, size_t n) {
  if (overflow) return;
  if (cap == 0 || n > cap - 1 - len) {
    overflow = true;
    if (cap > 0) buf[0] = '\0';
    len = 0;
    return;
  }
  memcpy(buf + len, s, n);
  len += n;
  buf[len] = '\0';
}

LineWriter& LineWriter::text(const char* s) {
  put(s, strlen(s));
  return *this;
}

LineWriter& LineWriter::character(char c) {
  put(&c, 1);
  return *this;
}

LineWriter& LineWriter::unsignedInt(uint32_t v) {
  char tmp[20];
  char* end = tmp + sizeof tmp;
  const char* start = digits64(v, end);
  put(start, static_cast<size_t>(end - start));
  return *this;
}

LineWriter& LineWriter::hexByte(uint8_t v) {
  static const char kHex[] = "0123456789ABCDEF";
  const char two[2] = {kHex[v >> 4], kHex[v & 0x0F]};
  put(two, 2);
  return *this;
}

LineWriter& LineWriter::fixed(Scalar v, int decimals) {
  if (decimals < 0) decimals = 0;
  if (decimals > kMaxDecimals) decimals = kMaxDecimals;

  uint32_t bits;
  memcpy(&bits, &v, sizeof bits);
  const bool negative = (bits >> 31) != 0;
  const uint32_t exponentBits = (bits >> 23) & 0xFFu;
  const uint32_t fraction = bits & 0x7FFFFFu;
  if (exponentBits == 0xFFu) {
    if (fraction != 0) return text("nan");
    return text(negative ? "-inf" : "inf");
  }
  // |v| = m · 2^e exactly.
  const uint32_t m = exponentBits == 0 ? fraction : (fraction | 0x800000u);
  const int e = exponentBits == 0 ? -149 : static_cast<int>(exponentBits) - 150;

  char tmp[kMaxNumberChars + 8];
  char* const end = tmp + sizeof tmp;
  char* p = end;
  bool zero;
  if (e >= 0) {
    // An integer: the decimals are all zeros.
    for (int i = 0; i < decimals; ++i) *--p = '0';
    if (decimals > 0) *--p = '.';
    zero = (m == 0);
    p = e <= 40 ? digits64(static_cast<uint64_t>(m) << e, p) : digitsBig(m, e, p);
  } else {
    // round(m · 10^d / 2^s), ties away from zero; m · 10^9 < 2^54 fits 64 bits.
    const int s = -e;
    const uint64_t scaled = static_cast<uint64_t>(m) * kPow10[decimals];
    uint64_t q = 0;
    if (s < 64) {
      q = scaled >> s;
      const uint64_t remainder = scaled & ((static_cast<uint64_t>(1) << s) - 1u);
      if (remainder >= (static_cast<uint64_t>(1) << (s - 1))) ++q;
    }  // else scaled < 2^54 < half of 2^s: rounds to 0
    zero = (q == 0);
    uint64_t integerPart;
    if (q <= 0xFFFFFFFFull) {
      const uint32_t q32 = static_cast<uint32_t>(q);
      integerPart = q32 / kPow10[decimals];
      uint32_t frac = q32 - static_cast<uint32_t>(integerPart) * kPow10[decimals];
      for (int i = 0; i < decimals; ++i) {
        *--p = static_cast<char>('0' + frac % 10u);
        frac /= 10u;
      }
    } else {
      integerPart = q / kPow10[decimals];
      uint32_t frac = static_cast<uint32_t>(q - integerPart * kPow10[decimals]);
      for (int i = 0; i < decimals; ++i) {
        *--p = static_cast<char>('0' + frac % 10u);
        frac /= 10u;
      }
    }
    if (decimals > 0) *--p = '.';
    p = digits64(integerPart, p);
  }
  if (negative && !zero) *--p = '-';
  put(p, static_cast<size_t>(end - p));
  return *this;
}

size_t LineWriter::finishLine() {
  character('\n');
  return overflow ? 0 : len;
}

size_t formatFixed(char* buf, size_t capacity, Scalar v, int decimals) {
  LineWriter w(buf, capacity);
  w.fixed(v, decimals);
  return w.overflowed() ? 0 : w.length();
}
