#include "core/graph/graph_kernels.h"

namespace ks::graph_detail {

const GraphKernels& graph_kernels(Isa isa) {
  switch (isa) {
    case Isa::baseline:
      return kGraphKernelsBaseline;
    case Isa::avx2:
      return kGraphKernelsAvx2;
    case Isa::avx512:
      return kGraphKernelsAvx512;
  }
  return kGraphKernelsBaseline;
}

}  // namespace ks::graph_detail
