#pragma once
// Command-line checks every tool shares: CLI11 validators that parse an option's text strictly
// and name the allowed range in one line ("--spp: must be an integer from 1 to 2147483647, got
// '0'"; non-finite numbers, signs on unsigned values and trailing junk are refused), the
// parse-and-exit-status rule (--help exits 0, every usage error prints "tool: message (see
// --help)" and exits 2), and the output-name policies.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <system_error>

namespace wf::cli {

/// The exit status of a usage error, in every tool.
inline constexpr int kExitUsage = 2;

/// `text` as a whole decimal integer (an optional '-' for signed types; no '+', no spaces), or
/// nothing.
template <typename T>
std::optional<T> ParseInteger(const std::string& text) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v, 10);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

/// `text` as a whole finite decimal number, or nothing ("nan", "inf", "1e999" are refused).
inline std::optional<double> ParseFinite(const std::string& text) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// Integers from `min` to `max` (for int, size_t, uint64_t options alike).
template <typename T>
CLI::Validator IntegerIn(T min, T max) {
  const std::string range = fmt::format("an integer from {} to {}", min, max);
  return CLI::Validator(
      [=](std::string& text) {
        const std::optional<T> v = ParseInteger<T>(text);
        return v && *v >= min && *v <= max ? std::string() : fmt::format("must be {}, got '{}'", range, text);
      },
      "INT " + std::to_string(min) + ".." + std::to_string(max), "IntegerIn");
}

/// The allowed interval as words: "> 0", ">= 0", "in [0, 1]", "in (0, 0.5]".
inline std::string IntervalText(double min, double max, bool minOpen, bool maxOpen) {
  if (max == std::numeric_limits<double>::infinity()) return fmt::format("{} {}", minOpen ? ">" : ">=", min);
  return fmt::format("in {}{}, {}{}", minOpen ? "(" : "[", min, max, maxOpen ? ")" : "]");
}

/// Finite numbers in the interval from `min` to `max` (infinity: no upper bound), each end
/// included unless open.
inline CLI::Validator RealIn(double min, double max = std::numeric_limits<double>::infinity(), bool minOpen = false,
                             bool maxOpen = false) {
  const std::string interval = IntervalText(min, max, minOpen, maxOpen);
  return CLI::Validator(
      [=](std::string& text) {
        const std::optional<double> v = ParseFinite(text);
        const bool ok = v && (minOpen ? *v > min : *v >= min) && (maxOpen ? *v < max : *v <= max);
        return ok ? std::string() : fmt::format("must be a finite number {}, got '{}'", interval, text);
      },
      "NUMBER " + interval, "RealIn");
}

/// Any finite number.
inline CLI::Validator Finite() {
  return CLI::Validator(
      [](std::string& text) {
        return ParseFinite(text) ? std::string() : fmt::format("must be a finite number, got '{}'", text);
      },
      "NUMBER", "Finite");
}

/// Finite numbers > `min`.
inline CLI::Validator RealAbove(double min) { return RealIn(min, std::numeric_limits<double>::infinity(), true); }

/// A path naming an existing regular file.
inline CLI::Validator ExistingFile() {
  return CLI::Validator(
      [](std::string& path) {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) return fmt::format("'{}' does not exist", path);
        if (std::filesystem::is_directory(path, ec)) return fmt::format("'{}' is a directory, not a file", path);
        if (!std::filesystem::is_regular_file(path, ec)) return fmt::format("'{}' is not a regular file", path);
        return std::string();
      },
      "FILE", "ExistingFile");
}

/// The extension of `path`, lower case (".exr").
inline std::string LowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

/// An output path ending in `extension` (".exr", ".png", case-insensitively); `why` follows the
/// refusal ("the PNG preview is written beside it").
inline CLI::Validator OutputWithExtension(const std::string& extension, const std::string& why = "") {
  return CLI::Validator(
      [=](std::string& path) {
        if (LowerExtension(path) == extension && std::filesystem::path(path).stem() != "") return std::string();
        return fmt::format("must name a {} file{}, got '{}'", extension, why.empty() ? "" : " (" + why + ")", path);
      },
      "FILE" + extension, "OutputWithExtension");
}

/// Image sides a resolution option accepts (EXR reading refuses larger, core/image_exr_input.h).
inline constexpr int kMaxSide = 1 << 20;

/// "WxH" (or "WXH") with both sides from 1 to kMaxSide, or nothing.
inline std::optional<std::pair<int, int>> ParseResolution(const std::string& text) {
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos) return std::nullopt;
  const std::optional<int> w = ParseInteger<int>(text.substr(0, x)), h = ParseInteger<int>(text.substr(x + 1));
  if (!w || !h || *w < 1 || *h < 1 || *w > kMaxSide || *h > kMaxSide) return std::nullopt;
  return std::pair<int, int>{*w, *h};
}

/// A "WxH" resolution, as ParseResolution.
inline CLI::Validator Resolution() {
  return CLI::Validator(
      [](std::string& text) {
        return ParseResolution(text) ? std::string()
                                     : fmt::format("must be WxH with W and H from 1 to {}, got '{}'", kMaxSide, text);
      },
      "WxH", "Resolution");
}

/// Parses the command line. Returns nothing to go on, or the exit status: 0 after --help (or
/// --version), kExitUsage after printing "tool: message (see --help)" for any usage error.
inline std::optional<int> Parse(CLI::App& app, int argc, char** argv, const char* tool) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::fprintf(stderr, "%s: %s (see --help)\n", tool, e.what());
    return kExitUsage;
  }
  return std::nullopt;
}

}  // namespace wf::cli
