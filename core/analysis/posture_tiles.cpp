#include "core/analysis/posture_tiles.h"

#ifdef __linux__
#include <sys/mman.h>
#endif

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/analysis/posture_blocks.h"
#include "core/analysis/posture_distance.h"

namespace ks {

using posture_detail::kWindowPoints;
using posture_detail::PostureBlock;
using posture_detail::PostureLibrary;

namespace {

using RowMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kHalf = kWindowHalfWidth;

// One ordered window pair found by a tile (global frame indices).
struct PairRecord {
  int32_t src = 0;
  int32_t dst = 0;
  double distance = 0.0;
  float theta = 0.0f;
  float x0 = 0.0f;
  float z0 = 0.0f;
};

// What one tile hands to the merge.
struct TileOutput {
  std::vector<PairRecord> forward;   // minima of the (A, B) grid: sources in the row block
  std::vector<PairRecord> backward;  // minima of the (B, A) grid: sources in the column block
  std::vector<PairRecord> every_pair;
  double distance_min = kInf;
  double distance_max = -kInf;
  int64_t pairs = 0;  // unordered cells (a < b) computed
  double gemm_seconds = 0.0;
  double tile_seconds = 0.0;
};

// Per-worker memory, reused from tile to tile so the hot loop never allocates.
struct TileScratch {
  std::vector<float> g12, g3;                      // frame-pair products
  std::vector<double> sums[6];                     // window sums of two consecutive rows
  std::vector<double> ring[3];                     // D of three consecutive rows, +inf padded
  std::vector<double> inf_row;                     // a row of +inf (no neighbour)
  std::vector<double> col_sx, col_sz, col_spread;  // column anchors' window data
  std::vector<int64_t> maybe;                      // cells of one row that may be minima
};

template <class T>
void ensure_size(std::vector<T>& v, size_t n) {
  if (v.size() < n) v.resize(n);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double wrap_angle(double a) {
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  if (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  return a;
}

// The tile of row block `bi` and column block `bj` (bi ≤ bj).
class TileKernel {
 public:
  TileKernel(const PostureLibrary& lib, const PostureBlock& rows, const PostureBlock& cols,
             bool diagonal, bool keep_every_pair, TileScratch& s, TileOutput& out)
      : lib_(lib),
        R_(rows),
        C_(cols),
        diagonal_(diagonal),
        keep_all_(keep_every_pair),
        s_(s),
        out_(out) {}

  void run() {
    const int64_t F = lib_.frame_count;
    r0_ = R_.anchor_begin;
    r1_ = R_.anchor_end;
    c0_ = C_.anchor_begin;
    c1_ = C_.anchor_end;
    const int64_t ru0 = std::max<int64_t>(kHalf, r0_ - 1);
    const int64_t ru1 = std::min<int64_t>(F - kHalf, r1_ + 1);
    cv0_ = std::max<int64_t>(kHalf, c0_ - 1);
    cv1_ = std::min<int64_t>(F - kHalf, c1_ + 1);
    if (ru0 >= ru1 || cv0_ >= cv1_) return;

    multiply();
    prepare_rows();

    double* old_sums[3] = {s_.sums[0].data(), s_.sums[1].data(), s_.sums[2].data()};
    double* new_sums[3] = {s_.sums[3].data(), s_.sums[4].data(), s_.sums[5].data()};
    for (int64_t a = ru0; a < ru1; ++a) {
      if (a == ru0) {
        first_row_sums(a, new_sums);
        distance_row(a, new_sums, ring(a));
      } else {
        next_row(a, old_sums, new_sums, ring(a));
      }
      const int64_t prev = a - 1;
      if (prev >= ru0 && prev >= r0_ && prev < r1_) {
        test_row(prev, prev - 1 >= ru0 ? ring(prev - 1) : s_.inf_row.data(), ring(prev), ring(a),
                 old_sums);
      }
      std::swap(old_sums, new_sums);
    }
    const int64_t last = ru1 - 1;
    if (last >= r0_ && last < r1_) {
      // The row below the last one has no valid window (end of the library).
      test_row(last, last - 1 >= ru0 ? ring(last - 1) : s_.inf_row.data(), ring(last),
               s_.inf_row.data(), old_sums);
    }
  }

 private:
  double* ring(int64_t a) { return s_.ring[a % 3].data(); }

  void multiply() {
    const auto t0 = std::chrono::steady_clock::now();
    nr_ = R_.frame_end - R_.frame_begin;
    nc_ = C_.frame_end - C_.frame_begin;
    ensure_size(s_.g12, static_cast<size_t>(nr_ * 2 * nc_));
    ensure_size(s_.g3, static_cast<size_t>(nr_ * nc_));
    Eigen::Map<RowMatrixF> g12(s_.g12.data(), nr_, 2 * nc_);
    Eigen::Map<RowMatrixF> g3(s_.g3.data(), nr_, nc_);
    g12.noalias() = R_.coords.leftCols(2 * kRoleCount) * C_.partners.transpose();
    g3.noalias() = R_.coords.rightCols(kRoleCount) * C_.coords.rightCols(kRoleCount).transpose();
    out_.gemm_seconds += seconds_since(t0);
  }

  void prepare_rows() {
    ncv_ = cv1_ - cv0_;
    const int64_t width = (c1_ - c0_) + 2;  // D row: columns c0 − 1 … c1, index b − (c0 − 1)
    for (auto& v : s_.sums) ensure_size(v, static_cast<size_t>(ncv_));
    for (auto& r : s_.ring) {
      ensure_size(r, static_cast<size_t>(width));
      std::fill(r.begin(), r.begin() + width, kInf);
    }
    ensure_size(s_.inf_row, static_cast<size_t>(width));
    std::fill(s_.inf_row.begin(), s_.inf_row.begin() + width, kInf);
    ensure_size(s_.maybe, static_cast<size_t>(width));
    ensure_size(s_.col_sx, static_cast<size_t>(ncv_));
    ensure_size(s_.col_sz, static_cast<size_t>(ncv_));
    ensure_size(s_.col_spread, static_cast<size_t>(ncv_));
    for (int64_t v = 0; v < ncv_; ++v) {
      const int64_t b = cv0_ + v;
      s_.col_sx[v] = C_.sum_x[b - C_.frame_begin];
      s_.col_sz[v] = C_.sum_z[b - C_.frame_begin];
      s_.col_spread[v] = lib_.spread[b];
    }
    w_offset_ = cv0_ - (c0_ - 1);
    col0_ = cv0_ - C_.frame_begin;
  }

  // Window sums of row `a` straight from the products (35 terms per diagonal).
  void first_row_sums(int64_t a, double* const out[3]) {
    for (int i = 0; i < 3; ++i) std::fill(out[i], out[i] + ncv_, 0.0);
    const int64_t ir = a - R_.frame_begin;
    for (int k = -kHalf; k <= kHalf; ++k) {
      const float* p12 = s_.g12.data() + (ir + k) * 2 * nc_ + col0_ + k;
      const float* p3 = s_.g3.data() + (ir + k) * nc_ + col0_ + k;
      double* s1 = out[0];
      double* s2 = out[1];
      double* s3 = out[2];
      for (int64_t v = 0; v < ncv_; ++v) {
        s1[v] += p12[v];
        s2[v] += p12[nc_ + v];
        s3[v] += p3[v];
      }
    }
  }

  // Window sums and D of row `a` from the sums of row a − 1: each diagonal gains the product
  // entering the window and loses the one leaving it (column 0 has no predecessor and is summed
  // directly); D is evaluated in the same pass.
  void next_row(int64_t a, double* const old_sums[3], double* const out[3], double* ring_row) {
    const int64_t ir = a - R_.frame_begin;
    double d1 = 0.0, d2 = 0.0, d3 = 0.0;
    for (int k = -kHalf; k <= kHalf; ++k) {
      const float* p12 = s_.g12.data() + (ir + k) * 2 * nc_ + col0_ + k;
      d1 += p12[0];
      d2 += p12[nc_];
      d3 += s_.g3[(ir + k) * nc_ + col0_ + k];
    }
    out[0][0] = d1;
    out[1][0] = d2;
    out[2][0] = d3;
    const float* plus12 = s_.g12.data() + (ir + kHalf) * 2 * nc_ + col0_ + kHalf;
    const float* minus12 = s_.g12.data() + (ir - kHalf - 1) * 2 * nc_ + col0_ - kHalf - 1;
    const float* plus3 = s_.g3.data() + (ir + kHalf) * nc_ + col0_ + kHalf;
    const float* minus3 = s_.g3.data() + (ir - kHalf - 1) * nc_ + col0_ - kHalf - 1;
    const RowTerms row = row_terms(a);
    double* d = ring_row + w_offset_;
    d[0] = cell_distance(d1, d2, d3, s_.col_sx[0], s_.col_sz[0], s_.col_spread[0], row);
    slide_and_measure(old_sums[0], old_sums[1], old_sums[2], plus12, minus12, plus12 + nc_,
                      minus12 + nc_, plus3, minus3, out[0], out[1], out[2], s_.col_sx.data(),
                      s_.col_sz.data(), s_.col_spread.data(), row, d, ncv_);
    mask_band(a, d);
  }

  // What D needs of the row anchor: its window mean (block coordinates) and spread.
  struct RowTerms {
    double mean_x, mean_z, spread;
  };

  RowTerms row_terms(int64_t a) const {
    return RowTerms{R_.sum_x[a - R_.frame_begin] / kWindowPoints,
                    R_.sum_z[a - R_.frame_begin] / kWindowPoints, lib_.spread[a]};
  }

  // The closed form of LMA_SPEC §9.2 from the window sums: s1 = Σ xx′+zz′, s2 = Σ xz′−zx′,
  // s3 = Σ yy′, and the column window's sums of x and z and spread. An anchor without a window
  // has spread +inf, which makes D +inf.
  static double cell_distance(double s1, double s2, double s3, double bx, double bz, double bs,
                              const RowTerms& row) {
    const double beta = s1 - (row.mean_x * bx + row.mean_z * bz);
    const double alpha = s2 - (row.mean_x * bz - bx * row.mean_z);
    const double dist = row.spread + bs - 2.0 * s3 - 2.0 * std::sqrt(alpha * alpha + beta * beta);
    return std::max(dist, 0.0);
  }

  // For v ≥ 1: n·[v] = o·[v − 1] + plus·[v] − minus·[v] (one step down every diagonal) for the
  // three sums, and d[v] from the new sums.
  static void slide_and_measure(const double* __restrict o1, const double* __restrict o2,
                                const double* __restrict o3, const float* __restrict p1,
                                const float* __restrict m1, const float* __restrict p2,
                                const float* __restrict m2, const float* __restrict p3,
                                const float* __restrict m3, double* __restrict n1,
                                double* __restrict n2, double* __restrict n3,
                                const double* __restrict bx, const double* __restrict bz,
                                const double* __restrict bs, const RowTerms row,
                                double* __restrict d, int64_t count) {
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

  // Same-clip band: D = +inf for |a − b| < 35. Other clips' anchors within 34 frames of a valid
  // anchor have no window anyway, so the band needs no clip test.
  void mask_band(int64_t a, double* d) const {
    const int64_t band0 = std::max(cv0_, a - (kSameClipBand - 1));
    const int64_t band1 = std::min(cv1_, a + kSameClipBand);
    for (int64_t b = band0; b < band1; ++b) d[b - cv0_] = kInf;
  }

  // lo = min(lo, x[·]) and hi = max(hi, finite x[·]) in eight lanes, so that it vectorises
  // without reassociating floating-point min/max (which the compiler will not do on its own).
  static void reduce_min_max(const double* __restrict x, int64_t n, double& lo, double& hi) {
    double l[8], h[8];
    for (int k = 0; k < 8; ++k) {
      l[k] = lo;
      h[k] = hi;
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
      lo = std::min(lo, l[k]);
      hi = std::max(hi, h[k]);
    }
  }

  // D of the first row from its window sums.
  void distance_row(int64_t a, double* const sums[3], double* ring_row) {
    double* __restrict d = ring_row + w_offset_;
    const RowTerms row = row_terms(a);
    const double* __restrict s1 = sums[0];
    const double* __restrict s2 = sums[1];
    const double* __restrict s3 = sums[2];
    const double* __restrict bx = s_.col_sx.data();
    const double* __restrict bz = s_.col_sz.data();
    const double* __restrict bs = s_.col_spread.data();
    for (int64_t v = 0; v < ncv_; ++v)
      d[v] = cell_distance(s1[v], s2[v], s3[v], bx[v], bz[v], bs[v], row);
    mask_band(a, d);
  }

  // Minimum test, reduction and output for core row `a`, given the D rows above, at and below
  // it and the window sums of row a itself (needed for the alignment of what is emitted).
  void test_row(int64_t a, const double* up, const double* mid, const double* down,
                double* const sums_of_row[3]) {
    int64_t b0 = std::max(c0_, cv0_);
    if (diagonal_) b0 = std::max(b0, a + 1);  // the cells below the diagonal are transposes
    const int64_t b1 = std::min(c1_, cv1_);
    if (b0 >= b1) return;
    const int64_t w0 = b0 - (c0_ - 1);
    const int64_t n = b1 - b0;
    int64_t* __restrict maybe = s_.maybe.data();
    int64_t finite = 0;
    // Vectorised pass: a cell can only be a minimum if it is not above its smallest neighbour;
    // the exact raster-order test runs on those few cells only.
    for (int64_t t = 0; t < n; ++t) {
      const int64_t w = w0 + t;
      const double c = mid[w];
      const double m =
          std::min(std::min(std::min(up[w - 1], up[w]), std::min(up[w + 1], mid[w - 1])),
                   std::min(std::min(mid[w + 1], down[w - 1]), std::min(down[w], down[w + 1])));
      const int64_t is_finite = c < kInf;
      maybe[t] = (c <= m) & is_finite;
      finite += is_finite;
    }
    out_.pairs += finite;
    reduce_min_max(mid + w0, n, out_.distance_min, out_.distance_max);
    if (keep_all_) {
      for (int64_t t = 0; t < n; ++t) {
        if (mid[w0 + t] < kInf)
          emit(a, b0 + t, mid[w0 + t], exact_flags(up, mid, down, w0 + t, maybe[t]), true,
               sums_of_row);
      }
      return;
    }
    // Few cells pass the first test (about one per row): skip eight at a time.
    for (int64_t t0 = 0; t0 < n; t0 += 8) {
      const int64_t t1 = std::min<int64_t>(n, t0 + 8);
      int64_t any = 0;
      for (int64_t t = t0; t < t1; ++t) any |= maybe[t];
      if (any == 0) continue;
      for (int64_t t = t0; t < t1; ++t) {
        if (maybe[t] == 0) continue;
        const uint8_t flags = exact_flags(up, mid, down, w0 + t, 1);
        if (flags != 0) emit(a, b0 + t, mid[w0 + t], flags, false, sums_of_row);
      }
    }
  }

  // Which grids cell w of the middle row is a minimum of: bit 0 for (A, B), bit 1 for (B, A).
  static uint8_t exact_flags(const double* up, const double* mid, const double* down, int64_t w,
                             int64_t maybe) {
    if (maybe == 0) return 0;
    const double c = mid[w];
    // (A, B) raster order: strictly below row a − 1 and (a, b − 1), not above the rest.
    // (B, A) is the transpose: (a + 1, b − 1) comes before and (a − 1, b + 1) after.
    const bool common = c < up[w - 1] && c < up[w] && c < mid[w - 1] && c <= mid[w + 1] &&
                        c <= down[w] && c <= down[w + 1];
    const bool ab = common && c < up[w + 1] && c <= down[w - 1];
    const bool ba = common && c <= up[w + 1] && c < down[w - 1];
    return static_cast<uint8_t>(ab | (ba << 1));
  }

  void emit(int64_t a, int64_t b, double distance, uint8_t flags, bool all,
            double* const sums_of_row[3]) {
    const int64_t v = b - cv0_;
    const int64_t ra = a - R_.frame_begin;
    const int64_t cb = b - C_.frame_begin;
    const double rx = R_.sum_x[ra], rz = R_.sum_z[ra];
    const double cx = s_.col_sx[v], cz = s_.col_sz[v];
    const double beta = sums_of_row[0][v] - (rx * cx + rz * cz) / kWindowPoints;
    const double alpha = sums_of_row[1][v] - (rx * cz - cx * rz) / kWindowPoints;
    const double theta = wrap_angle(std::atan2(alpha, beta));
    const double cs = std::cos(theta), sn = std::sin(theta);
    // Translation in block coordinates, then moved back to world coordinates:
    // p_A = p̃_A + o_A and p_B = p̃_B + o_B, so t = t̃ + o_A − R o_B.
    const double ox_a = R_.origin_x[ra], oz_a = R_.origin_z[ra];
    const double ox_b = C_.origin_x[cb], oz_b = C_.origin_z[cb];
    const double tx = (rx - (cx * cs + cz * sn)) / kWindowPoints + ox_a - (ox_b * cs + oz_b * sn);
    const double tz = (rz - (-cx * sn + cz * cs)) / kWindowPoints + oz_a - (-ox_b * sn + oz_b * cs);
    // The inverse alignment (A onto B) is the exact optimum of the transposed pair.
    const double btx = -(tx * cs - tz * sn);
    const double btz = -(tx * sn + tz * cs);
    const PairRecord forward{
        static_cast<int32_t>(a),   static_cast<int32_t>(b), distance,
        static_cast<float>(theta), static_cast<float>(tx),  static_cast<float>(tz)};
    const PairRecord backward{static_cast<int32_t>(b),
                              static_cast<int32_t>(a),
                              distance,
                              static_cast<float>(wrap_angle(-theta)),
                              static_cast<float>(btx),
                              static_cast<float>(btz)};
    if (flags & 1) out_.forward.push_back(forward);
    if (flags & 2) out_.backward.push_back(backward);
    if (all) {
      out_.every_pair.push_back(forward);
      out_.every_pair.push_back(backward);
    }
  }

  const PostureLibrary& lib_;
  const PostureBlock& R_;
  const PostureBlock& C_;
  const bool diagonal_;
  const bool keep_all_;
  TileScratch& s_;
  TileOutput& out_;
  int64_t r0_ = 0, r1_ = 0, c0_ = 0, c1_ = 0, cv0_ = 0, cv1_ = 0;
  int64_t nr_ = 0, nc_ = 0, ncv_ = 0, w_offset_ = 0, col0_ = 0;
};

// Sorts records by (src, dst) without comparing all of them: a counting pass by source frame,
// then a sort by destination inside each (small) bucket.
std::vector<PairRecord> sort_by_source(std::vector<PairRecord>&& records, int64_t frame_count) {
  std::vector<int64_t> start(static_cast<size_t>(frame_count) + 1, 0);
  for (const PairRecord& r : records) ++start[r.src + 1];
  for (int64_t f = 0; f < frame_count; ++f) start[f + 1] += start[f];
  std::vector<PairRecord> sorted(records.size());
  std::vector<int64_t> next(start.begin(), start.end() - 1);
  for (const PairRecord& r : records) sorted[next[r.src]++] = r;
  for (int64_t f = 0; f < frame_count; ++f) {
    std::sort(sorted.begin() + start[f], sorted.begin() + start[f + 1],
              [](const PairRecord& x, const PairRecord& y) { return x.dst < y.dst; });
  }
  return sorted;
}

// v = n copies of value. The table columns are the only large fresh allocations of the
// analysis, and first touching fresh memory in 4 KiB pages costs more than filling it (a fault
// per page), so on Linux the untouched buffer is offered transparent huge pages first.
template <class T>
void assign_large(std::vector<T>& v, size_t n, T value) {
  std::vector<T>().swap(v);
  v.reserve(n);
#ifdef __linux__
  constexpr uintptr_t kHuge = uintptr_t{2} << 20;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(v.data()) + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(v.data()) + n * sizeof(T)) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
  v.assign(n, value);
}

// Gives every column of `table` n rows (style columns NaN), one column per pool item.
void size_table(CandidateTable& table, size_t n, ThreadPool& pool) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<int32_t>* ints[] = {&table.src_clip, &table.src_frame, &table.dst_clip,
                                  &table.dst_frame};
  std::vector<float>* floats[] = {&table.distance, &table.theta,   &table.x0,
                                  &table.z0,       &table.posture, &table.s_body,
                                  &table.s_effort, &table.s_shape, &table.s_space};
  pool.parallel_for(13, [&](int64_t k, int) {
    if (k < 4) {
      assign_large(*ints[k], n, int32_t{0});
    } else {
      assign_large(*floats[k - 4], n, k >= 9 ? nan : 0.0f);
    }
  });
}

// Writes `records` into rows offset … offset + size of a sized table.
void fill_rows(const std::vector<PairRecord>& records, const PostureLibrary& lib, double d_min,
               double d_max, CandidateTable& table, size_t offset) {
  const double range = d_max - d_min;
  for (size_t n = 0; n < records.size(); ++n) {
    const PairRecord& r = records[n];
    const size_t k = offset + n;
    const int32_t src_clip = lib.clip_of_frame[r.src];
    const int32_t dst_clip = lib.clip_of_frame[r.dst];
    table.src_clip[k] = src_clip;
    table.src_frame[k] = static_cast<int32_t>(r.src - lib.clip_begin[src_clip]);
    table.dst_clip[k] = dst_clip;
    table.dst_frame[k] = static_cast<int32_t>(r.dst - lib.clip_begin[dst_clip]);
    table.distance[k] = static_cast<float>(r.distance);
    table.theta[k] = r.theta;
    table.x0[k] = r.x0;
    table.z0[k] = r.z0;
    table.posture[k] = static_cast<float>(range > 0.0 ? 1.0 - (r.distance - d_min) / range : 1.0);
  }
}

// Index of tile (i, j), i ≤ j, in the row-major list of tiles on and above the diagonal.
int64_t tile_index(int64_t i, int64_t j, int64_t block_count) {
  return i * block_count - i * (i - 1) / 2 + (j - i);
}

}  // namespace

Status validate_posture_input(std::span<const CanonicalMotion> clips,
                              const PostureOptions& options) {
  if (clips.empty()) return Error{"posture analysis: the library has no clip"};
  if (!(options.min_posture >= 0.0 && options.min_posture <= 1.0)) {
    return Error{"posture analysis: the posture floor must be in [0, 1], got " +
                 std::to_string(options.min_posture)};
  }
  if (options.tile_anchors < 16 || options.tile_anchors > 4096) {
    return Error{"posture analysis: tile size must be in [16, 4096] anchors, got " +
                 std::to_string(options.tile_anchors)};
  }
  int64_t frames = 0;
  for (size_t c = 0; c < clips.size(); ++c) {
    if (Status s = validate_posture_motion(clips[c], "clip " + std::to_string(c)); !s) return s;
    frames += clips[c].frame_count;
  }
  if (frames >= (int64_t{1} << 31)) {
    return Error{"posture analysis: " + std::to_string(frames) + " frames is too many"};
  }
  return Ok{};
}

Result<PostureAnalysis> analyze_posture(std::span<const CanonicalMotion> clips,
                                        const PostureOptions& options) {
  if (Status s = validate_posture_input(clips, options); !s) return s.error();
  PostureAnalysis result;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto cancelled = [&]() {
    PostureAnalysis r;
    r.cancelled = true;
    r.distance_min = r.distance_max = nan;
    return r;
  };
  if (cancel_requested(options.cancel)) return cancelled();

  auto t0 = std::chrono::steady_clock::now();
  const PostureLibrary lib = posture_detail::prepare_posture_library(clips, options.tile_anchors);
  result.stats.prepare_seconds = seconds_since(t0);
  if (cancel_requested(options.cancel)) return cancelled();

  // Tiles on and above the block diagonal, in row-major order.
  const int64_t nb = static_cast<int64_t>(lib.blocks.size());
  std::vector<std::pair<int32_t, int32_t>> tiles;
  tiles.reserve(static_cast<size_t>(nb * (nb + 1) / 2));
  for (int64_t i = 0; i < nb; ++i)
    for (int64_t j = i; j < nb; ++j)
      tiles.emplace_back(static_cast<int32_t>(i), static_cast<int32_t>(j));

  ThreadPool& pool = options.pool != nullptr ? *options.pool : shared_thread_pool();
  std::vector<TileScratch> scratch(static_cast<size_t>(pool.thread_count()));
  std::vector<TileOutput> outputs(tiles.size());
  t0 = std::chrono::steady_clock::now();
  const bool complete = pool.parallel_for(
      static_cast<int64_t>(tiles.size()),
      [&](int64_t item, int worker) {
        const auto tile_t0 = std::chrono::steady_clock::now();
        const auto [bi, bj] = tiles[static_cast<size_t>(item)];
        TileOutput& out = outputs[static_cast<size_t>(item)];
        TileKernel(lib, lib.blocks[bi], lib.blocks[bj], bi == bj, options.keep_every_pair,
                   scratch[static_cast<size_t>(worker)], out)
            .run();
        out.tile_seconds = seconds_since(tile_t0);
      },
      options.cancel, options.progress);
  result.stats.tiles_seconds = seconds_since(t0);
  if (!complete) return cancelled();
  scratch.clear();

  t0 = std::chrono::steady_clock::now();
  double d_min = kInf, d_max = -kInf;
  int64_t pairs = 0, minima = 0;
  for (size_t t = 0; t < tiles.size(); ++t) {
    const TileOutput& out = outputs[t];
    d_min = std::min(d_min, out.distance_min);
    d_max = std::max(d_max, out.distance_max);
    pairs += out.pairs;
    minima += static_cast<int64_t>(out.forward.size() + out.backward.size());
    result.stats.gemm_thread_seconds += out.gemm_seconds;
    result.stats.tile_thread_seconds += out.tile_seconds;
    const PostureBlock& rb = lib.blocks[tiles[t].first];
    const PostureBlock& cb = lib.blocks[tiles[t].second];
    result.stats.gemm_flops += 2.0 * static_cast<double>(rb.frame_end - rb.frame_begin) *
                               static_cast<double>(cb.frame_end - cb.frame_begin) *
                               (2.0 * 2 * kRoleCount + kRoleCount);
  }
  result.stats.tiles = static_cast<int64_t>(tiles.size());
  result.window_pairs = 2 * pairs;
  result.local_minima = minima;
  if (pairs == 0) {
    result.distance_min = result.distance_max = nan;
    result.stats.merge_seconds = seconds_since(t0);
    return result;
  }
  result.distance_min = d_min;
  result.distance_max = d_max;

  // Keep minima with P ≥ floor, i.e. D ≤ D_min + (1 − floor)(D_max − D_min), tested on P itself
  // so that the table never holds a row whose stored P is below the floor.
  const double range = d_max - d_min;
  auto keep = [&](double d) {
    const double p = range > 0.0 ? 1.0 - (d - d_min) / range : 1.0;
    return p >= options.min_posture;
  };
  // Per source block, in parallel: the minima whose source lies in the block come from the
  // forward lists of the block's tile row and the backward lists of its tile column. Each block
  // sorts its own and writes them at its offset, so the table is the same for any thread count.
  // (Counted first so that the table is the only large allocation: fresh pages are costly.)
  auto for_each_source = [&](int64_t s, auto&& f) {
    for (int64_t j = s; j < nb; ++j)
      for (const PairRecord& r : outputs[tile_index(s, j, nb)].forward)
        if (keep(r.distance)) f(r);
    for (int64_t i = 0; i <= s; ++i)
      for (const PairRecord& r : outputs[tile_index(i, s, nb)].backward)
        if (keep(r.distance)) f(r);
  };
  std::vector<size_t> offset(static_cast<size_t>(nb) + 1, 0);
  const bool counted = pool.parallel_for(
      nb,
      [&](int64_t s, int) {
        size_t count = 0;
        for_each_source(s, [&](const PairRecord&) { ++count; });
        offset[s + 1] = count;
      },
      options.cancel);
  if (!counted) return cancelled();
  for (int64_t s = 0; s < nb; ++s) offset[s + 1] += offset[s];
  size_table(result.candidates, offset.back(), pool);
  std::vector<std::vector<PairRecord>> block_scratch(static_cast<size_t>(pool.thread_count()));
  const bool filled = pool.parallel_for(
      nb,
      [&](int64_t s, int worker) {
        std::vector<PairRecord>& mine = block_scratch[static_cast<size_t>(worker)];
        mine.clear();
        for_each_source(s, [&](const PairRecord& r) { mine.push_back(r); });
        std::sort(mine.begin(), mine.end(), [](const PairRecord& x, const PairRecord& y) {
          return x.src != y.src ? x.src < y.src : x.dst < y.dst;
        });
        fill_rows(mine, lib, d_min, d_max, result.candidates, offset[s]);
      },
      options.cancel);
  if (!filled) return cancelled();
  if (options.keep_every_pair) {
    std::vector<PairRecord> every;
    for (TileOutput& out : outputs)
      every.insert(every.end(), out.every_pair.begin(), out.every_pair.end());
    every = sort_by_source(std::move(every), lib.frame_count);
    size_table(result.every_pair, every.size(), pool);
    fill_rows(every, lib, d_min, d_max, result.every_pair, 0);
  }
  result.stats.merge_seconds = seconds_since(t0);
  return result;
}

}  // namespace ks
