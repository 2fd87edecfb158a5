// LINK STAND-IN for the Teensyduino core, used only by the `firmware` CMake target.
//
// It exists so that the sketch and the libraries can be cross-compiled, linked and measured (flash,
// RAM, which runtime routines get pulled in) without the Teensyduino core, which is not available
// from Debian. It does NOT drive the hardware: Serial discards output and never has input, Wire
// answers every transaction with "other error" (as if no device were on the bus), EEPROM reads 0xFF
// and forgets writes, and the clock only counts calls. To run the sketch on a board, build it with
// the Arduino IDE and Teensyduino.
#include "Arduino.h"
#include "EEPROM.h"
#include "Wire.h"

namespace {
// Not a real clock: every call moves it forward so that a wait loop would still end.
volatile uint32_t fakeMicros = 0;
uint8_t pinLevel[VRDUINO_NUM_DIGITAL_PINS];
}  // namespace

extern "C" {
uint32_t micros(void) { return fakeMicros += 1; }
uint32_t millis(void) { return micros() / 1000u; }
void delay(uint32_t msec) { fakeMicros += msec * 1000u; }
void delayMicroseconds(uint32_t usec) { fakeMicros += usec; }
void pinMode(uint8_t pin, uint8_t mode) {
  if (pin < VRDUINO_NUM_DIGITAL_PINS && mode == INPUT_PULLUP) pinLevel[pin] = HIGH;
}
void digitalWrite(uint8_t pin, uint8_t val) {
  if (pin < VRDUINO_NUM_DIGITAL_PINS) pinLevel[pin] = val ? HIGH : LOW;
}
uint8_t digitalRead(uint8_t pin) { return pin < VRDUINO_NUM_DIGITAL_PINS ? pinLevel[pin] : LOW; }
void yield(void) {}

uint8_t eeprom_read_byte(const uint8_t*) { return 0xFF; }
void eeprom_write_byte(uint8_t*, uint8_t) {}
}

usb_serial_class Serial;
void usb_serial_class::begin(long) {}
void usb_serial_class::end() {}
int usb_serial_class::available() { return 0; }
int usb_serial_class::read() { return -1; }
int usb_serial_class::peek() { return -1; }
void usb_serial_class::flush() {}
void usb_serial_class::send_now() { flush(); }
size_t usb_serial_class::write(uint8_t) { return 1; }
size_t usb_serial_class::write(const uint8_t*, size_t size) { return size; }
int usb_serial_class::availableForWrite() { return 64; }
uint32_t usb_serial_class::baud() { return 12000000; }
usb_serial_class::operator bool() { return false; }

TwoWire Wire;
void TwoWire::begin() {}
void TwoWire::end() {}
void TwoWire::setClock(uint32_t) {}
void TwoWire::beginTransmission(uint8_t) {}
uint8_t TwoWire::endTransmission(uint8_t) { return 4; }
uint8_t TwoWire::requestFrom(uint8_t, uint8_t, uint8_t) { return 0; }
size_t TwoWire::write(uint8_t) { return 1; }
size_t TwoWire::write(const uint8_t*, size_t quantity) { return quantity; }
int TwoWire::available() { return 0; }
int TwoWire::read() { return -1; }
int TwoWire::peek() { return -1; }
