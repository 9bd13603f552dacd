// The eight-lane Newton kernels of the forward kinematics (fk/newton_lane_kernels.inc) for AVX-512 (cpp/CMakeLists.txt adds -mavx512f -mavx512dq -mavx2 -mfma on x86-64).
// Compiled with -ffp-contract=off (cpp/CMakeLists.txt): no FMA, the scalar path's roundings.
#if defined(HEXAPOD_LANES_X86)
#define HEXAPOD_LANE_ISA avx512
#define HEXAPOD_LANE_ISA_NAME "avx512"
#include "fk/newton_lane_kernels.inc"
#include "fk/sigma_lane_kernels.inc"  // sigma_min on the same lanes (fk/sigma_lanes.hpp)
#endif
