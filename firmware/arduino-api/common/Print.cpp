// Number formatting of the Print stand-in, shared by the target and the host implementations.
#include "Print.h"

#include <stdarg.h>
#include <stdio.h>

size_t Print::write(const uint8_t* buffer, size_t size) {
  size_t n = 0;
  while (size--) {
    if (write(*buffer++) == 0) break;
    ++n;
  }
  return n;
}

size_t Print::print(long n) {
  if (n < 0) return printNumber(0UL - static_cast<unsigned long>(n), 10, true);
  return printNumber(static_cast<unsigned long>(n), 10, false);
}

size_t Print::print(long long n) {
  if (n < 0) return printNumber64(0ULL - static_cast<unsigned long long>(n), 10, true);
  return printNumber64(static_cast<unsigned long long>(n), 10, false);
}

size_t Print::println() {
  const uint8_t crlf[2] = {'\r', '\n'};
  return write(crlf, 2);
}

size_t Print::printNumber(unsigned long n, uint8_t base, bool negative) {
  return printNumber64(n, base, negative);
}

size_t Print::printNumber64(unsigned long long n, uint8_t base, bool negative) {
  if (base < 2) base = 10;
  char buf[66];
  char* p = buf + sizeof(buf);
  do {
    const unsigned digit = static_cast<unsigned>(n % base);
    *--p = static_cast<char>(digit < 10 ? '0' + digit : 'A' + digit - 10);
    n /= base;
  } while (n != 0);
  if (negative) *--p = '-';
  return write(reinterpret_cast<const uint8_t*>(p), static_cast<size_t>(buf + sizeof(buf) - p));
}

// Like the real core: round half away from zero at `digits` decimals, then integer part and digits.
// Double constants are built from integers: -fsingle-precision-constant makes 10.0 a float.
size_t Print::printFloat(double number, int digits) {
  const double kZero = 0, kHalf = static_cast<double>(1) / 2, kTen = 10, kMax = 4294967040U;
  if (number != number) return write("nan");
  if (number > kMax) return write("ovf");
  if (number < -kMax) return write("-ovf");
  if (digits < 0) digits = 0;
  if (digits > 15) digits = 15;
  size_t n = 0;
  bool negative = number < kZero;
  if (negative) number = -number;
  double rounding = kHalf;
  for (int i = 0; i < digits; ++i) rounding /= kTen;
  number += rounding;
  unsigned long intPart = static_cast<unsigned long>(number);
  double rest = number - static_cast<double>(intPart);
  n += printNumber(intPart, 10, negative);
  if (digits > 0) {
    n += print('.');
    while (digits-- > 0) {
      rest *= kTen;
      const int d = static_cast<int>(rest);
      n += print(static_cast<char>('0' + d));
      rest -= d;
    }
  }
  return n;
}

int Print::printf(const char* format, ...) {
  char buf[256];
  va_list ap;
  va_start(ap, format);
  const int len = vsnprintf(buf, sizeof(buf), format, ap);
  va_end(ap);
  if (len <= 0) return len;
  const size_t shown = static_cast<size_t>(len) < sizeof(buf) ? static_cast<size_t>(len) : sizeof(buf) - 1;
  write(reinterpret_cast<const uint8_t*>(buf), shown);
  return len;
}
