// The graph rebuild kernels built for the avx512 level (flags in core/CMakeLists.txt).
#define KS_ISA_NS isa_avx512
#define KS_ISA_TABLE kGraphKernelsAvx512
#include "core/graph/graph_kernels_body.h"
