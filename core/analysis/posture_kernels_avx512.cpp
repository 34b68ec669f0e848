// The posture tile kernels built for the avx512 level (flags in core/CMakeLists.txt).
#define KS_ISA_NS isa_avx512
#define KS_ISA_EIGEN ks_eigen_avx512
#define KS_ISA_TABLE kPostureKernelsAvx512
#include "core/analysis/posture_kernels_body.h"
