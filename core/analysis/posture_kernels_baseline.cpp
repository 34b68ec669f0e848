// The posture tile kernels built for the baseline level (flags in core/CMakeLists.txt).
#define KS_ISA_NS isa_baseline
#define KS_ISA_EIGEN ks_eigen_baseline
#define KS_ISA_TABLE kPostureKernelsBaseline
#include "core/analysis/posture_kernels_body.h"
