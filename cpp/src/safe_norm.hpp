#pragma once
// Internal numeric helpers that stay accurate at the edges of the double range.
#include <cmath>

#include "hexapod/types.hpp"

namespace hexapod::detail {

/// Euclidean norm without overflow or underflow of the squares: the plain norm when the squares
/// are safe, else the norm of the vector scaled by its largest entry. Inf/NaN entries give inf/NaN.
/// Real-time safe: no allocation, no exceptions.
template <class Vector>
double safe_norm(const Vector& v) noexcept {
  const double plain = v.norm();
  if (plain > 1e-140 && plain < 1e140) return plain;
  const double scale = v.cwiseAbs().maxCoeff();
  if (!(scale > 0.0) || !std::isfinite(scale)) return scale == 0.0 ? 0.0 : plain;
  return scale * (v / scale).norm();
}

}  // namespace hexapod::detail
