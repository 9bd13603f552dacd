#pragma once
// Which instruction set the SIMD lane kernels use (all_solutions/lanes.hpp: the path tracker;
// fk/newton_lanes.hpp: the FK batches). Both compile their kernels once per instruction set and
// ask here which of them this CPU runs.

namespace hexapod::detail {

enum class LaneIsa { None, Baseline, Avx2, Avx512 };

/// The instruction set named "baseline", "avx2" or "avx512" when its kernels are built in and this
/// CPU runs them; None otherwise (also for a null or unknown name).
LaneIsa lane_isa_named(const char* name) noexcept;

/// The widest instruction set this CPU runs, unless the environment variable HEXAPOD_LANE_KERNELS
/// names another one it runs. Decided once per process.
LaneIsa chosen_lane_isa() noexcept;

}  // namespace hexapod::detail
