// Per-target helper (Highway -inl.h, per-target include guard): a small 32-bit column of
// SceneTables (per mesh, or per BSDF) read on lanes by each lane's index (its geomID, or its
// BSDF). For tables of at most one vector (cbox has 8 meshes, veach 10) the column is loaded
// into a register once and permuted by the lanes' indices; larger tables are gathered.
#if defined(WF_KERNELS_INDEX_COLUMN_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_KERNELS_INDEX_COLUMN_INL_H_
#undef WF_KERNELS_INDEX_COLUMN_INL_H_
#else
#define WF_KERNELS_INDEX_COLUMN_INL_H_
#endif

#include <algorithm>
#include <cstdint>
#include <vector>

#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// D: the lanes' tag (uint32_t or float).
template <class D>
class IndexColumn {
 public:
  using T = hn::TFromD<D>;
  /// column: one value per index (the column must outlive this).
  explicit IndexColumn(const std::vector<T>& column)
      : data_(column.data()), inRegister_(column.size() <= hn::Lanes(D())), values_(hn::Zero(D())) {
    if (!inRegister_) return;
#if HWY_TARGET <= HWY_AVX2
    // A masked load (it does not touch the lanes past the column): copying the column into a
    // stack array and loading that back stalls on the store forwarding.
    values_ = hn::MaskedLoad(hn::FirstN(D(), column.size()), D(), column.data());
#else
    HWY_ALIGN T v[hn::MaxLanes(D())] = {};
    std::copy(column.begin(), column.end(), v);
    values_ = hn::Load(D(), v);
#endif
  }
  /// The value at index k (valid), for a broadcast.
  T operator[](size_t k) const { return data_[k]; }
  /// The values at indices g (valid ones).
  hn::Vec<D> At(hn::Vec<hn::RebindToSigned<D>> g) const {
    const D d;
    if (inRegister_) return hn::TableLookupLanes(values_, hn::IndicesFromVec(d, g));
    return hn::GatherIndex(d, data_, g);
  }

 private:
  const T* data_;
  bool inRegister_;
  hn::Vec<D> values_;
};

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_KERNELS_INDEX_COLUMN_INL_H_
