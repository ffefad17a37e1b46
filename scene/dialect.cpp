#include "scene/dialect.h"

namespace wf {

const char* DialectName(Dialect d) { return d == Dialect::kEth ? "eth" : "nori"; }

std::optional<Dialect> DialectFromName(std::string_view name) {
  if (name == "nori") return Dialect::kNori;
  if (name == "eth") return Dialect::kEth;
  return std::nullopt;
}

std::string DialectChoices() { return "nori|eth"; }

void ApplyDialect(SceneDesc& scene, Dialect d) {
  scene.dialect = d;
  // The original maps film x in [0, 1] to camera x = (1 - 2 sx) tan(fov / 2); the ETH edition
  // to (2 sx - 1) tan(fov / 2).
  scene.camera.flipX = d == Dialect::kNori;
}

void ApplyDialect(TestDesc& test, Dialect d) {
  for (SceneDesc& s : test.scenes) ApplyDialect(s, d);
}

}  // namespace wf
