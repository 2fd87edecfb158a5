// Links between the parts of the host Arduino implementation (not for sketch or test code).
#ifndef VRDUINO_HOST_ARDUINO_INTERNAL_H
#define VRDUINO_HOST_ARDUINO_INTERNAL_H

namespace hostarduino {
// digitalWrite(SCL, HIGH) after LOW: one clock pulse of a bus-clearing sequence.
void wireNoteSclPulse();
}  // namespace hostarduino

#endif
