// The virtual board's clock, delays and digital pins.
#include <Arduino.h>

#include "HostArduino.h"
#include "HostArduinoInternal.h"

namespace hostarduino {
namespace {

uint32_t startMicros = 0;
uint64_t elapsed = 0;
uint32_t microsCallCost = 1;
std::function<void(uint64_t)> pumpHook;
uint32_t pumpPeriod = 1000;
uint64_t nextPump = 1000;
bool inPump = false;

uint8_t modes[VRDUINO_NUM_DIGITAL_PINS];
uint8_t levels[VRDUINO_NUM_DIGITAL_PINS];
// The I2C lines idle high (pull-ups), so the first digitalWrite(SCL, HIGH) is not a clock pulse.
const bool linesIdleHigh = [] {
  levels[SDA] = HIGH;
  levels[SCL] = HIGH;
  return true;
}();

class BoardClock : public Clock {
 public:
  uint32_t micros() override { return static_cast<uint32_t>(startMicros + elapsed); }
};
BoardClock theClock;

void runPump() {
  if (!pumpHook || inPump) return;
  inPump = true;
  pumpHook(elapsed);
  inPump = false;
}

}  // namespace

Clock& boardClock() { return theClock; }
uint64_t elapsedUs() { return elapsed; }

void resetClock(uint32_t startUs) {
  startMicros = startUs;
  elapsed = 0;
  nextPump = pumpPeriod;
}

void advanceUs(uint64_t us) {
  elapsed += us;
  if (elapsed >= nextPump) {
    nextPump = (elapsed / pumpPeriod + 1) * pumpPeriod;
    runPump();
  }
}

void setMicrosCallCostUs(uint32_t us) { microsCallCost = us; }

void setPumpHook(std::function<void(uint64_t)> hook, uint32_t periodUs) {
  pumpHook = std::move(hook);
  pumpPeriod = periodUs > 0 ? periodUs : 1;
  nextPump = (elapsed / pumpPeriod + 1) * pumpPeriod;
}

uint8_t pinModeOf(uint8_t pin) { return pin < VRDUINO_NUM_DIGITAL_PINS ? modes[pin] : INPUT; }
uint8_t pinLevel(uint8_t pin) { return pin < VRDUINO_NUM_DIGITAL_PINS ? levels[pin] : LOW; }

}  // namespace hostarduino

using hostarduino::advanceUs;

extern "C" {

uint32_t micros(void) {
  const uint32_t now = hostarduino::boardClock().micros();
  advanceUs(hostarduino::microsCallCost);
  return now;
}

uint32_t millis(void) {
  const uint64_t ms = (static_cast<uint64_t>(hostarduino::startMicros) + hostarduino::elapsed) / 1000u;
  advanceUs(hostarduino::microsCallCost);
  return static_cast<uint32_t>(ms);
}

void delay(uint32_t msec) {
  // In 1 ms steps, with yield() between, as Teensyduino's delay() does.
  for (uint32_t i = 0; i < msec; ++i) {
    advanceUs(1000);
    yield();
  }
}

void delayMicroseconds(uint32_t usec) { advanceUs(usec); }

void pinMode(uint8_t pin, uint8_t mode) {
  if (pin >= VRDUINO_NUM_DIGITAL_PINS) return;
  hostarduino::modes[pin] = mode;
  if (mode == INPUT_PULLUP) hostarduino::levels[pin] = HIGH;
  if (mode == INPUT_PULLDOWN) hostarduino::levels[pin] = LOW;
}

void digitalWrite(uint8_t pin, uint8_t val) {
  if (pin >= VRDUINO_NUM_DIGITAL_PINS) return;
  const uint8_t level = val ? HIGH : LOW;
  if (pin == SCL && level == HIGH && hostarduino::levels[pin] == LOW) hostarduino::wireNoteSclPulse();
  hostarduino::levels[pin] = level;
}

uint8_t digitalRead(uint8_t pin) {
  if (pin >= VRDUINO_NUM_DIGITAL_PINS) return LOW;
  // The I2C lines have pull-ups; only a stuck device holds SDA low.
  if (pin == SDA && hostarduino::wireSdaHeldLow()) return LOW;
  if ((pin == SDA || pin == SCL) && hostarduino::modes[pin] != OUTPUT && hostarduino::modes[pin] != OUTPUT_OPENDRAIN)
    return HIGH;
  return hostarduino::levels[pin];
}

void yield(void) { hostarduino::runPump(); }

}  // extern "C"
