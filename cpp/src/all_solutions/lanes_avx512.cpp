// The eight-lane kernels of the path tracker (all_solutions/lane_kernels.inc) for AVX-512 (cpp/CMakeLists.txt adds -mavx512f -mavx512dq -mavx2 -mfma on x86-64).
#if defined(HEXAPOD_LANES_X86)
#define HEXAPOD_LANE_ISA avx512
#define HEXAPOD_LANE_ISA_NAME "avx512"
#include "all_solutions/lane_kernels.inc"
#endif
