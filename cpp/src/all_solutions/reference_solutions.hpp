#pragma once
// Shared by the tests and bench/bench_all_solutions.cpp (reached through the private include
// directory; not compiled into the library): test geometries and the
// independent check (dense multi-start Newton) that solve_all is compared against.

#include <Eigen/LU>
#include <cmath>
#include <random>
#include <vector>

#include "hexapod/all_solutions/homotopy.hpp"
#include "hexapod/pose.hpp"
#include "hexapod/stewart.hpp"

namespace hexapod::test {

/// A platform with a stroke that limits nothing.
inline StewartPlatform make_platform(const Anchors& base, const Anchors& platform) {
  StewartGeometry g;
  g.base_anchors = base;
  g.platform_anchors = platform;
  g.min_length = 0.0;
  g.max_length = 1e3;
  return StewartPlatform(g);
}

/// Six planar anchors on a circle at the given angles (degrees).
inline Anchors circle(double radius, const double (&degrees)[6]) {
  Anchors a;
  for (int i = 0; i < 6; ++i) {
    const double t = degrees[i] * M_PI / 180.0;
    a.col(i) = Vector3d(radius * std::cos(t), radius * std::sin(t), 0.0);
  }
  return a;
}

inline double max_residual(const StewartPlatform& platform, const Pose& T, const LegVector& L) {
  LegVector q;
  platform.inverse_kinematics(T, q);
  return (q - L).cwiseAbs().maxCoeff();
}

/// Newton on the lengths from `starts` random poses (damped far from a root); the distinct real
/// solutions it reaches (residual < 1e-10, merged within 1e-6).
inline std::vector<Pose> multistart_newton(const StewartPlatform& platform, const LegVector& L, int starts,
                                           unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double scale = L.maxCoeff() + platform.base_anchors().cwiseAbs().maxCoeff();
  std::vector<Pose> found;
  for (int s = 0; s < starts; ++s) {
    Pose T;
    T.translation = scale * Vector3d(u(rng), u(rng), u(rng));
    T.rotation = rotation_from_quaternion(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)));
    LegVector q;
    for (int k = 0; k < 60; ++k) {
      platform.inverse_kinematics(T, q);
      Matrix6d J;
      if (platform.jacobian(T, J) != Status::Ok) break;
      Vector6d dx = Eigen::PartialPivLU<Matrix6d>(J).solve(L - q);
      if (!dx.allFinite()) break;
      if (dx.norm() > 0.5 * scale) dx *= 0.5 * scale / dx.norm();
      T = retract(T, dx);
    }
    if (!(max_residual(platform, T, L) < 1e-10)) continue;
    bool seen = false;
    for (const Pose& P : found) seen = seen || pose_error(P, T).norm() < 1e-6;
    if (!seen) found.push_back(T);
  }
  return found;
}

/// A real target for the path tracker: the start anchors' real parts, the platform shrunk, lengths
/// of order one.
inline all_solutions::StudyParameters real_target(const all_solutions::StudyParameters& start) {
  all_solutions::StudyParameters target;
  for (int i = 0; i < 6; ++i) {
    target.base[i] = start.base[i].real().cast<all_solutions::Complex>();
    target.platform[i] = (0.5 * start.platform[i].real()).cast<all_solutions::Complex>();
    target.length_sq[i] = 1.0 + 0.1 * i;
  }
  return target;
}

}  // namespace hexapod::test
