// Test helper: reproducible random numbers for property tests.
//
// std::mt19937's output sequence is fixed by the C++ standard, but the std::*_distribution
// algorithms are not (libstdc++ and libc++ differ), so the values are made here from the raw
// 32-bit output: the same seed gives the same inputs with every compiler.
//
//   SeededRandom rng(20260213);
//   double u = rng.uniform(-1.0, 1.0);
//   Eigen-free helpers: unitVector3(v), unitQuaternion4(q) by rejection sampling in the ball.
#ifndef VRDUINO_TEST_SUPPORT_SEEDED_RANDOM_H
#define VRDUINO_TEST_SUPPORT_SEEDED_RANDOM_H

#include <cmath>
#include <cstdint>
#include <random>

class SeededRandom {
 public:
  explicit SeededRandom(std::uint32_t seed) : gen(seed) {}

  // Uniform in [0, 1) with 32 random bits.
  double unit() { return static_cast<double>(gen()) * (1.0 / 4294967296.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }

  // A direction uniformly distributed on the unit sphere (double precision).
  void unitVector3(double v[3]) { unitVector(v, 3); }
  // A rotation quaternion uniformly distributed on the unit 3-sphere (w, x, y, z).
  void unitQuaternion4(double q[4]) { unitVector(q, 4); }

 private:
  void unitVector(double* v, int n) {
    for (;;) {
      double n2 = 0.0;
      for (int i = 0; i < n; ++i) {
        v[i] = uniform(-1.0, 1.0);
        n2 += v[i] * v[i];
      }
      if (n2 > 1e-6 && n2 <= 1.0) {
        const double inv = 1.0 / std::sqrt(n2);
        for (int i = 0; i < n; ++i) v[i] *= inv;
        return;
      }
    }
  }

  std::mt19937 gen;
};

#endif
