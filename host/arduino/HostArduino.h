// The host implementation of the project's Arduino/Teensy API (firmware/arduino-api): the virtual
// VRduino's board. Sketch code calls micros(), Serial, Wire and EEPROM as on the Teensy; this header
// is the other side, for the simulator and the tests:
//
// - Time: one simulated microsecond clock (64-bit inside; micros() is its low 32 bits, so it wraps
//   every 2^32 µs like the Teensy's). It advances only by simulated work: each micros()/millis()
//   call costs microsCallCostUs (default 1 µs, so busy-waits end), delay()/delayMicroseconds()
//   their argument, each I2C transaction its bus time at the Wire clock, each loop() the loop cost
//   the simulator charges. A pump hook runs whenever the clock crosses the next pump period, so the
//   simulator can move serial bytes and keep real time even inside a long setup().
// - Serial: bytes the sketch writes collect in a transmit buffer; the simulator drains what has left
//   the board (takeSentSerialOutput) to stdout or a pty. Leaving follows the Teensy 3.x USB serial:
//   every full 64-byte packet at once, a partly filled one on Serial.flush()/send_now() or when no
//   write came for the flush timeout (5 ms, TRANSMIT_FLUSH_TIMEOUT in teensy3/usb_serial.c). Bytes from the host are fed in (feedSerialInput) and read
//   by the sketch. `if (Serial)` is true while a program has the port open (setSerialConnected).
// - Wire: register-level I2C devices (any I2cBus, e.g. SimulatedMpu9250) attached at 7-bit
//   addresses. A write transaction [reg, data...] becomes writeRegisters(addr, reg, data, n); a
//   lone [reg] sets the device's register pointer (checked with a zero-length write, so a missing
//   device is not acknowledged: code 2); requestFrom(addr, n) becomes readRegisters(addr, pointer,
//   n) and advances the pointer. A stuck bus: while a device says it holds SDA low, digitalRead(SDA)
//   reads LOW; nine SCL clock pulses made by hand (digitalWrite(SCL, LOW/HIGH)) let it finish its
//   byte, so the host Wire calls its recover() and SDA reads HIGH again (the clearing sequence of
//   the Teensy adapter).
// - EEPROM: E2END + 1 bytes, 0xFF when new; with a file attached every write goes through to it,
//   so a second run (or a power cycle) finds what the sketch stored.
#ifndef VRDUINO_HOST_ARDUINO_H
#define VRDUINO_HOST_ARDUINO_H

#include <stddef.h>
#include <stdint.h>

#include <functional>
#include <string>

#include "VrduinoClock.h"
#include "VrduinoI2cBus.h"

namespace hostarduino {

// ----- time -----
// The board's clock as a Clock for simulated devices: reading it does not advance it.
Clock& boardClock();
// Simulated µs since reset (does not wrap).
uint64_t elapsedUs();
// Sets micros() to startUs and the elapsed time to 0 (e.g. 0xFFFFF000 to see the wrap soon).
void resetClock(uint32_t startUs = 0);
// Simulated work: advances the clock (and runs the pump hook when due).
void advanceUs(uint64_t us);
// What a micros()/millis() call costs in simulated time (default 1 µs; 0 for exact tests).
void setMicrosCallCostUs(uint32_t us);
// Called with elapsedUs() each time the clock passes a multiple of periodUs (and from yield()).
// An empty function removes it. The hook may call advanceUs() only through delay-free code.
void setPumpHook(std::function<void(uint64_t elapsedUs)> hook, uint32_t periodUs = 1000);

// ----- digital pins -----
uint8_t pinModeOf(uint8_t pin);
uint8_t pinLevel(uint8_t pin);

// ----- Serial -----
// Bytes the sketch wrote since the last call, sent or not (the transmit buffer is emptied).
std::string takeSerialOutput();
// Bytes that have left the board by now (board clock), removed from the buffer: full USB packets,
// and a partly filled one after Serial.flush() or once the flush timeout has passed since the last
// write. The rest stays.
std::string takeSentSerialOutput();
// The Teensy 3.x holds a partly filled packet for 5 ms (Teensy 4: 75 µs); 0 sends every write at once.
const uint32_t kTeensy3FlushTimeoutUs = 5000;
void setSerialFlushTimeoutUs(uint32_t us);
// Bytes waiting in the transmit buffer.
size_t pendingSerialOutput();
// Bytes from the host program; they wait in a receive buffer of serialRxCapacity bytes (more are
// dropped, like a full USB endpoint) until the sketch reads them.
void feedSerialInput(const uint8_t* data, size_t n);
void feedSerialInput(const std::string& bytes);
const size_t kSerialRxCapacity = 4096;
// `if (Serial)` in the sketch (DTR): whether a program has the port open. Default true.
void setSerialConnected(bool connected);
// Called by Serial.flush() and whenever a full USB packet (64 bytes) is ready; the simulator drains
// the buffer there. Empty = keep buffering until takeSerialOutput()/takeSentSerialOutput().
void setSerialFlushHook(std::function<void()> hook);
// The baud rate passed to Serial.begin() (0 before).
long serialBeginBaud();
// Clears both buffers, the baud rate and the hooks' effects (for tests).
void resetSerial();

// ----- Wire -----
// Attaches a register-level device (not owned) at a 7-bit address; nullptr detaches it.
// holdsSdaLow (optional) tells whether the device currently holds SDA low (a stuck bus).
void attachI2cDevice(uint8_t address, I2cBus* device, std::function<bool()> holdsSdaLow = nullptr);
// SCL pulses a device that holds SDA low needs before it lets go.
const uint32_t kStuckBusPulses = 9;
// Whether any attached device holds SDA low now.
bool wireSdaHeldLow();
// Detaches every device, clears buffers and counters, clock back to 100 kHz.
void resetWire();
uint32_t wireClockHz();
bool wireBegun();
// Transactions seen on the bus (write and read), and how many were not acknowledged.
uint32_t wireTransactionCount();
uint32_t wireNackCount();
// recover() calls made on the devices after a pulse train on SCL.
uint32_t wireRecoverCount();
// Simulated µs one transaction of n data bytes takes at the current clock: start, address byte,
// the bytes (9 bit times each), stop.
uint32_t wireTransactionUs(size_t dataBytes);

// ----- EEPROM -----
const size_t kEepromSize = 0x7FF + 1;
// Attaches a file: loads it (missing = all 0xFF; it is created) and writes every change through.
// Returns false with a message on an unreadable file or one of the wrong size (it is left alone).
bool openEepromFile(const std::string& path, std::string* error);
// Detaches the file (contents stay in memory); all 0xFF and no file when erase is true.
void closeEepromFile(bool erase = false);
// Byte writes so far (EEPROM.update() skips bytes that already hold the value).
uint32_t eepromWriteCount();

}  // namespace hostarduino

#endif
