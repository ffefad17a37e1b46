// Every BSDF of the registry (core/bsdf_types.h) on lanes: the includes of their maths, and the
// one dispatch from a run-time BsdfType to a type's traits that every switch of the project is
// written with. A new BSDF adds its include here and its line to WF_BSDF_LIST.
// Per-target include guard, as Highway's own *-inl.h headers.

#if defined(WF_CORE_BSDFS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_CORE_BSDFS_INL_H_
#undef WF_CORE_BSDFS_INL_H_
#else
#define WF_CORE_BSDFS_INL_H_
#endif

#include <hwy/highway.h>

#include "core/bsdf_common-inl.h"
#include "core/bsdf_dielectric-inl.h"
#include "core/bsdf_diffuse-inl.h"
#include "core/bsdf_microfacet-inl.h"
#include "core/bsdf_mirror-inl.h"
#include "core/bsdf_roughdielectric-inl.h"
#include "core/bsdf_types.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {

/// The traits struct of a type: BsdfOf<BsdfType::kDiffuse> is DiffuseBsdf.
template <BsdfType T>
struct BsdfTraitsOf;
#define WF_BSDF_TRAITS(Type, name, delta, transmits) \
  template <>                                         \
  struct BsdfTraitsOf<BsdfType::k##Type> {            \
    using type = Type##Bsdf;                          \
  };
WF_BSDF_LIST(WF_BSDF_TRAITS)
#undef WF_BSDF_TRAITS
template <BsdfType T>
using BsdfOf = typename BsdfTraitsOf<T>::type;

/// Calls f(std::integral_constant<BsdfType, T>{}) for the run-time type t, so that f runs code
/// specialised for T (f's `decltype(tag)::value`; BsdfOf<value> is its traits). With
/// compiledOnly, a type the build left out (WF_BSDF_TYPES) is not instantiated and returns
/// fallback() instead.
template <bool compiledOnly = false, class F, class G>
HWY_INLINE decltype(auto) VisitBsdf(BsdfType t, F&& f, G&& fallback) {
  switch (t) {
#define WF_BSDF_CASE(Type, name, delta, transmits)                                          \
  case BsdfType::k##Type:                                                                    \
    if constexpr (!compiledOnly || IsBsdfCompiled(BsdfType::k##Type))                        \
      return f(std::integral_constant<BsdfType, BsdfType::k##Type>{});                       \
    else                                                                                     \
      return fallback();
    WF_BSDF_LIST(WF_BSDF_CASE)
#undef WF_BSDF_CASE
  }
  return fallback();
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_CORE_BSDFS_INL_H_ per-target guard
