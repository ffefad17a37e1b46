// Per-target helper (Highway -inl.h, per-target include guard): a per-mesh 32-bit column of
// SceneTables read on lanes by each lane's mesh (geomID). For scenes of at most one vector of
// meshes (cbox has 8, veach 10) the column is loaded into a register once and permuted by the
// lanes' meshes; larger scenes gather it.
#if defined(WF_KERNELS_MESH_COLUMN_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_KERNELS_MESH_COLUMN_INL_H_
#undef WF_KERNELS_MESH_COLUMN_INL_H_
#else
#define WF_KERNELS_MESH_COLUMN_INL_H_
#endif

#include <algorithm>
#include <cstdint>
#include <vector>

#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class DU>
class MeshColumn {
 public:
  /// column: one value per mesh (read through the reference; it must outlive this).
  explicit MeshColumn(const std::vector<uint32_t>& column)
      : data_(column.data()), inRegister_(column.size() <= hn::Lanes(DU())), values_(hn::Zero(DU())) {
    if (!inRegister_) return;
    HWY_ALIGN uint32_t v[hn::MaxLanes(DU())] = {};
    std::copy(column.begin(), column.end(), v);
    values_ = hn::Load(DU(), v);
  }
  /// The values of meshes g (valid geomIDs).
  hn::Vec<DU> At(hn::Vec<hn::RebindToSigned<DU>> g) const {
    const DU du;
    if (inRegister_) return hn::TableLookupLanes(values_, hn::IndicesFromVec(du, hn::BitCast(du, g)));
    return hn::GatherIndex(du, data_, g);
  }

 private:
  const uint32_t* data_;
  bool inRegister_;
  hn::Vec<DU> values_;
};

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_KERNELS_MESH_COLUMN_INL_H_
