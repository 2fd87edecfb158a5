// The virtual board's I2C master: Arduino's byte-level Wire transactions mapped onto
// register-level devices (I2cBus), each charged its bus time on the simulated clock.
#include <Arduino.h>
#include <Wire.h>

#include "HostArduino.h"
#include "HostArduinoInternal.h"

namespace hostarduino {
namespace {

struct Device {
  I2cBus* bus = nullptr;
  uint8_t pointer = 0;  // register address for the next read
  std::function<bool()> holdsSdaLow;
  uint32_t pulses = 0;  // SCL pulses while it held SDA low
};

Device devices[128];
uint32_t clockHz = 100000;
bool begun = false;

uint8_t txAddress = 0;
uint8_t txBuffer[BUFFER_LENGTH];
size_t txLength = 0;
bool txActive = false;
bool txOverflow = false;

uint8_t rxBuffer[BUFFER_LENGTH];
size_t rxLength = 0;
size_t rxIndex = 0;

uint32_t transactions = 0;
uint32_t nacks = 0;
uint32_t recovers = 0;

void chargeBusTime(size_t dataBytes) { advanceUs(wireTransactionUs(dataBytes)); }

}  // namespace

void attachI2cDevice(uint8_t address, I2cBus* device, std::function<bool()> holdsSdaLow) {
  if (address < 128) devices[address] = Device{device, 0, device ? std::move(holdsSdaLow) : nullptr, 0};
}

bool wireSdaHeldLow() {
  for (const Device& d : devices) {
    if (d.bus && d.holdsSdaLow && d.holdsSdaLow()) return true;
  }
  return false;
}

void resetWire() {
  for (Device& d : devices) d = Device{};
  clockHz = 100000;
  begun = false;
  txLength = rxLength = rxIndex = 0;
  txActive = txOverflow = false;
  transactions = nacks = recovers = 0;
}

uint32_t wireClockHz() { return clockHz; }
bool wireBegun() { return begun; }
uint32_t wireTransactionCount() { return transactions; }
uint32_t wireNackCount() { return nacks; }
uint32_t wireRecoverCount() { return recovers; }

uint32_t wireTransactionUs(size_t dataBytes) {
  // Start + address byte + data bytes, 9 bit times each (8 bits + acknowledge), + stop ≈ 1 bit.
  const uint64_t bits = 1 + 9 * (1 + static_cast<uint64_t>(dataBytes)) + 1;
  return static_cast<uint32_t>((bits * 1000000u + clockHz - 1) / clockHz);
}

void wireNoteSclPulse() {
  for (Device& d : devices) {
    if (!d.bus || !d.holdsSdaLow || !d.holdsSdaLow()) {
      d.pulses = 0;
      continue;
    }
    if (++d.pulses >= kStuckBusPulses) {
      d.bus->recover();
      d.pulses = 0;
      ++recovers;
    }
  }
}

}  // namespace hostarduino

using namespace hostarduino;

TwoWire Wire;

void TwoWire::begin() { begun = true; }

void TwoWire::end() { begun = false; }

void TwoWire::setClock(uint32_t frequency) {
  // The Teensy 3.2's Wire supports up to about 2.4 MHz; anything from 10 kHz up is taken as is.
  if (frequency >= 10000) clockHz = frequency;
}

void TwoWire::beginTransmission(uint8_t address) {
  txAddress = address;
  txLength = 0;
  txActive = true;
  txOverflow = false;
}

uint8_t TwoWire::endTransmission(uint8_t sendStop) {
  (void)sendStop;  // the simulated devices keep their register pointer either way
  if (!txActive) return 4;
  txActive = false;
  if (txOverflow) return 1;
  if (!begun) return 4;  // the I2C peripheral is not set up: the Teensy reports a bus error
  ++transactions;
  chargeBusTime(txLength);
  if (txAddress >= 128 || devices[txAddress].bus == nullptr) {
    ++nacks;
    return 2;
  }
  Device& d = devices[txAddress];
  bool ok;
  if (txLength == 0) {
    ok = d.bus->writeRegisters(txAddress, d.pointer, txBuffer, 0);  // an address probe
  } else {
    d.pointer = txBuffer[0];
    ok = d.bus->writeRegisters(txAddress, txBuffer[0], txBuffer + 1, static_cast<uint8_t>(txLength - 1));
    if (ok) d.pointer = static_cast<uint8_t>(txBuffer[0] + txLength - 1);
  }
  if (!ok) {
    ++nacks;
    return 2;
  }
  return 0;
}

uint8_t TwoWire::requestFrom(uint8_t address, uint8_t quantity, uint8_t sendStop) {
  (void)sendStop;
  rxLength = rxIndex = 0;
  if (!begun) return 0;
  if (quantity > BUFFER_LENGTH) quantity = BUFFER_LENGTH;
  ++transactions;
  chargeBusTime(quantity);
  if (address >= 128 || devices[address].bus == nullptr) {
    ++nacks;
    return 0;
  }
  Device& d = devices[address];
  if (quantity == 0) return 0;
  if (!d.bus->readRegisters(address, d.pointer, rxBuffer, quantity)) {
    ++nacks;
    return 0;
  }
  d.pointer = static_cast<uint8_t>(d.pointer + quantity);
  rxLength = quantity;
  return quantity;
}

size_t TwoWire::write(uint8_t data) {
  if (!txActive) return 0;
  if (txLength >= BUFFER_LENGTH) {
    txOverflow = true;
    return 0;
  }
  txBuffer[txLength++] = data;
  return 1;
}

size_t TwoWire::write(const uint8_t* data, size_t quantity) {
  size_t n = 0;
  while (n < quantity && write(data[n]) == 1) ++n;
  return n;
}

int TwoWire::available() { return static_cast<int>(rxLength - rxIndex); }
int TwoWire::read() { return rxIndex < rxLength ? rxBuffer[rxIndex++] : -1; }
int TwoWire::peek() { return rxIndex < rxLength ? rxBuffer[rxIndex] : -1; }
