// Per-target bodies of GridFilterRows (Highway's skeleton pattern, as core/film_splat_simd.cpp).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/film_grid_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include <algorithm>
#include <vector>

#include "core/aligned_allocator.h"
#include "core/film_grid_lanes-inl.h"
#include "core/film_grid_simd.h"
#include "core/filter_gaussian-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// K + 1 source rows of weights and radiance (two output rows' sources), a ring of floats
// (what the weights and radiance are; double sums widen them exactly, and half the bytes
// stream through the cache): row sy sits in slot sy mod (K + 1). Each slot holds 3 + 2K
// arrays (r, g, b, the K column weights, the K row weights) of `stride` values; crop column c
// is at index pad + c, and the pads hold zeros (no sample there).
class SourceRing {
 public:
  SourceRing(const GridGeometry& geo, size_t lanes)
      : k_(geo.dmax - geo.dmin + 1),
        pad_(size_t(std::max(geo.dmax, -geo.dmin))),
        stride_((size_t(geo.width) + 2 * pad_ + 2 * lanes + lanes - 1) / lanes * lanes) {
    thread_local std::vector<float, AlignedAllocator<float>> storage;
    storage.resize(size_t(k_ + 1) * (3 + 2 * size_t(k_)) * stride_);
    data_ = storage.data();
  }
  int K() const { return k_; }
  size_t Pad() const { return pad_; }
  size_t Stride() const { return stride_; }
  // The slot holding row sy, at crop column 0 of its first array (a division: once per row).
  float* Slot(int sy) { return data_ + size_t(sy % (k_ + 1)) * (3 + 2 * size_t(k_)) * stride_ + pad_; }
  // Array a of a slot.
  float* Array(float* slot, int a) const { return slot + size_t(a) * stride_; }
  const float* Array(const float* slot, int a) const { return slot + size_t(a) * stride_; }
  static constexpr int kR = 0, kG = 1, kB = 2, kColumns = 3;
  int RowWeights() const { return kColumns + k_; }

 private:
  int k_;
  size_t pad_, stride_;
  float* data_;
};

// The box's weight on lanes: 1 for |x| <= radius, else 0 (Film's BoxFilterWeight).
template <class D>
class BoxLanes {
 public:
  using V = hn::Vec<D>;
  BoxLanes(D d, float radius) : radius_(hn::Set(d, radius)) {}
  HWY_INLINE V operator()(V x) const { return hn::IfThenElseZero(hn::Le(hn::Abs(x), radius_), hn::Set(D(), 1.0f)); }

 private:
  V radius_;
};

// Row sy of the run into its ring slot: for each sample the filter weights of the K columns
// and K rows of its window, zero outside its footprint; radiance and weights zero for pixels
// without a (valid) sample. kK is K when known at compile time (the common windows: the K
// offsets of a vector then run with constant bounds), else 0.
template <int kK, class Weight>
void FillRowT(SourceRing& ring, const GridRun& run, const GridGeometry& geo, float radius, const Weight& weight,
              int sy) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const size_t N = hn::Lanes(df);
  const int K = kK > 0 ? kK : ring.K();
  const int dmin = geo.dmin;
  const int64_t W = geo.width, rowFirst = int64_t(sy) * W;
  const int64_t cLo = std::max<int64_t>(0, int64_t(run.begin) - rowFirst);
  const int64_t cHi = std::min<int64_t>(W, int64_t(run.end) - rowFirst);
  const size_t pad = ring.Pad(), stride = ring.Stride();
  float* slot = ring.Slot(sy);
  float* const red = ring.Array(slot, SourceRing::kR);
  float* const green = ring.Array(slot, SourceRing::kG);
  float* const blue = ring.Array(slot, SourceRing::kB);
  float* const columns = ring.Array(slot, SourceRing::kColumns);
  float* const rows = ring.Array(slot, ring.RowWeights());
  for (int a = 0; a < ring.RowWeights() + K; ++a) {
    float* base = ring.Array(slot, a) - pad;
    std::fill(base, base + pad + size_t(cLo), 0.0f);
    std::fill(base + pad + size_t(cHi), base + stride, 0.0f);
  }
  const hn::RebindToUnsigned<decltype(df)> du;
  const Weight w = weight;  // a local copy: its constants stay in registers across the stores
  const auto iota = hn::Iota(di, 0);
  const auto half = hn::Set(df, 0.5f);
  const auto firstY = hn::Add(hn::Set(di, geo.y0 + sy), hn::Set(di, dmin));
  // (pixel + 0.5) at the window's first row, and the same plus the offset k: exact in float
  // (pixel coordinates stay far below 2^23), so the same bits as converting each pixel.
  const auto firstYh = hn::Add(hn::ConvertTo(df, firstY), half);
  for (int64_t c = cLo; c < cHi; c += int64_t(N)) {
    const size_t lanes = size_t(std::min<int64_t>(int64_t(N), cHi - c));
    const SampleLanes<decltype(df)> s(df, run, size_t(rowFirst + c) - run.begin, lanes, radius);
    const auto firstX = hn::Add(hn::Add(hn::Set(di, geo.x0 + int32_t(c)), iota), hn::Set(di, dmin));
    const auto firstXh = hn::Add(hn::ConvertTo(df, firstX), half);
    hn::StoreU(hn::IfThenElseZero(s.valid, s.r), df, red + c);
    hn::StoreU(hn::IfThenElseZero(s.valid, s.g), df, green + c);
    hn::StoreU(hn::IfThenElseZero(s.valid, s.b), df, blue + c);
    // Offset k of the window lies in the footprint [lo, hi] iff k - (lo - first) <= hi - lo as
    // unsigned numbers: one compare per offset. Lanes without a valid sample, or with an empty
    // footprint, start past every offset.
    const auto validI = hn::RebindMask(di, s.valid);
    auto range = [&](hn::Vec<decltype(di)> first, hn::Vec<decltype(di)> lo, hn::Vec<decltype(di)> hi,
                     hn::Vec<decltype(du)>* start, hn::Vec<decltype(du)>* span) {
      const auto some = hn::AndNot(hn::Lt(hi, lo), validI);
      *start = hn::BitCast(du, hn::IfThenElse(some, hn::Sub(lo, first), hn::Set(di, int32_t(1) << 30)));
      *span = hn::BitCast(du, hn::IfThenElseZero(some, hn::Sub(hi, lo)));
    };
    hn::Vec<decltype(du)> startX, spanX, startY, spanY;
    range(firstX, s.x0, s.x1, &startX, &spanX);
    range(firstY, s.y0, s.y1, &startY, &spanY);
    for (int k = 0; k < K; ++k) {
      // The weights of pixel (window start + k) on each axis: (pixel + 0.5) - p, as the scatter.
      const auto kU = hn::Set(du, uint32_t(k));
      const auto kF = hn::Set(df, float(k));
      const auto outX = hn::RebindMask(df, hn::Gt(hn::Sub(kU, startX), spanX));
      const auto outY = hn::RebindMask(df, hn::Gt(hn::Sub(kU, startY), spanY));
      const auto wx = w(hn::Sub(hn::Add(firstXh, kF), s.px));
      const auto wy = w(hn::Sub(hn::Add(firstYh, kF), s.py));
      hn::StoreU(hn::IfThenZeroElse(outX, wx), df, columns + size_t(k) * stride + c);
      hn::StoreU(hn::IfThenZeroElse(outY, wy), df, rows + size_t(k) * stride + c);
    }
  }
}

// FillRowT for the ring's K.
template <class Weight>
void FillRowWith(SourceRing& ring, const GridRun& run, const GridGeometry& geo, float radius, const Weight& weight,
                 int sy) {
  switch (ring.K()) {
    case 2: return FillRowT<2>(ring, run, geo, radius, weight, sy);  // the box of radius 0.5
    case 3: return FillRowT<3>(ring, run, geo, radius, weight, sy);
    case 4: return FillRowT<4>(ring, run, geo, radius, weight, sy);
    case 5: return FillRowT<5>(ring, run, geo, radius, weight, sy);  // Nori's gaussian (radius 2)
    default: return FillRowT<0>(ring, run, geo, radius, weight, sy);
  }
}

// Row sy under the filter `f`: the weight and the exp chosen once per row.
void FillRow(SourceRing& ring, const GridRun& run, const GridGeometry& geo, const GridFilter& f, int sy) {
  const hn::ScalableTag<float> df;
  if (f.kind == GridFilter::Kind::kBox) return FillRowWith(ring, run, geo, f.radius, BoxLanes(df, f.radius), sy);
  WithGaussianLanes(df, f.alpha, f.offset, f.radius,
                    [&](const auto& gaussian) { FillRowWith(ring, run, geo, f.radius, gaussian, sy); });
}

// Sums of output pixels: kRows rows from Y, kV vectors of N pixels each from column X0, with
// (r, g, b, w) interleaved at cells[row * kV + v]. Each is loaded once, then every source in
// row-major order adds (wx * wy) * (r, g, b, 1) in fused multiply-adds (w exactly), as the
// scatter does, then stored. Row r's
// sources are rows lo[r] .. hi[r] (both rows' ranges ascending, overlapping or adjacent), and
// slots[sy - lo[0]] holds source row sy. Two rows at once share the loads of their common
// sources' radiance and column weights, and give the adder independent chains.
template <int kRows, int kV, class D, typename T>
HWY_INLINE void GatherPixels(D d, const SourceRing& ring, float* const* slots, const GridGeometry& geo, int Y,
                             const int* lo, const int* hi, size_t X0, T* const* cells) {
  using V = hn::Vec<D>;
  // The ring's floats as T lanes (float to double is exact: the products are the same).
  auto load = [d](const float* p) {
    if constexpr (sizeof(T) == sizeof(float)) return hn::LoadU(d, p);
    else return hn::PromoteTo(d, hn::LoadU(hn::Rebind<float, D>(), p));
  };
  const size_t N = hn::Lanes(d), stride = ring.Stride();
  V sr[2][kV], sg[2][kV], sb[2][kV], sw[2][kV];
  for (int r = 0; r < kRows; ++r)
    for (int v = 0; v < kV; ++v) hn::LoadInterleaved4(d, cells[r * kV + v], sr[r][v], sg[r][v], sb[r][v], sw[r][v]);
  // Sources rows sy0 .. sy1 added to the rows in `rows` (bit r: row r).
  auto add = [&](auto rows, int sy0, int sy1) {
    constexpr unsigned kMask = decltype(rows)::value;
    for (int sy = sy0; sy <= sy1; ++sy) {
      float* const slot = slots[sy - lo[0]];
      const float* wy[2];
      for (int r = 0; r < kRows; ++r) wy[r] = ring.Array(slot, ring.RowWeights() + (Y + r - sy - geo.dmin)) + X0;
      const float* red = ring.Array(slot, SourceRing::kR) + X0;
      const float* green = ring.Array(slot, SourceRing::kG) + X0;
      const float* blue = ring.Array(slot, SourceRing::kB) + X0;
      // Source column X + j takes its column weight for offset -j: array kColumns - j - dmin,
      // which steps back one array (stride values) per step of j.
      const float* wx = ring.Array(slot, SourceRing::kColumns + geo.dmax - geo.dmin) + X0;
      for (int j = -geo.dmax; j <= -geo.dmin; ++j, wx -= stride) {
        for (int v = 0; v < kV; ++v) {
          // Signed: j is negative, and a pointer plus a wrapped size_t is undefined (UBSan).
          const ptrdiff_t o = ptrdiff_t(v) * ptrdiff_t(N) + j;
          const V x = load(wx + o), cr = load(red + o), cg = load(green + o), cb = load(blue + o);
          for (int r = 0; r < kRows; ++r) {
            if (!((kMask >> r) & 1u)) continue;
            const V w = hn::Mul(x, load(wy[r] + o));
            sr[r][v] = hn::MulAdd(w, cr, sr[r][v]);
            sg[r][v] = hn::MulAdd(w, cg, sg[r][v]);
            sb[r][v] = hn::MulAdd(w, cb, sb[r][v]);
            sw[r][v] = hn::Add(sw[r][v], w);
          }
        }
      }
    }
  };
  if constexpr (kRows == 1) {
    add(std::integral_constant<unsigned, 1>(), lo[0], hi[0]);
  } else {
    add(std::integral_constant<unsigned, 1>(), lo[0], lo[1] - 1);  // the first row's alone
    add(std::integral_constant<unsigned, 3>(), lo[1], hi[0]);      // both rows'
    add(std::integral_constant<unsigned, 2>(), hi[0] + 1, hi[1]);  // the second row's alone
  }
  for (int r = 0; r < kRows; ++r)
    for (int v = 0; v < kV; ++v) hn::StoreInterleaved4(sr[r][v], sg[r][v], sb[r][v], sw[r][v], d, cells[r * kV + v]);
}

// Output rows Y .. Y + kRows - 1 (every one with sources lo[r] .. hi[r]), all their pixels.
template <int kRows, class D, typename T>
HWY_INLINE void GatherRows(D d, const SourceRing& ring, float* const* slots, const GridGeometry& geo, T* sums,
                           int Y, const int* lo, const int* hi) {
  const size_t N = hn::Lanes(d);
  const int W = geo.width;
  HWY_ALIGN T tail[2][4 * HWY_MAX_BYTES / sizeof(T)];
  T* row[2];
  for (int r = 0; r < kRows; ++r) row[r] = sums + 4 * size_t(Y + r) * size_t(W);
  int X0 = 0;
  for (; X0 + 2 * int(N) <= W; X0 += 2 * int(N)) {
    T* cells[4];
    for (int r = 0; r < kRows; ++r) {
      cells[2 * r] = row[r] + 4 * size_t(X0);
      cells[2 * r + 1] = row[r] + 4 * (size_t(X0) + N);
    }
    GatherPixels<kRows, 2>(d, ring, slots, geo, Y, lo, hi, size_t(X0), cells);
  }
  for (; X0 < W; X0 += int(N)) {
    // A partial last vector works on a copy: the lanes past the row are the next row's pixels.
    const size_t valid = std::min(N, size_t(W - X0));
    T* cells[2];
    for (int r = 0; r < kRows; ++r) {
      cells[r] = row[r] + 4 * size_t(X0);
      if (valid < N) {
        std::fill(tail[r], tail[r] + 4 * N, T(0));
        std::copy(cells[r], cells[r] + 4 * valid, tail[r]);
        cells[r] = tail[r];
      }
    }
    GatherPixels<kRows, 1>(d, ring, slots, geo, Y, lo, hi, size_t(X0), cells);
    if (valid < N)
      for (int r = 0; r < kRows; ++r) std::copy(tail[r], tail[r] + 4 * valid, row[r] + 4 * size_t(X0));
  }
}

template <typename T>
void GridFilterRowsT(T* sums, const GridRun& run, const GridGeometry& geo, const GridFilter& f, int rowBegin,
                     int rowEnd) {
  const hn::ScalableTag<T> d;
  SourceRing ring(geo, hn::Lanes(hn::ScalableTag<float>()));  // FillRow writes float vectors
  const int W = geo.width;
  const int rowA = int(run.begin / size_t(W)), rowB = int((run.end - 1) / size_t(W));
  int next = std::max({rowBegin - geo.dmax, rowA, 0});  // the next source row to fill
  // Sources of row Y: rows Y - dmax .. Y - dmin that the run has.
  auto sourcesLo = [&](int Y) { return std::max({Y - geo.dmax, rowA, 0}); };
  auto sourcesHi = [&](int Y) { return std::min({Y - geo.dmin, rowB, geo.height - 1}); };
  for (int Y = rowBegin; Y < rowEnd;) {
    int lo[2] = {sourcesLo(Y), 0}, hi[2] = {sourcesHi(Y), 0};
    if (lo[0] > hi[0]) {  // no source reaches this row
      ++Y;
      continue;
    }
    // Two rows when the next one has sources too (its range then follows this one's).
    const bool pair = Y + 1 < rowEnd && sourcesLo(Y + 1) <= sourcesHi(Y + 1);
    if (pair) {
      lo[1] = sourcesLo(Y + 1);
      hi[1] = sourcesHi(Y + 1);
    }
    const int last = pair ? hi[1] : hi[0];
    for (; next <= last; ++next) FillRow(ring, run, geo, f, next);
    float* slots[kMaxGridWindow + 1];
    for (int sy = lo[0]; sy <= last; ++sy) slots[sy - lo[0]] = ring.Slot(sy);
    if (pair) GatherRows<2>(d, ring, slots, geo, sums, Y, lo, hi);
    else GatherRows<1>(d, ring, slots, geo, sums, Y, lo, hi);
    Y += pair ? 2 : 1;
  }
}

void GridDoubleImpl(double* sums, const GridRun& run, const GridGeometry& geo, const GridFilter& f, int rowBegin,
                    int rowEnd) {
  GridFilterRowsT(sums, run, geo, f, rowBegin, rowEnd);
}
void GridFloatImpl(float* sums, const GridRun& run, const GridGeometry& geo, const GridFilter& f, int rowBegin,
                   int rowEnd) {
  GridFilterRowsT(sums, run, geo, f, rowBegin, rowEnd);
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(GridDoubleImpl);
HWY_EXPORT(GridFloatImpl);
void GridFilterRows(double* sums, const GridRun& run, const GridGeometry& geo, const GridFilter& f,
                      int rowBegin, int rowEnd) {
  HWY_DYNAMIC_DISPATCH(GridDoubleImpl)(sums, run, geo, f, rowBegin, rowEnd);
}
void GridFilterRows(float* sums, const GridRun& run, const GridGeometry& geo, const GridFilter& f,
                      int rowBegin, int rowEnd) {
  HWY_DYNAMIC_DISPATCH(GridFloatImpl)(sums, run, geo, f, rowBegin, rowEnd);
}
}  // namespace wf
#endif  // HWY_ONCE
