#pragma once
// The `--exr-compression` option that render and merge share: its choices are WriteExr's
// lossless schemes (core/image.h), so the list lives in one place.

#include <CLI/CLI.hpp>

#include <string>

#include "core/image.h"

namespace wf {

/// Adds --exr-compression NAME to `app`, parsed into *out (left as it is when not given).
/// `what` names the file it compresses ("the EXR", "the merged EXR").
inline CLI::Option* AddExrCompressionOption(CLI::App& app, ExrCompression* out, const std::string& what) {
  return app
      .add_option_function<std::string>(
          "--exr-compression", [out](const std::string& v) { ParseExrCompression(v, out); },
          what + "'s lossless compression (default " + ExrCompressionName(*out) +
              ", as Nori; none is the fastest to write)")
      ->check(CLI::IsMember(ExrCompressionNames()));  // the choices, which the help lists
}

}  // namespace wf
