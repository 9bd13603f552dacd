// The eight-lane Newton kernels of the forward kinematics (fk/newton_lane_kernels.inc) for AVX2 + FMA (cpp/CMakeLists.txt adds -mavx2 -mfma on x86-64).
// Compiled with -ffp-contract=off (cpp/CMakeLists.txt): no FMA, the scalar path's roundings.
#if defined(HEXAPOD_LANES_X86)
#define HEXAPOD_LANE_ISA avx2
#define HEXAPOD_LANE_ISA_NAME "avx2"
#include "fk/newton_lane_kernels.inc"
#include "fk/sigma_lane_kernels.inc"  // sigma_min on the same lanes (fk/sigma_lanes.hpp)
#endif
