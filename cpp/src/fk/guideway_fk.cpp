#include "fk/build_model.hpp"
#include "hexapod/fk/guideway_fk.hpp"

#include <cmath>
#include <limits>

#include "fk/guideway_equivalent.hpp"
#include "fk/solve_steps.hpp"

namespace hexapod {

namespace detail {

Status guideway_equivalent(const GuidewayHexapod& hexapod, const LegVector& s, EquivalentParts parts,
                           FkModel& model) noexcept {
  const double l = hexapod.strut_length();
  if (parts != EquivalentParts::Anchors)
    return build_fk_model(hexapod.slider_points(s), hexapod.platform_anchors(), l, l, hexapod.characteristic_length(),
                          parts == EquivalentParts::WithCanonical, model);
  set_anchors(hexapod.slider_points(s), hexapod.platform_anchors(), model);
  model.min_length = model.max_length = l;
  model.characteristic_length = hexapod.characteristic_length();
  return Status::Ok;
}

}  // namespace detail

GuidewayForwardKinematics::GuidewayForwardKinematics(const GuidewayHexapod& hexapod, const FkOptions& options)
    : hexapod_(hexapod), options_(options) {
  validate_fk_options(options);
}

Status GuidewayForwardKinematics::solve(const LegVector& s, const Pose& guess, FkResult& out) const noexcept {
  return solve(s, guess, options_, out);
}

Status GuidewayForwardKinematics::solve(const LegVector& s, const Pose& guess, const FkOptions& options,
                                        FkResult& out) const noexcept {
  out = FkResult{};
  out.T_base_platform = guess;
  out.residual_norm = out.sigma_min = std::numeric_limits<double>::quiet_NaN();
  // Bad options or guess are InvalidInput before the stroke is looked at, as in ForwardKinematics
  // (found by fuzz_guideway_fk: out-of-range sliders with a NaN guess answered Unreachable).
  if (!s.allFinite() || check_fk_options(options) != Status::Ok || !guess.is_finite() ||
      rotation_defect(guess.rotation) > 1e-6)
    return out.status = Status::InvalidInput;
  if (options.check_stroke && ((s.array() < 0.0).any() || (s.array() > 1.0).any()))
    return out.status = Status::Unreachable;
  detail::FkModel model;
  const detail::EquivalentParts parts = options.formulation == Formulation::Canonical
                                            ? detail::EquivalentParts::WithCanonical
                                            : detail::EquivalentParts::ForSolve;
  if (detail::guideway_equivalent(hexapod_, s, parts, model) != Status::Ok) return out.status = Status::InvalidInput;
  const double l = hexapod_.strut_length();
  FkOptions inner = options;
  inner.check_stroke = false;  // every strut has length l exactly
  return detail::solve_fk(model, LegVector::Constant(l), guess, inner, out);
}

}  // namespace hexapod
