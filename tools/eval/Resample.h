// Resampling a recording to another rate, to check that a filter tuned in seconds gives the same
// figures at the board's rates (vrduino-eval --resample, docs/head-tracker.md "Robustness").
//
//  - Down by an integer factor n (285.7 Hz → 143 Hz for n = 2, 95 Hz for n = 3): each output sample
//    is at the time of the last of n consecutive input samples, with its accelerometer, truth and
//    scored flag; its gyro is the mean of the n (times the new step, the same rotation as the n
//    input samples give). The accelerometer is not averaged: the mean would describe the middle of
//    the interval, half a step earlier than the orientation it is used with, which shows as a tilt
//    error while turning (0.5° at 100 °/s and 95 Hz) that no sensor with matched gyro and
//    accelerometer filters has.
//  - Up to a higher rate (1000 Hz): samples at t0 + k/rate. The gyro is held (the rate of the input
//    interval the instant lies in, so the integrated rotation is unchanged), the accelerometer and
//    the magnetometer are interpolated linearly, the truth by normalised linear interpolation
//    (nlerp, sign-aligned; NaN if either neighbour is unknown), scored if both neighbours are.
#ifndef VRDUINO_TOOLS_RESAMPLE_H
#define VRDUINO_TOOLS_RESAMPLE_H

#include "RecordingFile.h"

namespace vreval {

// The recording at rateHz (see above). A rate within 1 % of the recording's own returns it
// unchanged. Throws vrrec::RecordingError when the recording's rate is unknown, when a lower
// rate is not an integer fraction of it (within 5 %), or when fewer than two samples remain.
vrrec::Recording resampleRecording(const vrrec::Recording& recording, double rateHz);

}  // namespace vreval

#endif
