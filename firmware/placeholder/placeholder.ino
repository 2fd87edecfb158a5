// Placeholder sketch for the firmware pipeline, built only while vrduino/vrduino.ino does not exist:
// reads an MPU-9250 over Wire, runs the OrientationTracker on every sample and streams `QC w x y z`
// at 100 Hz. It uses the same API as the real sketch, so the sizes and the double-precision check
// are representative of the libraries. Not meant for users.
#include <Wire.h>

#include "OrientationTracker.h"
#include "src/PlaceholderImu.h"

namespace {
class MicrosClock : public Clock {
 public:
  uint32_t micros() override { return ::micros(); }
};

PlaceholderImu imu;
MicrosClock sampleClock;
OrientationTracker tracker(imu, sampleClock, 0.9f);
uint32_t lastPrintUs = 0;
}  // namespace

void setup() {
  Serial.begin(115200);
  Wire.begin();
  Wire.setClock(400000);
  if (!imu.begin()) Serial.println("# ERROR: no MPU-9250 found");
  tracker.measureImuBiasVariance();
}

void loop() {
  while (Serial.available() > 0) {
    if (Serial.read() == 'r') tracker.resetOrientation();
  }
  if (!tracker.updateImuVariables()) return;
  tracker.updateOrientation();
  const uint32_t now = micros();
  if (static_cast<uint32_t>(now - lastPrintUs) < 10000u) return;
  lastPrintUs = now;
  const Quaternion& q = tracker.getQuaternionComp();
  Serial.print("QC");
  for (int i = 0; i < 4; ++i) {
    Serial.print(' ');
    printFixed3(Serial, q.q[i]);
  }
  Serial.print('\n');
}
