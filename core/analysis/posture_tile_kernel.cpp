#include "core/analysis/posture_tile_kernel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "core/analysis/posture_distance.h"

namespace ks::posture_detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kHalf = kWindowHalfWidth;

template <class T>
void ensure_size(std::vector<T>& v, size_t n) {
  if (v.size() < n) v.resize(n);
}

double wrap_angle(double a) {
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  if (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  return a;
}

// The tile of a row block and a column block (the row block first in anchor order).
class TileKernel {
 public:
  TileKernel(const PostureKernels& kernels, const PostureLibrary& lib, const PostureBlock& rows,
             const PostureBlock& cols, bool diagonal, bool keep_every_pair, TileScratch& scratch,
             TileOutput& out)
      : k_(kernels),
        lib_(lib),
        rows_(rows),
        cols_(cols),
        diagonal_(diagonal),
        keep_all_(keep_every_pair),
        scratch_(scratch),
        out_(out) {}

  void run() {
    const int64_t frames = lib_.frame_count;
    row_begin_ = rows_.anchor_begin;
    row_end_ = rows_.anchor_end;
    col_begin_ = cols_.anchor_begin;
    col_end_ = cols_.anchor_end;
    const int64_t row_valid_begin = std::max<int64_t>(kHalf, row_begin_ - 1);
    const int64_t row_valid_end = std::min<int64_t>(frames - kHalf, row_end_ + 1);
    col_valid_begin_ = std::max<int64_t>(kHalf, col_begin_ - 1);
    col_valid_end_ = std::min<int64_t>(frames - kHalf, col_end_ + 1);
    if (row_valid_begin >= row_valid_end || col_valid_begin_ >= col_valid_end_) return;

    multiply();
    prepare_rows();

    double* old_sums[3] = {scratch_.sums[0].data(), scratch_.sums[1].data(),
                           scratch_.sums[2].data()};
    double* new_sums[3] = {scratch_.sums[3].data(), scratch_.sums[4].data(),
                           scratch_.sums[5].data()};
    for (int64_t a = row_valid_begin; a < row_valid_end; ++a) {
      if (a == row_valid_begin) {
        first_row_sums(a, new_sums);
        distance_row(a, new_sums, ring(a));
      } else {
        next_row(a, old_sums, new_sums, ring(a));
      }
      const int64_t prev = a - 1;
      if (prev >= row_valid_begin && prev >= row_begin_ && prev < row_end_) {
        test_row(prev, prev - 1 >= row_valid_begin ? ring(prev - 1) : scratch_.inf_row.data(),
                 ring(prev), ring(a), old_sums);
      }
      std::swap(old_sums, new_sums);
    }
    const int64_t last = row_valid_end - 1;
    if (last >= row_begin_ && last < row_end_) {
      // The row below the last one has no valid window (end of the library).
      test_row(last, last - 1 >= row_valid_begin ? ring(last - 1) : scratch_.inf_row.data(),
               ring(last), scratch_.inf_row.data(), old_sums);
    }
  }

 private:
  double* ring(int64_t a) { return scratch_.ring[a % 3].data(); }

  void multiply() {
    const auto t0 = std::chrono::steady_clock::now();
    row_frames_ = rows_.frame_end - rows_.frame_begin;
    col_frames_ = cols_.frame_end - cols_.frame_begin;
    ensure_size(scratch_.g12, static_cast<size_t>(row_frames_ * 2 * col_frames_));
    ensure_size(scratch_.g3, static_cast<size_t>(row_frames_ * col_frames_));
    k_.products(rows_.coords.data(), row_frames_, cols_.coords.data(), cols_.partners.data(),
                col_frames_, scratch_.g12.data(), scratch_.g3.data());
    out_.gemm_seconds += seconds_since(t0);
  }

  void prepare_rows() {
    col_valid_count_ = col_valid_end_ - col_valid_begin_;
    const int64_t width =
        (col_end_ - col_begin_) + 2;  // D row: columns c0 − 1 … c1, index b − (c0 − 1)
    for (auto& v : scratch_.sums) ensure_size(v, static_cast<size_t>(col_valid_count_));
    for (auto& r : scratch_.ring) {
      ensure_size(r, static_cast<size_t>(width));
      std::fill(r.begin(), r.begin() + width, kInf);
    }
    ensure_size(scratch_.inf_row, static_cast<size_t>(width));
    std::fill(scratch_.inf_row.begin(), scratch_.inf_row.begin() + width, kInf);
    ensure_size(scratch_.maybe, static_cast<size_t>(width));
    ensure_size(scratch_.col_sx, static_cast<size_t>(col_valid_count_));
    ensure_size(scratch_.col_sz, static_cast<size_t>(col_valid_count_));
    ensure_size(scratch_.col_spread, static_cast<size_t>(col_valid_count_));
    for (int64_t v = 0; v < col_valid_count_; ++v) {
      const int64_t b = col_valid_begin_ + v;
      scratch_.col_sx[v] = cols_.sum_x[b - cols_.frame_begin];
      scratch_.col_sz[v] = cols_.sum_z[b - cols_.frame_begin];
      scratch_.col_spread[v] = lib_.spread[b];
    }
    ring_offset_ = col_valid_begin_ - (col_begin_ - 1);
    col_packed_offset_ = col_valid_begin_ - cols_.frame_begin;
  }

  // Window sums of row `a` straight from the products (35 terms per diagonal).
  void first_row_sums(int64_t a, double* const out[3]) {
    k_.first_row_sums(scratch_.g12.data(), scratch_.g3.data(), a - rows_.frame_begin,
                      col_packed_offset_, col_frames_, col_valid_count_, out[0], out[1], out[2]);
  }

  // Window sums and D of row `a` from the sums of row a − 1: each diagonal gains the product
  // entering the window and loses the one leaving it (column 0 has no predecessor and is summed
  // directly); D is evaluated in the same pass.
  void next_row(int64_t a, double* const old_sums[3], double* const out[3], double* ring_row) {
    const int64_t ir = a - rows_.frame_begin;
    double d1 = 0.0, d2 = 0.0, d3 = 0.0;
    for (int k = -kHalf; k <= kHalf; ++k) {
      const float* p12 = scratch_.g12.data() + (ir + k) * 2 * col_frames_ + col_packed_offset_ + k;
      d1 += p12[0];
      d2 += p12[col_frames_];
      d3 += scratch_.g3[(ir + k) * col_frames_ + col_packed_offset_ + k];
    }
    out[0][0] = d1;
    out[1][0] = d2;
    out[2][0] = d3;
    const float* plus12 =
        scratch_.g12.data() + (ir + kHalf) * 2 * col_frames_ + col_packed_offset_ + kHalf;
    const float* minus12 =
        scratch_.g12.data() + (ir - kHalf - 1) * 2 * col_frames_ + col_packed_offset_ - kHalf - 1;
    const float* plus3 =
        scratch_.g3.data() + (ir + kHalf) * col_frames_ + col_packed_offset_ + kHalf;
    const float* minus3 =
        scratch_.g3.data() + (ir - kHalf - 1) * col_frames_ + col_packed_offset_ - kHalf - 1;
    const KernelRow row = row_terms(a);
    double* d = ring_row + ring_offset_;
    k_.distance_row(&d1, &d2, &d3, columns(), row, d, 1);
    k_.slide_and_measure(old_sums[0], old_sums[1], old_sums[2], plus12, minus12,
                         plus12 + col_frames_, minus12 + col_frames_, plus3, minus3, out[0], out[1],
                         out[2], columns(), row, d, col_valid_count_);
    mask_band(a, d);
  }

  KernelRow row_terms(int64_t a) const {
    return KernelRow{rows_.sum_x[a - rows_.frame_begin] / kWindowPoints,
                     rows_.sum_z[a - rows_.frame_begin] / kWindowPoints, lib_.spread[a]};
  }

  KernelColumns columns() const {
    return KernelColumns{scratch_.col_sx.data(), scratch_.col_sz.data(),
                         scratch_.col_spread.data()};
  }

  // Same-clip band: D = +inf for |a − b| < 35. Other clips' anchors within 34 frames of a valid
  // anchor have no window anyway, so the band needs no clip test.
  void mask_band(int64_t a, double* d) const {
    const int64_t band0 = std::max(col_valid_begin_, a - (kSameClipBand - 1));
    const int64_t band1 = std::min(col_valid_end_, a + kSameClipBand);
    for (int64_t b = band0; b < band1; ++b) d[b - col_valid_begin_] = kInf;
  }

  // D of the first row from its window sums.
  void distance_row(int64_t a, double* const sums[3], double* ring_row) {
    double* d = ring_row + ring_offset_;
    k_.distance_row(sums[0], sums[1], sums[2], columns(), row_terms(a), d, col_valid_count_);
    mask_band(a, d);
  }

  // Minimum test, reduction and output for core row `a`, given the D rows above, at and below
  // it and the window sums of row a itself (needed for the alignment of what is emitted).
  void test_row(int64_t a, const double* up, const double* mid, const double* down,
                double* const sums_of_row[3]) {
    int64_t b0 = std::max(col_begin_, col_valid_begin_);
    if (diagonal_) b0 = std::max(b0, a + 1);  // the cells below the diagonal are transposes
    const int64_t b1 = std::min(col_end_, col_valid_end_);
    if (b0 >= b1) return;
    const int64_t w0 = b0 - (col_begin_ - 1);
    const int64_t n = b1 - b0;
    int64_t* __restrict maybe = scratch_.maybe.data();
    // Vectorised pass: a cell can only be a minimum if it is not above its smallest neighbour;
    // the exact raster-order test runs on those few cells only.
    const int64_t finite = k_.minimum_mask(up, mid, down, w0, n, maybe);
    out_.pairs += finite;
    k_.reduce_min_max(mid + w0, n, &out_.distance_min, &out_.distance_max);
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
    const int64_t v = b - col_valid_begin_;
    const int64_t ra = a - rows_.frame_begin;
    const int64_t cb = b - cols_.frame_begin;
    const double rx = rows_.sum_x[ra], rz = rows_.sum_z[ra];
    const double cx = scratch_.col_sx[v], cz = scratch_.col_sz[v];
    const double beta = sums_of_row[0][v] - (rx * cx + rz * cz) / kWindowPoints;
    const double alpha = sums_of_row[1][v] - (rx * cz - cx * rz) / kWindowPoints;
    const double theta = wrap_angle(std::atan2(alpha, beta));
    const double cs = std::cos(theta), sn = std::sin(theta);
    // Translation in block coordinates, then moved back to world coordinates:
    // p_A = p̃_A + o_A and p_B = p̃_B + o_B, so t = t̃ + o_A − R o_B.
    const double ox_a = rows_.origin_x[ra], oz_a = rows_.origin_z[ra];
    const double ox_b = cols_.origin_x[cb], oz_b = cols_.origin_z[cb];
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

  const PostureKernels& k_;
  const PostureLibrary& lib_;
  const PostureBlock& rows_;
  const PostureBlock& cols_;
  const bool diagonal_;
  const bool keep_all_;
  TileScratch& scratch_;
  TileOutput& out_;
  // Anchors of the tile: rows row_begin_ … row_end_ − 1, columns col_begin_ … col_end_ − 1.
  int64_t row_begin_ = 0, row_end_ = 0, col_begin_ = 0, col_end_ = 0;
  // Column anchors with a D value in the ring rows: the tile's columns, one halo anchor on each
  // side, clipped to the anchors that have a window.
  int64_t col_valid_begin_ = 0, col_valid_end_ = 0, col_valid_count_ = 0;
  // Packed frames of the row and column blocks (the GEMM sizes).
  int64_t row_frames_ = 0, col_frames_ = 0;
  // Index in a ring row of column col_valid_begin_, and its packed column in the products.
  int64_t ring_offset_ = 0, col_packed_offset_ = 0;
};

}  // namespace

void run_tile(const PostureKernels& kernels, const PostureLibrary& lib, const PostureBlock& rows,
              const PostureBlock& cols, bool diagonal, bool keep_every_pair, TileScratch& scratch,
              TileOutput& out) {
  TileKernel(kernels, lib, rows, cols, diagonal, keep_every_pair, scratch, out).run();
}

}  // namespace ks::posture_detail
