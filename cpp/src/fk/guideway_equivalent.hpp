#pragma once
// The equivalent 6-6 of a guideway hexapod at given slider positions, defined once for the
// guideway FK and the guideway tracker (private header; defined in fk/guideway_fk.cpp).

#include "fk/build_model.hpp"
#include "hexapod/fk/model.hpp"
#include "hexapod/guideway.hpp"

namespace hexapod::detail {

/// How much of the FkModel to fill.
enum class EquivalentParts {
  Anchors,        ///< what the length residuals read: anchors, lengths, characteristic length
  ForSolve,       ///< also the pairwise distances of the no-real-solution test (build_fk_model)
  WithCanonical,  ///< also the canonical frames of formulation F2
};

/// Sliders held at s: base joints at the slider points B_i(s_i), the platform's anchors, every strut
/// of length l (min_length = max_length = l). Its J_q_x is singular exactly at the guideway's FK
/// singularities. With EquivalentParts::Anchors the other fields of `model` are left as they were.
/// Returns Ok, or InvalidInput for non-finite slider points (not checked with Anchors).
/// Real-time safe: no allocation, no exceptions.
Status guideway_equivalent(const GuidewayHexapod& hexapod, const LegVector& sliders, EquivalentParts parts,
                           FkModel& model) noexcept;

}  // namespace hexapod::detail
