// The virtual board's USB serial port: a transmit buffer drained by the simulator and a bounded
// receive buffer fed by it. The transmit side models the Teensy 3.x's USB packets: the first
// `released` bytes of tx have left the board (full 64-byte packets at once, a partly filled packet
// on flush() or when the flush timer ran out since the last write).
#include <Arduino.h>

#include <deque>

#include "HostArduino.h"

namespace hostarduino {
namespace {
const size_t kUsbPacketBytes = 64;

std::string tx;
size_t released = 0;          // bytes at the start of tx that have left the board
uint64_t lastWriteUs = 0;     // board time of the last write (the flush timer restarts there)
uint32_t flushTimeoutUs = kTeensy3FlushTimeoutUs;
std::deque<uint8_t> rx;
bool connected = true;
long baudRate = 0;
std::function<void()> flushHook;
bool inFlush = false;

void runFlushHook() {
  if (!flushHook || inFlush) return;
  inFlush = true;
  flushHook();
  inFlush = false;
}
}  // namespace

std::string takeSerialOutput() {
  std::string out;
  out.swap(tx);
  released = 0;
  return out;
}

std::string takeSentSerialOutput() {
  if (released < tx.size() && elapsedUs() - lastWriteUs >= flushTimeoutUs) released = tx.size();
  std::string out = tx.substr(0, released);
  tx.erase(0, released);
  released = 0;
  return out;
}

void setSerialFlushTimeoutUs(uint32_t us) { flushTimeoutUs = us; }

size_t pendingSerialOutput() { return tx.size(); }

void feedSerialInput(const uint8_t* data, size_t n) {
  for (size_t i = 0; i < n && rx.size() < kSerialRxCapacity; ++i) rx.push_back(data[i]);
}

void feedSerialInput(const std::string& bytes) {
  feedSerialInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}

void setSerialConnected(bool isConnected) { connected = isConnected; }
void setSerialFlushHook(std::function<void()> hook) { flushHook = std::move(hook); }
long serialBeginBaud() { return baudRate; }

void resetSerial() {
  tx.clear();
  released = 0;
  lastWriteUs = 0;
  flushTimeoutUs = kTeensy3FlushTimeoutUs;
  rx.clear();
  connected = true;
  baudRate = 0;
  flushHook = nullptr;
}

}  // namespace hostarduino

using namespace hostarduino;

usb_serial_class Serial;

void usb_serial_class::begin(long baud) { baudRate = baud; }
void usb_serial_class::end() {}
int usb_serial_class::available() { return static_cast<int>(rx.size()); }

int usb_serial_class::read() {
  if (rx.empty()) return -1;
  const int c = rx.front();
  rx.pop_front();
  return c;
}

int usb_serial_class::peek() { return rx.empty() ? -1 : rx.front(); }
void usb_serial_class::flush() {
  released = tx.size();
  runFlushHook();
}

void usb_serial_class::send_now() { flush(); }

size_t usb_serial_class::write(uint8_t c) { return write(&c, 1); }

size_t usb_serial_class::write(const uint8_t* buffer, size_t size) {
  if (buffer == nullptr) return 0;
  const size_t before = released;
  tx.append(reinterpret_cast<const char*>(buffer), size);
  lastWriteUs = elapsedUs();
  while (tx.size() - released >= kUsbPacketBytes) released += kUsbPacketBytes;  // full packets leave
  if (released != before) runFlushHook();
  return size;
}

int usb_serial_class::availableForWrite() { return static_cast<int>(kUsbPacketBytes); }
uint32_t usb_serial_class::baud() { return static_cast<uint32_t>(baudRate); }
usb_serial_class::operator bool() { return connected; }
