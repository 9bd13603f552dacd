#pragma once
// Private: how the solvers' precomputed model (hexapod/fk/model.hpp) is built from a geometry.

#include "hexapod/fk/model.hpp"

namespace hexapod::detail {

/// Fills `model` from anchors (base frame / tool frame). Computes the canonical data only when
/// `with_canonical`. Returns Ok or InvalidInput (non-finite anchors).
/// Real-time safe: no allocation, no exceptions.
Status build_fk_model(const Anchors& base, const Anchors& platform, double min_length, double max_length,
                      double characteristic_length, bool with_canonical, FkModel& model) noexcept;

/// Sets the anchors and their rows (FkModel::base_rows, platform_rows), nothing else.
/// Real-time safe.
inline void set_anchors(const Anchors& base, const Anchors& platform, FkModel& model) noexcept {
  model.base = base;
  model.platform = platform;
  model.base_rows = base.transpose();
  model.platform_rows = platform.transpose();
}

}  // namespace hexapod::detail
