// Per-target body of AddUnoccluded (Highway's skeleton pattern).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/shadow_results.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "kernels/entry_access-inl.h"
#include "kernels/shadow_results.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void AddUnoccludedImpl(const ShadowQueue& s, size_t begin, size_t end, SampleSlots* slots) {
  const hn::ScalableTag<float> d;
  const hn::RebindToSigned<decltype(d)> di;
  const size_t N = hn::Lanes(d);
  const size_t capacity = slots->radianceR.Capacity();
  float* const radiance[] = {slots->radianceR.data(), slots->radianceG.data(), slots->radianceB.data()};
  const float* const contrib[] = {s.contribR.data(), s.contribG.data(), s.contribB.data()};
  size_t i = begin;
  // Whole vectors (a partial one would need its padding lanes to repeat the last entry's
  // values); the rest one at a time.
  for (; i + N <= end; i += N) {
    const EntryAccess<decltype(di)> a(di, s.slot.data(), i, capacity);
    // Embree marks a blocked segment with tfar = -inf; inactive entries have tfar < tnear = 0.
    const auto open = hn::Ge(hn::LoadU(d, s.tfar.data() + i), hn::Zero(d));
    for (int c = 0; c < 3; ++c) {
      const auto add = hn::IfThenElseZero(open, hn::LoadU(d, contrib[c] + i));
      Put(d, a, hn::Add(Fetch(d, a, radiance[c]), add), radiance[c]);
    }
  }
  for (; i < end; ++i) {
    if (!(s.tfar[i] >= 0.0f)) continue;
    const uint32_t k = s.slot[i];
    for (int c = 0; c < 3; ++c) radiance[c][k] += contrib[c][i];
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(AddUnoccludedImpl);
void AddUnoccluded(const ShadowQueue& s, size_t begin, size_t end, SampleSlots* slots) {
  HWY_DYNAMIC_DISPATCH(AddUnoccludedImpl)(s, begin, end, slots);
}
}  // namespace wf
#endif  // HWY_ONCE
