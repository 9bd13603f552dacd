// The eight-lane Newton kernels of the forward kinematics (fk/newton_lane_kernels.inc) for the instruction set the library is compiled for (SSE2 on x86-64).
// Compiled with -ffp-contract=off (cpp/CMakeLists.txt): no FMA, the scalar path's roundings.
#define HEXAPOD_LANE_ISA baseline
#define HEXAPOD_LANE_ISA_NAME "baseline"
#include "fk/newton_lane_kernels.inc"
#include "fk/sigma_lane_kernels.inc"  // sigma_min on the same lanes (fk/sigma_lanes.hpp)
