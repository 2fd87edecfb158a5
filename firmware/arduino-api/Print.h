// Stand-in for Teensyduino's Print class: text and number output over write(). Same overload set as
// the real core for the types the sketch uses. Note print(double, digits): the real core has no float
// overload, so Serial.print(someFloat) converts to double in the caller — on the Teensy 3.2 that
// calls double-precision soft-float routines. Format floats yourself (see lib/SerialProtocol) or use
// integers.
#ifndef VRDUINO_ARDUINO_API_PRINT_H
#define VRDUINO_ARDUINO_API_PRINT_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#define DEC 10
#define HEX 16
#define OCT 8
#define BIN 2

// A string in flash (on the Teensy flash is memory-mapped, so this is an ordinary pointer).
class __FlashStringHelper;
#define F(string_literal) (reinterpret_cast<const __FlashStringHelper*>(string_literal))

class Print {
 public:
  virtual size_t write(uint8_t b) = 0;
  virtual size_t write(const uint8_t* buffer, size_t size);
  size_t write(const char* str) { return str ? write(reinterpret_cast<const uint8_t*>(str), strlen(str)) : 0; }
  size_t write(const char* buffer, size_t size) { return write(reinterpret_cast<const uint8_t*>(buffer), size); }
  virtual int availableForWrite() { return 0; }
  virtual void flush() {}

  size_t print(char c) { return write(static_cast<uint8_t>(c)); }
  size_t print(const char s[]) { return write(s); }
  size_t print(const __FlashStringHelper* f) { return write(reinterpret_cast<const char*>(f)); }
  size_t print(uint8_t b) { return printNumber(b, 10, false); }
  size_t print(int n) { return print(static_cast<long>(n)); }
  size_t print(unsigned int n) { return printNumber(n, 10, false); }
  size_t print(long n);
  size_t print(unsigned long n) { return printNumber(n, 10, false); }
  size_t print(long long n);
  size_t print(unsigned long long n) { return printNumber64(n, 10, false); }
  size_t print(unsigned char n, int base) { return printNumber(n, base, false); }
  size_t print(int n, int base) { return base == 10 ? print(n) : printNumber(static_cast<unsigned int>(n), base, false); }
  size_t print(unsigned int n, int base) { return printNumber(n, base, false); }
  size_t print(long n, int base) { return base == 10 ? print(n) : printNumber(static_cast<unsigned long>(n), base, false); }
  size_t print(unsigned long n, int base) { return printNumber(n, base, false); }
  size_t print(double n, int digits = 2) { return printFloat(n, digits); }

  size_t println();
  size_t println(char c) { return print(c) + println(); }
  size_t println(const char s[]) { return print(s) + println(); }
  size_t println(const __FlashStringHelper* f) { return print(f) + println(); }
  size_t println(uint8_t b) { return print(b) + println(); }
  size_t println(int n) { return print(n) + println(); }
  size_t println(unsigned int n) { return print(n) + println(); }
  size_t println(long n) { return print(n) + println(); }
  size_t println(unsigned long n) { return print(n) + println(); }
  size_t println(long long n) { return print(n) + println(); }
  size_t println(unsigned long long n) { return print(n) + println(); }
  size_t println(unsigned char n, int base) { return print(n, base) + println(); }
  size_t println(int n, int base) { return print(n, base) + println(); }
  size_t println(unsigned int n, int base) { return print(n, base) + println(); }
  size_t println(long n, int base) { return print(n, base) + println(); }
  size_t println(unsigned long n, int base) { return print(n, base) + println(); }
  size_t println(double n, int digits = 2) { return print(n, digits) + println(); }

  // printf-style output (formatted into a 256-byte buffer; longer output is cut). The stand-in for
  // the target uses newlib-nano's vsnprintf, which prints no floating-point conversions.
  int printf(const char* format, ...) __attribute__((format(printf, 2, 3)));

 private:
  size_t printNumber(unsigned long n, uint8_t base, bool negative);
  size_t printNumber64(unsigned long long n, uint8_t base, bool negative);
  size_t printFloat(double n, int digits);
};

#endif
