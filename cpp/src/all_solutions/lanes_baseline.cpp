// The eight-lane kernels of the path tracker (all_solutions/lane_kernels.inc) for the instruction set the library is compiled for (SSE2 on x86-64).
#define HEXAPOD_LANE_ISA baseline
#define HEXAPOD_LANE_ISA_NAME "baseline"
#include "all_solutions/lane_kernels.inc"
