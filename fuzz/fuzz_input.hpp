#pragma once
// Turns libFuzzer's bytes into the numbers the library takes, and checks contracts.
//
// Most values come out of a range that makes sense for the geometry (so the fuzzer explores the
// real solver branches), but one byte in sixteen picks a hostile value instead: NaN, +-Inf, 0,
// huge, tiny, a denormal, or eight raw bytes reinterpreted as a double.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "hexapod/pose.hpp"
#include "hexapod/types.hpp"

namespace hexapod::fuzz {

/// Aborts with a message: libFuzzer records the input as a crash.
#define HEXAPOD_FUZZ_CHECK(condition)                                                         \
  do {                                                                                        \
    if (!(condition)) {                                                                       \
      std::fprintf(stderr, "contract violated: %s (%s:%d)\n", #condition, __FILE__, __LINE__); \
      std::abort();                                                                           \
    }                                                                                         \
  } while (0)

class FuzzInput {
 public:
  FuzzInput(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  bool empty() const { return pos_ >= size_; }

  uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }

  uint16_t u16() {
    const uint16_t hi = byte();
    return static_cast<uint16_t>((hi << 8) | byte());
  }

  /// A value in [lo, hi], or (one time in sixteen) a hostile one.
  double number(double lo, double hi) {
    const uint8_t tag = byte();
    if ((tag & 0x0f) == 0x0f) return hostile(tag >> 4);
    return lo + (hi - lo) * (u16() / 65535.0);
  }

  /// A value in [lo, hi] on a log scale (for sizes spanning decades), or a hostile one.
  double log_number(double lo, double hi) {
    const double e = number(std::log10(lo), std::log10(hi));
    return std::isfinite(e) && std::abs(e) < 400 ? std::pow(10.0, e) : e;
  }

  /// A pose: translation in [-reach, reach]^3 plus a rotation that is usually rigid (rpy or
  /// quaternion) and sometimes an arbitrary finite or non-finite matrix (the C++ API does not
  /// validate rigidity; the contract must still hold).
  Pose pose(double reach, double z_lo, double z_hi) {
    Pose T;
    T.translation = Vector3d(number(-reach, reach), number(-reach, reach), number(z_lo, z_hi));
    const uint8_t mode = byte() % 8;
    if (mode < 5) {
      T.rotation = rotation_from_rpy(Vector3d(number(-1.0, 1.0), number(-1.0, 1.0), number(-M_PI, M_PI)));
    } else if (mode < 7) {
      T.rotation = rotation_from_quaternion(
          Eigen::Vector4d(number(-1, 1), number(-1, 1), number(-1, 1), number(-1, 1)));
    } else {
      for (int i = 0; i < 9; ++i) T.rotation(i / 3, i % 3) = number(-1.5, 1.5);
    }
    return T;
  }

 private:
  double hostile(int which) {
    switch (which % 10) {
      case 0: return std::numeric_limits<double>::quiet_NaN();
      case 1: return std::numeric_limits<double>::infinity();
      case 2: return -std::numeric_limits<double>::infinity();
      case 3: return 0.0;
      case 4: return 1e300;
      case 5: return -1e300;
      case 6: return 1e-300;
      case 7: return std::numeric_limits<double>::denorm_min();
      case 8: return std::numeric_limits<double>::max();
      default: {
        uint64_t bits = 0;
        for (int i = 0; i < 8; ++i) bits = (bits << 8) | byte();
        double value;
        std::memcpy(&value, &bits, sizeof value);
        return value;
      }
    }
  }

  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

}  // namespace hexapod::fuzz
