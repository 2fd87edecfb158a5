#!/usr/bin/env python3
"""Writes turn_tilted.csv: a small exact recording for the tool tests (no noise, no bias).

The sensor rests for 1 s tilted 10 degrees about the world's east axis, then turns about the world's
up axis at 30 deg/s for 2 s; 100 Hz. Truth (sensor -> ENU z-up) is known exactly, so a gyro-only
filter that starts level scores ~0. The samples 1.5-1.7 s have no truth (nan), like an optical
dropout. Only the turn is scored.
"""
import math

RATE_HZ = 100.0
TILT_DEG = 10.0
TURN_DPS = 30.0


def mul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


def conj(q):
    return (q[0], -q[1], -q[2], -q[3])


def axis_angle(deg, x, y, z):
    h = math.radians(deg) / 2
    return (math.cos(h), math.sin(h) * x, math.sin(h) * y, math.sin(h) * z)


def to_sensor(q, v):
    r = mul(mul(conj(q), (0.0,) + tuple(v)), q)
    return r[1:]


def main():
    tilt = axis_angle(TILT_DEG, 1, 0, 0)
    lines = ["# source: hand-made test recording turn_tilted (make_turn_tilted.py); sample rate 100 Hz",
             "t_s,gyr_x_dps,gyr_y_dps,gyr_z_dps,acc_x_mps2,acc_y_mps2,acc_z_mps2,truth_w,truth_x,truth_y,truth_z,scored"]
    for i in range(300):
        t = i / RATE_HZ
        moving = t >= 1.0
        heading = TURN_DPS * (t - 1.0) if moving else 0.0
        q = mul(axis_angle(heading, 0, 0, 1), tilt)
        gyr = to_sensor(q, (0.0, 0.0, TURN_DPS if moving else 0.0))
        acc = to_sensor(q, (0.0, 0.0, 9.81))
        truth = "nan,nan,nan,nan" if 1.5 <= t < 1.7 else ",".join("%.7f" % c for c in q)
        lines.append("%.6f,%s,%s,%s,%d" % (t, ",".join("%.5f" % g for g in gyr), ",".join("%.5f" % a for a in acc),
                                          truth, 1 if moving else 0))
    with open("turn_tilted.csv", "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
