// EXPERIMENT (not used by the firmware): the optimised course filter of lib/OrientationMath
// (FastOrientationSteps.h: gyro increment, tilt in sensor axes, Newton normalisation) with the
// quaternion arithmetic in 32-bit fixed point (Q30, products through 64-bit integers: one UMULL/SMLAL
// on the Cortex-M4) instead of soft float. Floats in and out; a handful of float operations remain
// (time step, the division by a·g and the tilt series).
//
// It answers a question of docs/performance.md: how far below the float version a soft-float-free
// kernel goes on the Teensy 3.2. The libraries keep float (Scalar) arithmetic throughout; adopting
// this would be a design decision.
//
// Same contract as updateQuaternionComp for well-formed input; anything the fixed-point path cannot
// represent (|q|² not within 1/16 of 1, |ω|·Δt/2 ≥ 1/16 rad, tilt ≥ 10°, tiny or non-finite values)
// falls back to updateQuaternionComp itself.
#ifndef VRDUINO_BENCH_FIXED_POINT_COURSE_FILTER_H
#define VRDUINO_BENCH_FIXED_POINT_COURSE_FILTER_H

#include "Quaternion.h"

void updateQuaternionCompFixedPoint(Quaternion& q, const Scalar gyrDps[3], const Scalar acc[3], Scalar deltaT,
                                    Scalar alpha);

#endif
