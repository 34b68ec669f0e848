// The posture tile kernels built for the avx2 level (flags in core/CMakeLists.txt).
#define KS_ISA_NS isa_avx2
#define KS_ISA_EIGEN ks_eigen_avx2
#define KS_ISA_TABLE kPostureKernelsAvx2
#include "core/analysis/posture_kernels_body.h"
