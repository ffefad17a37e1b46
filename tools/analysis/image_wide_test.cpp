#include "tools/analysis/image_wide_test.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "tools/analysis/t_test.h"

namespace wf {
namespace {

// One side's noise, weighted and summed over each cell's channels: U[k][cell].
std::vector<std::vector<double>> WeightedCellNoise(const PixelEstimate& e, const std::vector<double>& w,
                                                   int channels) {
  std::vector<std::vector<double>> u(e.noise.size(), std::vector<double>(e.mean.PixelCount(), 0.0));
  for (size_t k = 0; k < e.noise.size(); ++k)
    for (size_t i = 0; i < e.mean.PixelCount(); ++i)
      for (int c = 0; c < channels; ++c) u[k][i] += w[3 * i + size_t(c)] * e.noise[k].Data()[3 * i + size_t(c)];
  return u;
}

// Offsets (dx, dy) to the cells after a cell within the reach: each unordered pair once.
std::vector<std::pair<int, int>> ForwardOffsets(int reach) {
  std::vector<std::pair<int, int>> o;
  for (int dy = 0; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx)
      if (dy > 0 || dx > 0) o.emplace_back(dx, dy);
  return o;
}

// Per cell, the weights' variance scale sigma_i^2: the mean of (v_t + v_r) over the valid cells
// of the same channel and similar brightness at Chebyshev distance reach + 1; where that ring
// holds none, the cell's own pooled variance.
std::vector<double> RingVariance(const std::vector<double>& v, const std::vector<double>& mean,
                                 const std::vector<uint8_t>& valid, const std::vector<double>& pooled, int w, int h,
                                 int channels, int reach) {
  std::vector<double> ring(v.size(), 0.0);
  const int d = reach + 1;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        const size_t own = 3 * (size_t(y) * size_t(w) + size_t(x)) + size_t(c);
        double sum = 0;
        int count = 0;
        for (int j = std::max(0, y - d); j <= std::min(h - 1, y + d); ++j)
          for (int i = std::max(0, x - d); i <= std::min(w - 1, x + d); ++i) {
            if (std::max(std::abs(i - x), std::abs(j - y)) != d) continue;
            const size_t k = 3 * (size_t(j) * size_t(w) + size_t(i)) + size_t(c);
            if (valid[k] && SimilarBrightness(mean[k], mean[own])) sum += v[k], ++count;
          }
        ring[own] = count > 0 && sum > 0 ? sum / count : pooled[own];
      }
  return ring;
}

// One side's variance terms per cell: its own (channels and pooled diagonal) and its
// covariances with the cells after it, with that side's degrees of freedom.
struct SideTerms {
  double dof = INFINITY;
  std::vector<double> own;
  std::vector<std::vector<double>> pairs;  // per forward offset, per cell
};

// Everything a rectangle's sum needs, per cell.
struct CellTerms {
  int w = 0, h = 0;
  std::vector<double> signal, count;
  std::vector<std::pair<int, int>> offsets;
  std::vector<SideTerms> sides;

  // S_W, V_W (both cells of a pair inside the rectangle, each pair standing for Cov(i, j) and
  // Cov(j, i)) and Satterthwaite's dof from each cell's row sum a_i within the rectangle: V_W is
  // the sum of the a_i, each a variance estimate of its side's degrees of freedom.
  CellSum Evaluate(const CellRect& r) const {
    CellSum s;
    s.rect = r;
    double signalSum = 0, cells = 0, v = 0, terms = 0;
    const int rw = r.Width();
    const auto at = [&](int x, int y) { return size_t(y) * size_t(w) + size_t(x); };
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) signalSum += signal[at(x, y)], cells += count[at(x, y)];
    std::vector<double> row(size_t(rw) * size_t(r.Height()));
    for (const SideTerms& side : sides) {
      std::fill(row.begin(), row.end(), 0.0);
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) {
          const size_t k = size_t(y - r.y0) * size_t(rw) + size_t(x - r.x0);
          row[k] += side.own[at(x, y)];
          for (size_t o = 0; o < offsets.size(); ++o) {
            const int nx = x + offsets[o].first, ny = y + offsets[o].second;
            if (nx < r.x0 || nx >= r.x1 || ny >= r.y1) continue;
            const double q = side.pairs[o][at(x, y)];
            row[k] += q;
            row[size_t(ny - r.y0) * size_t(rw) + size_t(nx - r.x0)] += q;
          }
        }
      for (double a : row) {
        v += a;
        if (side.dof < INFINITY) terms += a * a / side.dof;
      }
    }
    s.cells = int(std::lround(cells));
    if (!(v > 0) || s.cells == 0) return s;
    s.dof = terms > 0 ? v * v / terms : INFINITY;
    const double t = signalSum / std::sqrt(v);
    s.z = std::copysign(NormalEquivalentZ(t, s.dof), t);
    return s;
  }
};

// Why the image-wide test cannot run on these estimates, or empty.
std::string Unavailable(const PixelEstimate& test, const PixelEstimate& reference) {
  bool anyVariance = false;
  for (const PixelEstimate* e : {&test, &reference}) {
    bool has = false;
    for (size_t i = 0; i < 3 * e->variance.PixelCount(); ++i) has = has || e->variance.Data()[i] > 0;
    if (has && e->noise.empty())
      return "a variance image holds no covariances between channels and neighbouring pixels";
    anyVariance = anyVariance || has;
  }
  if (!anyVariance) return "neither side has a variance";
  return "";
}

CellTerms BuildTerms(const PixelEstimate& test, const PixelEstimate& reference,
                     const std::vector<uint8_t>& zeroVariance, const ImageWideOptions& options) {
  const int w = test.mean.Width(), h = test.mean.Height(), channels = test.luminance ? 1 : 3;
  const size_t cells = test.mean.PixelCount();
  const PixelEstimate pooledT = PoolVariance(test, options.poolRadius);
  const PixelEstimate pooledR = PoolVariance(reference, options.poolRadius);
  // Per cell and channel: difference, raw and pooled variance, mean, and whether it is summed.
  std::vector<double> d(3 * cells, 0.0), v(3 * cells, 0.0), pooled(3 * cells, 0.0), mean(3 * cells, 0.0);
  std::vector<uint8_t> valid(3 * cells, 0);
  for (size_t i = 0; i < cells; ++i)
    for (int c = 0; c < channels; ++c) {
      const size_t j = 3 * i + size_t(c);
      d[j] = double(test.mean.Data()[j]) - double(reference.mean.Data()[j]);
      mean[j] = 0.5 * (double(test.mean.Data()[j]) + double(reference.mean.Data()[j]));
      v[j] = double(std::max(0.0f, test.variance.Data()[j])) + std::max(0.0f, reference.variance.Data()[j]);
      pooled[j] = double(pooledT.variance.Data()[j]) + double(pooledR.variance.Data()[j]);
      valid[j] = !zeroVariance[j] && std::isfinite(d[j]) && std::isfinite(pooled[j]) && v[j] > 0;
    }
  const std::vector<double> ring = RingVariance(v, mean, valid, pooled, w, h, channels, options.reach);
  std::vector<double> weight(3 * cells, 0.0);
  for (size_t j = 0; j < weight.size(); ++j)
    if (valid[j] && ring[j] > 0) weight[j] = 1.0 / std::sqrt(ring[j]);

  CellTerms t;
  t.w = w, t.h = h;
  t.offsets = ForwardOffsets(options.reach);
  t.signal.assign(cells, 0.0);
  t.count.assign(cells, 0.0);
  for (size_t i = 0; i < cells; ++i)
    for (int c = 0; c < channels; ++c) {
      const size_t j = 3 * i + size_t(c);
      t.signal[i] += weight[j] * d[j];
      t.count[i] += weight[j] > 0;
    }
  // Per side: each cell's own term (its channels, the diagonal raised to the pooled variance)
  // and its covariances with the cells after it.
  for (const auto* side : {&test, &reference}) {
    if (side->noise.empty()) continue;
    const PixelEstimate& pooledSide = side == &test ? pooledT : pooledR;
    const auto u = WeightedCellNoise(*side, weight, channels);
    SideTerms terms;
    terms.dof = side->dof;
    terms.own.assign(cells, 0.0);
    terms.pairs.assign(t.offsets.size(), std::vector<double>(cells, 0.0));
    for (size_t i = 0; i < cells; ++i) {
      for (const auto& uk : u) terms.own[i] += uk[i] * uk[i];
      for (int c = 0; c < channels; ++c) {
        const size_t j = 3 * i + size_t(c);
        const double raise = double(pooledSide.variance.Data()[j]) - double(std::max(0.0f, side->variance.Data()[j]));
        terms.own[i] += weight[j] * weight[j] * std::max(0.0, raise);
      }
    }
    for (size_t o = 0; o < t.offsets.size(); ++o) {
      const auto [dx, dy] = t.offsets[o];
      for (int y = 0; y + dy < h; ++y)
        for (int x = std::max(0, -dx); x < w && x + dx < w; ++x) {
          const size_t i = size_t(y) * size_t(w) + size_t(x), n = size_t(y + dy) * size_t(w) + size_t(x + dx);
          double q = 0;
          for (const auto& uk : u) q += uk[i] * uk[n];
          terms.pairs[o][i] = q;
        }
    }
    t.sides.push_back(std::move(terms));
  }
  return t;
}

}  // namespace

bool CellRect::operator<(const CellRect& o) const {
  return std::tie(x0, y0, x1, y1) < std::tie(o.x0, o.y0, o.x1, o.y1);
}

std::vector<CellRect> ImageWindows(int width, int height) {
  // Window starts along one axis: steps of half the side, the last flush with the border.
  const auto starts = [](int n, int side, int step) {
    std::vector<int> s;
    for (int x = 0; x + side <= n; x += step) s.push_back(x);
    if (s.empty() || s.back() + side < n) s.push_back(n - side);
    return s;
  };
  std::set<CellRect> unique;
  for (int side = 2; side < 2 * std::max(width, height); side *= 2) {
    const int sx = std::min(side, width), sy = std::min(side, height);
    if (sx == width && sy == height) break;
    const int step = std::max(1, side / 2);
    for (int y : starts(height, sy, step))
      for (int x : starts(width, sx, step)) unique.insert({x, y, x + sx, y + sy});
  }
  return {unique.begin(), unique.end()};
}

int NoiseReach(int block) { return (4 + std::max(1, block) - 1) / std::max(1, block); }

ImageWideResult ImageWideTest(const PixelEstimate& test, const PixelEstimate& reference,
                              const std::vector<uint8_t>& zeroVariance, const ImageWideOptions& options) {
  CheckComparable(test, reference);
  ImageWideResult r;
  r.unavailable = Unavailable(test, reference);
  // The terms hold a double per cell, side and neighbour offset (pixel cells: 40 of them).
  const double bytes = 16.0 * double(ForwardOffsets(options.reach).size() + 2) * double(test.mean.PixelCount());
  if (r.unavailable.empty() && bytes > 2e9)
    r.unavailable = "too many cells for their covariances; blocks of 4 pixels or more need far fewer";
  if (!r.unavailable.empty()) return r;
  r.available = true;
  const int w = test.mean.Width(), h = test.mean.Height();
  const CellTerms terms = BuildTerms(test, reference, zeroVariance, options);
  r.whole = terms.Evaluate({0, 0, w, h});
  r.wholeCriticalZ = TwoSidedCriticalZ(options.alphaWhole);
  r.wholePass = !(std::fabs(r.whole.z) > r.wholeCriticalZ);
  std::vector<CellSum> sums;
  for (const CellRect& rect : ImageWindows(w, h)) {
    const CellSum s = terms.Evaluate(rect);
    if (s.dof > 0) sums.push_back(s);
  }
  r.windows = int(sums.size());
  r.windowSignificance = SidakSignificance(options.alphaWindows, std::max(1, r.windows));
  r.windowCriticalZ = TwoSidedCriticalZ(r.windowSignificance);
  for (const CellSum& s : sums)
    if (std::fabs(s.z) > std::fabs(r.worstWindow.z) || r.worstWindow.dof == 0) r.worstWindow = s;
  r.windowsPass = !(std::fabs(r.worstWindow.z) > r.windowCriticalZ);
  r.pass = r.wholePass && r.windowsPass;
  return r;
}

}  // namespace wf
