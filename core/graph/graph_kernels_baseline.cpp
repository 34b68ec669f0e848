// The graph rebuild kernels built for the baseline level (flags in core/CMakeLists.txt).
#define KS_ISA_NS isa_baseline
#define KS_ISA_TABLE kGraphKernelsBaseline
#include "core/graph/graph_kernels_body.h"
