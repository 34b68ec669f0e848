// The posture tile kernels of one instruction set. No include guard: posture_kernels_baseline,
// _avx2 and _avx512.cpp each include this once, after defining KS_ISA_NS (the namespace of their
// functions), KS_ISA_EIGEN (Eigen's namespace in that translation unit) and KS_ISA_TABLE (the
// table they define). Eigen is renamed because its templates are inline code with external
// linkage: with one name, the linker would keep whichever ISA's copy it met first for all.
// Nothing may include Eigen, or a header that does, before this file in those units.

#define Eigen KS_ISA_EIGEN
#include <Eigen/Core>

#include <cmath>
#include <cstdint>

#include "core/analysis/posture_kernels.h"

namespace ks::posture_detail::KS_ISA_NS {

using RowMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
constexpr double kInf = __builtin_inf();
constexpr int kHalf = 17;

void products(const float* row_coords, int64_t row_frames, const float* col_coords,
              const float* col_partners, int64_t col_frames, float* g12, float* g3) {
  Eigen::Map<RowMatrixF> m12(g12, row_frames, 2 * col_frames);
  Eigen::Map<RowMatrixF> m3(g3, row_frames, col_frames);
  const Eigen::Map<const Eigen::MatrixXf> rows(row_coords, row_frames, 3 * kKernelRoles);
  const Eigen::Map<const Eigen::MatrixXf> cols(col_coords, col_frames, 3 * kKernelRoles);
  const Eigen::Map<const Eigen::MatrixXf> partners(col_partners, 2 * col_frames, 2 * kKernelRoles);
  m12.noalias() = rows.leftCols(2 * kKernelRoles) * partners.transpose();
  m3.noalias() = rows.rightCols(kKernelRoles) * cols.rightCols(kKernelRoles).transpose();
}

void first_row_sums(const float* g12, const float* g3, int64_t ir, int64_t offset, int64_t stride,
                    int64_t count, double* __restrict s1, double* __restrict s2,
                    double* __restrict s3) {
  for (int64_t v = 0; v < count; ++v) s1[v] = s2[v] = s3[v] = 0.0;
  for (int k = -kHalf; k <= kHalf; ++k) {
    const float* __restrict p12 = g12 + (ir + k) * 2 * stride + offset + k;
    const float* __restrict p3 = g3 + (ir + k) * stride + offset + k;
    for (int64_t v = 0; v < count; ++v) {
      s1[v] += p12[v];
      s2[v] += p12[stride + v];
      s3[v] += p3[v];
    }
  }
}

inline double cell_distance(double s1, double s2, double s3, double bx, double bz, double bs,
                            const KernelRow& row) {
  const double beta = s1 - (row.mean_x * bx + row.mean_z * bz);
  const double alpha = s2 - (row.mean_x * bz - bx * row.mean_z);
  const double dist = row.spread + bs - 2.0 * s3 - 2.0 * std::sqrt(alpha * alpha + beta * beta);
  return dist > 0.0 ? dist : 0.0;
}

void slide_and_measure(const double* __restrict o1, const double* __restrict o2,
                       const double* __restrict o3, const float* __restrict p1,
                       const float* __restrict m1, const float* __restrict p2,
                       const float* __restrict m2, const float* __restrict p3,
                       const float* __restrict m3, double* __restrict n1, double* __restrict n2,
                       double* __restrict n3, KernelColumns cols, KernelRow row,
                       double* __restrict d, int64_t count) {
  const double* __restrict bx = cols.sx;
  const double* __restrict bz = cols.sz;
  const double* __restrict bs = cols.spread;
  for (int64_t v = 1; v < count; ++v) {
    const double s1 = o1[v - 1] + static_cast<double>(p1[v]) - static_cast<double>(m1[v]);
    const double s2 = o2[v - 1] + static_cast<double>(p2[v]) - static_cast<double>(m2[v]);
    const double s3 = o3[v - 1] + static_cast<double>(p3[v]) - static_cast<double>(m3[v]);
    n1[v] = s1;
    n2[v] = s2;
    n3[v] = s3;
    d[v] = cell_distance(s1, s2, s3, bx[v], bz[v], bs[v], row);
  }
}

void distance_row(const double* __restrict s1, const double* __restrict s2,
                  const double* __restrict s3, KernelColumns cols, KernelRow row,
                  double* __restrict d, int64_t count) {
  const double* __restrict bx = cols.sx;
  const double* __restrict bz = cols.sz;
  const double* __restrict bs = cols.spread;
  for (int64_t v = 0; v < count; ++v)
    d[v] = cell_distance(s1[v], s2[v], s3[v], bx[v], bz[v], bs[v], row);
}

inline double lesser(double a, double b) {
  return b < a ? b : a;
}

int64_t minimum_mask(const double* __restrict up, const double* __restrict mid,
                     const double* __restrict down, int64_t w0, int64_t n,
                     int64_t* __restrict maybe) {
  int64_t finite = 0;
  for (int64_t t = 0; t < n; ++t) {
    const int64_t w = w0 + t;
    const double c = mid[w];
    const double m = lesser(lesser(lesser(up[w - 1], up[w]), lesser(up[w + 1], mid[w - 1])),
                            lesser(lesser(mid[w + 1], down[w - 1]), lesser(down[w], down[w + 1])));
    const int64_t is_finite = c < kInf;
    maybe[t] = (c <= m) & is_finite;
    finite += is_finite;
  }
  return finite;
}

// Eight lanes, so that it vectorises without reassociating floating-point min/max (which the
// compiler will not do on its own).
void reduce_min_max(const double* __restrict x, int64_t n, double* lo, double* hi) {
  double l[8], h[8];
  for (int k = 0; k < 8; ++k) {
    l[k] = *lo;
    h[k] = *hi;
  }
  int64_t t = 0;
  for (; t + 8 <= n; t += 8) {
    for (int k = 0; k < 8; ++k) {
      const double c = x[t + k];
      l[k] = c < l[k] ? c : l[k];
      h[k] = (c < kInf && c > h[k]) ? c : h[k];
    }
  }
  for (; t < n; ++t) {
    const double c = x[t];
    l[0] = c < l[0] ? c : l[0];
    h[0] = (c < kInf && c > h[0]) ? c : h[0];
  }
  for (int k = 0; k < 8; ++k) {
    *lo = l[k] < *lo ? l[k] : *lo;
    *hi = h[k] > *hi ? h[k] : *hi;
  }
}

}  // namespace ks::posture_detail::KS_ISA_NS

namespace ks::posture_detail {

constinit const PostureKernels KS_ISA_TABLE = {
    KS_ISA_NS::products,     KS_ISA_NS::first_row_sums, KS_ISA_NS::slide_and_measure,
    KS_ISA_NS::distance_row, KS_ISA_NS::minimum_mask,   KS_ISA_NS::reduce_min_max};

}  // namespace ks::posture_detail

#undef Eigen
