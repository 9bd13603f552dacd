#pragma once
// The margins of validate_move() and their bounds on an interval (docs/controller.md derives them).
// Private to move_validation.cpp and axis_limits.cpp's search; included by its path below src/.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include "hexapod/constraints.hpp"
#include "hexapod/guideway.hpp"
#include "hexapod/metrics.hpp"
#include "hexapod/move_validation.hpp"
#include "hexapod/stewart.hpp"
#include "constraint_checks.hpp"

namespace hexapod::detail {

constexpr int kMaxMargins = 56;
constexpr int kPairs = 15;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kBranchFloor = 1e-9;  // GuidewayHexapod::jacobian's SingularJacobian threshold on |w.d|

struct Sample {
  double s = 0.0;
  std::array<double, kMaxMargins> m{};
  /// Stewart: strut lengths; guideway: distance of each platform joint from its guideway line.
  LegVector aux = LegVector::Zero();
  /// Guideway with min_sigma: sigma_min of K = diag(|w.d|) J (rows [w, (R p) x w]), a lower bound of
  /// sigma_min(J) that stays smooth where a strut turns perpendicular to its guideway.
  double sigma_k = 0.0;
}; 

struct Slot {
  MoveLimit reason = MoveLimit::None;
  int leg = -1, other = -1;
  bool active = false;
};

template <class Model>
class Engine {
 public:
  static constexpr bool kGuideway = std::is_same_v<Model, GuidewayHexapod>;
  static constexpr int kLegBlock = kGuideway ? 18 : 12;
  static constexpr int kCones = kLegBlock, kPairsAt = kLegBlock + 12, kSigma = kPairsAt + kPairs, kBox = kSigma + 1;
  static constexpr int kCount = kBox + 6;
  static_assert(kCount <= kMaxMargins);

  Engine(const Model& model, const StraightMove& move, const MoveOptions& options) noexcept
      : model_(model), move_(move), options_(options) {
    const auto& g = model.geometry();
    const JointLimits& limits = g.joint_limits;
    length_scale_ = options.characteristic_length > 0.0 ? options.characteristic_length : model.characteristic_length();
    omega_ = move.rotation_vector.norm();
    cos_base_ = std::cos(limits.base_half_angle);
    cos_platform_ = std::cos(limits.platform_half_angle);
    for (int i = 0; i < kNumLegs; ++i) {
      speed_[i] = move.point_speed_bound(model.platform_anchors().col(i));
      // d2x/ds2 = R(s) (w x (w x (p - c))): its norm is constant along the move.
      const Vector3d arm = model.platform_anchors().col(i) - move.pivot;
      accel_[i] = move.rotation_vector.cross(move.rotation_vector.cross(arm)).norm();
      // The Jacobian's rotational entries use R p (p about the platform origin, not the pivot):
      // (R p)' = R (w x p) and (R p)'' = R (w x (w x p)), norms constant along the move.
      const Vector3d p = model.platform_anchors().col(i);
      radius_[i] = p.norm();
      swing_[i] = move.rotation_vector.cross(p).norm();
      swing2_[i] = move.rotation_vector.cross(move.rotation_vector.cross(p)).norm();
    }
    if constexpr (kGuideway) {
      for (int i = 0; i < kNumLegs; ++i) directions_.col(i) = (g.guide_end.col(i) - g.guide_start.col(i)) / model.guide_lengths()[i];
      for (int i = 0; i < kNumLegs; ++i) {
        slots_[i] = {MoveLimit::SliderBranch, i, -1, true};
        slots_[6 + i] = {MoveLimit::MinSlider, i, -1, true};
        slots_[12 + i] = {MoveLimit::MaxSlider, i, -1, true};
      }
    } else {
      for (int i = 0; i < kNumLegs; ++i) {
        slots_[i] = {MoveLimit::MinStroke, i, -1, true};
        slots_[6 + i] = {MoveLimit::MaxStroke, i, -1, true};
      }
    }
    for (int i = 0; i < kNumLegs; ++i) {
      slots_[kCones + i] = {MoveLimit::BaseJoint, i, -1, limits.base_half_angle < kNoJointLimit};
      slots_[kCones + 6 + i] = {MoveLimit::PlatformJoint, i, -1, limits.platform_half_angle < kNoJointLimit};
    }
    const Anchors& P = model.platform_anchors();
    const double shared = 1e-9 * std::max(1.0, P.cwiseAbs().maxCoeff());
    int k = 0;
    for (int i = 0; i < kNumLegs; ++i) {
      for (int j = i + 1; j < kNumLegs; ++j, ++k) {
        // As check_joints_and_collisions: struts that share a joint touch there by design.
        bool meet = (P.col(i) - P.col(j)).norm() < shared;
        if constexpr (!kGuideway) {
          const Anchors& B = g.base_anchors;
          meet = meet || (B.col(i) - B.col(j)).norm() < 1e-9 * std::max(1.0, B.cwiseAbs().maxCoeff());
        }
        pair_[k] = {i, j};
        slots_[kPairsAt + k] = {MoveLimit::Collision, i, j, limits.strut_diameter > 0.0 && !meet};
      }
    }
    slots_[kSigma] = {MoveLimit::SigmaMin, -1, -1, options.min_sigma > 0.0};
    for (int a = 0; a < 3; ++a) {
      slots_[kBox + a] = {MoveLimit::Workspace, a, -1, std::isfinite(options.workspace_min[a])};
      slots_[kBox + 3 + a] = {MoveLimit::Workspace, a, -1, std::isfinite(options.workspace_max[a])};
    }
    for (int j = 0; j < kCount; ++j) any_active_ = any_active_ || slots_[j].active;
    // Rounding floor of each margin: 1e-12 of the largest coordinate the move reaches (the geometry's
    // size plus how far the pivot starts, travels and swings the platform; its square for l^2 - perp^2).
    double size = P.cwiseAbs().maxCoeff();
    if constexpr (kGuideway) size = std::max({size, g.strut_length, g.guide_start.cwiseAbs().maxCoeff()});
    else size = std::max(size, g.base_anchors.cwiseAbs().maxCoeff());
    size += move.pivot_start.norm() + move.pivot_travel.norm() + (1.0 + omega_) * move.pivot.norm();
    for (int j = 0; j < kCount; ++j) eps_[j] = 1e-12 * size;
    if constexpr (kGuideway) for (int i = 0; i < kNumLegs; ++i) eps_[i] = 2e-12 * size * g.strut_length;
    eps_[kSigma] = 1e-12;
  }

  const Slot& slot(int j) const noexcept { return slots_[j]; }

  void evaluate(double s, Sample& out) const noexcept {
    out.s = s;
    const Pose T = move_.at(s);
    const auto& g = model_.geometry();
    const Anchors upper = (T.rotation * model_.platform_anchors()).colwise() + T.translation;
    Anchors lower;
    if constexpr (kGuideway) {
      LegVector slider;
      model_.inverse_kinematics(T, slider);  // NaN where a sphere misses its line
      const double l = g.strut_length;
      for (int i = 0; i < kNumLegs; ++i) {
        const Vector3d u = upper.col(i) - g.guide_start.col(i);
        const double along = u.dot(directions_.col(i));
        out.aux[i] = (u - along * directions_.col(i)).norm();
        const double travel = slider[i] * model_.guide_lengths()[i];
        // l^2 - perp^2 = (l w.d)^2, smooth in s; below the model's singular threshold |w.d| < 1e-9 the
        // two slider roots have merged (the Jacobian does not exist): a branch ambiguity.
        out.m[i] = (l - out.aux[i]) * (l + out.aux[i]) - kBranchFloor * kBranchFloor * l * l;
        out.m[6 + i] = travel;
        out.m[12 + i] = model_.guide_lengths()[i] - travel;
      }
      lower = model_.slider_points(slider);
    } else {
      LegVector q;
      model_.inverse_kinematics(T, q);
      // The bounds need the geometric strut length; the stroke margins the readings (+ sensor offsets).
      out.aux = q - model_.length_offsets();
      for (int i = 0; i < kNumLegs; ++i) {
        out.m[i] = q[i] - g.min_length;
        out.m[6 + i] = g.max_length - q[i];
      }
      lower = g.base_anchors;
    }
    const JointLimits& limits = g.joint_limits;
    for (int i = 0; i < kNumLegs; ++i) {
      const Vector3d strut = upper.col(i) - lower.col(i);
      if (slots_[kCones + i].active) {
        const Vector3d axis = limits.base_axes.col(i);
        // The check's own form (strut . axis >= cos(gamma) |strut|), length units: smooth in s.
        out.m[kCones + i] = strut.dot(axis) - cos_base_ * strut.norm();
      } else {
        out.m[kCones + i] = kInf;
      }
      if (slots_[kCones + 6 + i].active) {
        const Vector3d axis = T.rotation * limits.platform_axes.col(i);
        out.m[kCones + 6 + i] = -strut.dot(axis) - cos_platform_ * strut.norm();
      } else {
        out.m[kCones + 6 + i] = kInf;
      }
    }
    for (int k = 0; k < kPairs; ++k) {
      const int i = pair_[k][0], j = pair_[k][1];
      out.m[kPairsAt + k] = slots_[kPairsAt + k].active
                                ? detail::segment_distance(lower.col(i), upper.col(i), lower.col(j), upper.col(j)) - limits.strut_diameter
                                : kInf;
    }
    out.m[kSigma] = kInf;
    if (slots_[kSigma].active) {
      Matrix6d J;
      const bool ok = model_.jacobian(T, J) == Status::Ok;
      const double sigma = ok ? kinematic_metrics(J, length_scale_).sigma_min : 0.0;
      out.m[kSigma] = (std::isfinite(sigma) ? sigma : 0.0) - options_.min_sigma;
      if constexpr (kGuideway) {
        out.sigma_k = 0.0;
        if (ok) {
          const double l = g.strut_length;
          for (int i = 0; i < kNumLegs; ++i) J.row(i) *= std::sqrt(std::max(0.0, (l - out.aux[i]) * (l + out.aux[i]))) / l;
          const double sigma_k = kinematic_metrics(J, length_scale_).sigma_min;
          out.sigma_k = std::isfinite(sigma_k) ? sigma_k : 0.0;
        }
      }
    }
    const Vector3d c = move_.pivot_start + s * move_.pivot_travel;
    for (int a = 0; a < 3; ++a) {
      out.m[kBox + a] = slots_[kBox + a].active ? c[a] - options_.workspace_min[a] : kInf;
      out.m[kBox + 3 + a] = slots_[kBox + 3 + a].active ? options_.workspace_max[a] - c[a] : kInf;
    }
  }

  /// First margin (in slot order) that is violated or NaN; -1 when the sample is feasible.
  int violated(const Sample& x) const noexcept {
    for (int j = 0; j < kCount; ++j)
      if (slots_[j].active && !(x.m[j] >= 0.0)) return j;
    return -1;
  }

  /// True when every margin is proved positive on [a, b]. Each margin m has a bound L >= |m'| and a
  /// bound K >= m'' on the interval (docs/controller.md derives them); m > 0 on [a, b] follows from
  /// either (m(a) + m(b) - L h) / 2 > 0 (first order) or min(m(a), m(b)) - K h^2 / 8 > 0 (m - K s^2 / 2
  /// is concave, so m lies above its chord minus K (s - a)(b - s) / 2).
  bool clean(const Sample& a, const Sample& b, bool relaxed) const noexcept {
    const double h = b.s - a.s;
    // Per leg: V, A = speed and acceleration bounds of the platform joint (constant along the move);
    // U, U2 = slider travel speed / acceleration; S1, S2 = strut vector rate / second rate;
    // Q1, Q2 = strut length rate / second rate; q_low, q_high = strut length bounds;
    // P1, P2 = speed / acceleration of any point of the strut segment; W = unit-strut rate.
    LegVector U, U2, S1, S2, Q1, Q2, q_low, q_high, P1, P2, W, N2, g_low;
    const auto& g = model_.geometry();
    for (int i = 0; i < kNumLegs; ++i) {
      const double V = speed_[i], A = accel_[i];
      if constexpr (kGuideway) {
        const double l = g.strut_length;
        const double perp_high = 0.5 * (a.aux[i] + b.aux[i] + V * h);
        const double r_low = perp_high < l ? std::sqrt((l - perp_high) * (l + perp_high)) : 0.0;
        // u = (x - B_start).d - sqrt(l^2 - perp^2) (either branch: the sign of the root is immaterial).
        U[i] = r_low > 0.0 ? V * l / r_low : kInf;
        U2[i] = r_low > 0.0 ? A + (V * V + perp_high * A) / r_low + perp_high * perp_high * V * V / (r_low * r_low * r_low) : kInf;
        g_low[i] = r_low / l;
        S1[i] = V + U[i];
        S2[i] = A + U2[i];
        Q1[i] = Q2[i] = 0.0;  // |strut| = l
        q_low[i] = q_high[i] = l;
        P1[i] = std::max(V, U[i]);
        P2[i] = std::max(A, U2[i]);
      } else {
        q_low[i] = 0.5 * (a.aux[i] + b.aux[i] - V * h);
        q_high[i] = 0.5 * (a.aux[i] + b.aux[i] + V * h);
        U[i] = U2[i] = 0.0;
        S1[i] = P1[i] = V;
        S2[i] = P2[i] = A;
        Q1[i] = V;
        Q2[i] = q_low[i] > 0.0 ? V * V / q_low[i] + A : kInf;  // q'' = (|x'|^2 - (u.x')^2) / q + u.x''
        g_low[i] = 1.0;
      }
      W[i] = q_low[i] > 0.0 ? S1[i] / q_low[i] : kInf;
      // Unit strut n = v / |v|: |n''| <= |v''| / |v| + 2 |v'|^2 / |v|^2 (guideway: |v| = l, n'' = v'' / l).
      if constexpr (kGuideway) N2[i] = S2[i] / q_low[i];
      else N2[i] = q_low[i] > 0.0 ? S2[i] / q_low[i] + 2.0 * W[i] * W[i] : kInf;
    }
    for (int j = 0; j < kCount; ++j) {
      const Slot& sl = slots_[j];
      if (!sl.active) continue;
      const int i = sl.leg;
      double L = kInf, K = kInf;
      if (j < kLegBlock) {
        if constexpr (kGuideway) {
          if (j < 6) {  // l^2 - perp^2: |(perp^2)'| <= 2 perp V, -(perp^2)'' <= 2 perp A
            const double perp_high = 0.5 * (a.aux[i] + b.aux[i] + speed_[i] * h);
            L = 2.0 * perp_high * speed_[i];
            K = 2.0 * perp_high * accel_[i];
          } else {
            L = U[i];
            K = U2[i];
          }
        } else {
          L = speed_[i];
          K = j < 6 ? Q2[i] : accel_[i];  // (q - qmin)'' = q'' <= Q2; (qmax - q)'' = -q'' <= A
        }
      } else if (j < kPairsAt) {
        if (sl.reason == MoveLimit::BaseJoint) {  // strut . a - cos(gamma) |strut|
          const double c = std::abs(cos_base_);
          L = S1[i] + c * Q1[i];
          K = S2[i] + c * Q2[i];
        } else {  // -strut . (R a) - cos(gamma) |strut|, (R a)' <= |w|, (R a)'' <= |w|^2
          const double c = std::abs(cos_platform_);
          L = S1[i] + q_high[i] * omega_ + c * Q1[i];
          K = S2[i] + 2.0 * S1[i] * omega_ + q_high[i] * omega_ * omega_ + c * Q2[i];
        }
      } else if (j < kSigma) {
        // Distance of two segments: a minimum over point pairs of |D|, each with |D|' <= P1_i + P1_j and
        // |D|'' <= |D'|^2 / |D| + |D''|, |D| >= the distance's first-order lower bound.
        L = P1[sl.leg] + P1[sl.other];
        const double distance_low = 0.5 * (a.m[j] + b.m[j] - L * h) + model_.geometry().joint_limits.strut_diameter;
        K = distance_low > 0.0 ? L * L / distance_low + P2[sl.leg] + P2[sl.other] : kInf;
      } else if (j == kSigma) {
        if (sigma_clean(a, b, h, relaxed ? -eps_[j] : 0.0, W, N2, g_low)) continue;
        return false;
      } else {
        L = std::abs(move_.pivot_travel[sl.leg]);
        K = 0.0;
      }
      const double floor = relaxed ? -eps_[j] : 0.0;
      const bool first = 0.5 * (a.m[j] + b.m[j] - L * h) > floor;
      const bool second = std::min(a.m[j], b.m[j]) - 0.125 * K * h * h > floor;
      if (!first && !second) return false;
    }
    return true;
  }

  bool any_active() const noexcept { return any_active_; }

 private:
  /// sigma_min(J) - min_sigma > floor on [a, b] (J with rotational columns / Lc, as kinematic_metrics).
  /// Weyl: |sigma_min(J(s)) - sigma_min(J(t))| <= ||J(s) - J(t)||_2 <= |s - t| sup ||J'||_F, so with
  /// L >= sup ||J'||_F the first-order test holds and sigma_min >= sigma_low = (sigma(a) + sigma(b) - L h) / 2.
  /// Second order: sigma_min(s) = min over unit x of f_x(s) = |J(s) x|, and where f_x > 0
  ///   f_x'' = (|J' x|^2 - f_x'^2 + (J x).(J'' x)) / f_x <= ||J'||^2 / sigma_low + ||J''||_F = K,
  /// so each f_x lies above min(f_x(a), f_x(b)) - K h^2 / 8 >= min(sigma(a), sigma(b)) - K h^2 / 8, and so
  /// does their minimum (docs/controller.md).
  bool sigma_clean(const Sample& a, const Sample& b, double h, double floor, const LegVector& W, const LegVector& N2,
                   const LegVector& g_low) const noexcept {
    // Rows K_i = [n_i, (R p_i) x n_i / Lc] (the Stewart platform's J; the guideway's J has K_i / (n_i.d_i)):
    // |n'| <= W, |n''| <= N2, |((R p) x n)'| <= |w x p| + |p| W,
    // |((R p) x n)''| <= |w x (w x p)| + 2 |w x p| W + |p| N2.
    double k1 = 0.0, k2 = 0.0, j1 = 0.0, j2 = 0.0;
    for (int i = 0; i < kNumLegs; ++i) {
      const double rot1 = (swing_[i] + radius_[i] * W[i]) / length_scale_;
      const double rot2 = (swing2_[i] + 2.0 * swing_[i] * W[i] + radius_[i] * N2[i]) / length_scale_;
      const double r1 = std::hypot(W[i], rot1), r2 = std::hypot(N2[i], rot2);
      k1 += r1 * r1;
      k2 += r2 * r2;
      if constexpr (kGuideway) {
        // J_i = K_i / g, g = n.d: |g| >= g_low, |g'| <= |n'| <= W, |g''| <= N2, |K_i| <= rho; then
        // (K/g)' = K'/g - K g'/g^2 and (K/g)'' = K''/g - 2 K' g'/g^2 - K g''/g^2 + 2 K g'^2/g^3.
        const double g = g_low[i], rho = std::sqrt(1.0 + (radius_[i] / length_scale_) * (radius_[i] / length_scale_));
        const double d1 = g > 0.0 ? r1 / g + rho * W[i] / (g * g) : kInf;
        const double d2 = g > 0.0 ? r2 / g + (2.0 * r1 * W[i] + rho * N2[i]) / (g * g) + 2.0 * rho * W[i] * W[i] / (g * g * g) : kInf;
        j1 += d1 * d1;
        j2 += d2 * d2;
      }
    }
    if constexpr (!kGuideway) j1 = k1, j2 = k2;
    const double min_sigma = options_.min_sigma;
    auto proved = [&](double sigma_a, double sigma_b, double rate, double curvature) {
      const double ma = sigma_a - min_sigma, mb = sigma_b - min_sigma;
      if (0.5 * (ma + mb - rate * h) > floor) return true;
      const double sigma_low = 0.5 * (sigma_a + sigma_b - rate * h);
      if (!(sigma_low > 0.0)) return false;
      const double K = rate * rate / sigma_low + curvature;
      return std::min(ma, mb) - 0.125 * K * h * h > floor;
    };
    const double sigma_a = a.m[kSigma] + min_sigma, sigma_b = b.m[kSigma] + min_sigma;
    if (proved(sigma_a, sigma_b, std::sqrt(j1), std::sqrt(j2))) return true;
    // Guideway: sigma_min(J) >= sigma_min(K) / max |n.d| >= sigma_min(K), so proving K's margin suffices;
    // K stays smooth where a strut turns perpendicular to its guideway (g -> 0).
    if constexpr (kGuideway) return proved(a.sigma_k, b.sigma_k, std::sqrt(k1), std::sqrt(k2));
    return false;
  }

  const Model& model_;
  const StraightMove& move_;
  const MoveOptions& options_;
  std::array<Slot, kMaxMargins> slots_{};
  std::array<double, kMaxMargins> eps_{};
  std::array<std::array<int, 2>, kPairs> pair_{};
  LegVector speed_ = LegVector::Zero(), accel_ = LegVector::Zero(), radius_ = LegVector::Zero();
  LegVector swing_ = LegVector::Zero(), swing2_ = LegVector::Zero();
  Anchors directions_ = Anchors::Zero();
  double omega_ = 0.0, length_scale_ = 1.0, cos_base_ = 1.0, cos_platform_ = 1.0;
  bool any_active_ = false;
};


}  // namespace hexapod::detail
