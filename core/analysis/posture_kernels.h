#pragma once
// The hot loops of a posture tile (internal to core/analysis, used by posture_tile_kernel.cpp),
// built once per instruction set: posture_kernels_baseline.cpp, _avx2.cpp and _avx512.cpp
// compile posture_kernels_body.h with their own flags into their own namespaces, and
// posture_kernels(isa) hands out the matching table. Plain pointers in and out: the ISA
// translation units instantiate no template that another translation unit also instantiates,
// so the linker cannot pick an AVX-512 copy for the baseline path.

#include <cstdint>

#include "core/base/cpu_isa.h"

namespace ks::posture_detail {

/// Joints per frame in the packed coordinates (kRoleCount; checked where both are visible).
inline constexpr int kKernelRoles = 16;

/// D's terms of the row anchor: its window mean (block coordinates) and spread.
struct KernelRow {
  /// Window mean of x, m.
  double mean_x;
  /// Window mean of z, m.
  double mean_z;
  /// Window spread Σ|p − mean|², m².
  double spread;
};

/// The column anchors' terms, one entry per valid column.
struct KernelColumns {
  /// Window sums of x.
  const double* sx;
  /// Window sums of z.
  const double* sz;
  /// Window spreads (+inf without a window).
  const double* spread;
};

/// One instruction set's kernels.
struct PostureKernels {
  /// g12 (rows × 2·cols, row-major) = row_coords[:, 0:32] · col_partners^T and g3 (rows × cols,
  /// row-major) = row_coords[:, 32:48] · col_coords[:, 32:48]^T; coordinates are column-major
  /// (frames × 48, partners 2·cols × 32), as posture_blocks packs them.
  void (*products)(const float* row_coords, int64_t row_frames, const float* col_coords,
                   const float* col_partners, int64_t col_frames, float* g12, float* g3);
  /// s_i[v] = Σ_k p_i(k)[v] for the 35 diagonal steps k = −17 … 17: p12(k) points into g12
  /// at row ir + k, column offset + k; `stride` is col_frames.
  void (*first_row_sums)(const float* g12, const float* g3, int64_t ir, int64_t offset,
                         int64_t stride, int64_t count, double* s1, double* s2, double* s3);
  /// For v ≥ 1: n·[v] = o·[v − 1] + plus·[v] − minus·[v] for the three sums, and d[v] = D.
  void (*slide_and_measure)(const double* o1, const double* o2, const double* o3, const float* p1,
                            const float* m1, const float* p2, const float* m2, const float* p3,
                            const float* m3, double* n1, double* n2, double* n3, KernelColumns cols,
                            KernelRow row, double* d, int64_t count);
  /// d[v] = D from the sums for v in [0, count).
  void (*distance_row)(const double* s1, const double* s2, const double* s3, KernelColumns cols,
                       KernelRow row, double* d, int64_t count);
  /// maybe[t] = 1 when mid[w0 + t] is finite and not above any of its 8 neighbours (up, mid and
  /// down rows), else 0, for t in [0, n); returns how many of those n cells are finite.
  int64_t (*minimum_mask)(const double* up, const double* mid, const double* down, int64_t w0,
                          int64_t n, int64_t* maybe);
  /// lo = min(lo, x[·]) and hi = max(hi, finite x[·]).
  void (*reduce_min_max)(const double* x, int64_t n, double* lo, double* hi);
};

/// The kernels of each level (defined in their own translation units).
extern const PostureKernels kPostureKernelsBaseline;
extern const PostureKernels kPostureKernelsAvx2;
extern const PostureKernels kPostureKernelsAvx512;

/// The kernels of level `isa`.
const PostureKernels& posture_kernels(Isa isa);

}  // namespace ks::posture_detail
