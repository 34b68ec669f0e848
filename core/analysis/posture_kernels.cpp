#include "core/analysis/posture_kernels.h"

#include "core/motion/joint_map.h"

namespace ks::posture_detail {

static_assert(kKernelRoles == kRoleCount, "the kernels' packed frame is one of every role");

const PostureKernels& posture_kernels(Isa isa) {
  switch (isa) {
    case Isa::baseline:
      return kPostureKernelsBaseline;
    case Isa::avx2:
      return kPostureKernelsAvx2;
    case Isa::avx512:
      return kPostureKernelsAvx512;
  }
  return kPostureKernelsBaseline;
}

}  // namespace ks::posture_detail
