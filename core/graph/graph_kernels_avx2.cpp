// The graph rebuild kernels built for the avx2 level (flags in core/CMakeLists.txt).
#define KS_ISA_NS isa_avx2
#define KS_ISA_TABLE kGraphKernelsAvx2
#include "core/graph/graph_kernels_body.h"
