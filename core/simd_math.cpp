#include "core/simd_math.h"

#include <string>

namespace wf {

namespace detail {
std::atomic<SimdMath> gSimdMath{SimdMath::kHighway};
}  // namespace detail

namespace {
constexpr SimdMath kModes[] = {SimdMath::kExact, SimdMath::kHighway, SimdMath::kApprox};
}  // namespace

const char* SimdMathName(SimdMath mode) {
  switch (mode) {
    case SimdMath::kExact:
      return "exact";
    case SimdMath::kHighway:
      return "highway";
    case SimdMath::kApprox:
      return "approx";
  }
  return "?";
}

const char* SimdMathChoices() {
  static const std::string choices = [] {
    std::string list;
    for (SimdMath m : kModes) list += (list.empty() ? "" : ", ") + std::string(SimdMathName(m));
    return list;
  }();
  return choices.c_str();
}

bool ParseSimdMath(std::string_view name, SimdMath* mode) {
  for (SimdMath m : kModes)
    if (name == SimdMathName(m)) {
      *mode = m;
      return true;
    }
  return false;
}

void SetSimdMath(SimdMath mode) { detail::gSimdMath.store(mode, std::memory_order_relaxed); }

}  // namespace wf
