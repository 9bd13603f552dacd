// The eight-lane kernels of the path tracker (all_solutions/lane_kernels.inc) for AVX2 + FMA (cpp/CMakeLists.txt adds -mavx2 -mfma on x86-64).
#if defined(HEXAPOD_LANES_X86)
#define HEXAPOD_LANE_ISA avx2
#define HEXAPOD_LANE_ISA_NAME "avx2"
#include "all_solutions/lane_kernels.inc"
#endif
