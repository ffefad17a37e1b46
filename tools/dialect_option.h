#pragma once
// The `--dialect nori|eth` option of every tool that loads scenes (render, stattest,
// convergence; bench reads it by hand beside Google Benchmark's flags): which edition's
// conventions the scene files are read with (scene/dialect.h).

#include <CLI/CLI.hpp>

#include <string>

#include "scene/dialect.h"

namespace wf {

/// Adds --dialect NAME to `app`, parsed into *out (left as it is, the original Nori, when not given).
inline CLI::Option* AddDialectOption(CLI::App& app, Dialect* out) {
  return app
      .add_option_function<std::string>(
          "--dialect", [out](const std::string& v) { *out = *DialectFromName(v); },
          "the edition of Nori the scenes are written for: nori (default; the original, x flipped by "
          "the camera) or eth (ETH Zurich's, no flip: the same file renders mirrored)")
      ->check(CLI::IsMember({"nori", "eth"}));
}

}  // namespace wf
