#include "scene/xml_values.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.h"

namespace wf {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

std::string_view Trim(std::string_view s) {
  while (!s.empty() && IsSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsSpace(s.back())) s.remove_suffix(1);
  return s;
}

[[noreturn]] void Fail(const SourceLocation& where, const std::string& message) {
  throw Error(where.ToString() + ": " + message);
}

/// The token without surrounding whitespace and without one leading '+', which from_chars
/// does not take but strtod (Nori) does.
std::string_view NumberToken(std::string_view text) {
  std::string_view t = Trim(text);
  if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
  return t;
}

}  // namespace

double ParseDouble(std::string_view text, const SourceLocation& where) {
  // from_chars, not strtod: it ignores the C locale, so "0.5" parses under a decimal-comma locale.
  const std::string_view token = NumberToken(text);
  if (token.empty()) Fail(where, fmt::format("expected a number, got '{}'", text));
  double v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec == std::errc::invalid_argument || end != token.data() + token.size())
    Fail(where, fmt::format("cannot parse '{}' as a number", Trim(text)));
  if (ec == std::errc::result_out_of_range || !std::isfinite(v))
    Fail(where, fmt::format("'{}' is not a finite number", Trim(text)));
  return v;
}

float ParseFloat(std::string_view text, const SourceLocation& where) {
  const double v = ParseDouble(text, where);
  // Finite as a double but infinite as a float.
  if (std::fabs(v) > double(std::numeric_limits<float>::max()))
    Fail(where, fmt::format("'{}' is not a finite number (float overflow)", Trim(text)));
  return float(v);
}

int ParseInteger(std::string_view text, const SourceLocation& where) {
  const std::string_view token = NumberToken(text);
  int v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v, 10);
  if (token.empty() || ec == std::errc::invalid_argument || end != token.data() + token.size())
    Fail(where, fmt::format("cannot parse '{}' as an integer", Trim(text)));
  if (ec == std::errc::result_out_of_range) Fail(where, fmt::format("integer '{}' is out of range", Trim(text)));
  return v;
}

bool ParseBoolean(std::string_view text, const SourceLocation& where) {
  std::string token(Trim(text));
  for (char& c : token) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (token == "true") return true;
  if (token == "false") return false;
  Fail(where, fmt::format("cannot parse '{}' as a boolean (expected true or false)", text));
}

std::vector<std::string_view> SplitList(std::string_view text) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (IsSpace(text[i]) || text[i] == ',')) ++i;
    const size_t start = i;
    while (i < text.size() && !IsSpace(text[i]) && text[i] != ',') ++i;
    if (i > start) tokens.push_back(text.substr(start, i - start));
  }
  return tokens;
}

std::vector<float> ParseFloatList(std::string_view text, const SourceLocation& where) {
  std::vector<float> values;
  for (std::string_view token : SplitList(text)) values.push_back(ParseFloat(token, where));
  return values;
}

std::vector<double> ParseDoubles(std::string_view text, size_t count, const SourceLocation& where) {
  const std::vector<std::string_view> tokens = SplitList(text);
  if (tokens.size() != count)
    Fail(where, fmt::format("expected {} numbers, got {} in '{}'", count, tokens.size(), text));
  std::vector<double> values;
  for (std::string_view token : tokens) values.push_back(ParseDouble(token, where));
  return values;
}

Vec3 ParseVec3(std::string_view text, const SourceLocation& where) {
  const std::vector<std::string_view> tokens = SplitList(text);
  if (tokens.size() != 3)
    Fail(where, fmt::format("expected 3 numbers, got {} in '{}'", tokens.size(), text));
  return {ParseFloat(tokens[0], where), ParseFloat(tokens[1], where), ParseFloat(tokens[2], where)};
}

Vec3 ParseVec2Or3(std::string_view text, const SourceLocation& where, int* components) {
  const std::vector<std::string_view> tokens = SplitList(text);
  if (tokens.size() != 2 && tokens.size() != 3)
    Fail(where, fmt::format("expected 3 numbers (or 2), got {} in '{}'", tokens.size(), text));
  *components = int(tokens.size());
  return {ParseFloat(tokens[0], where), ParseFloat(tokens[1], where),
          tokens.size() == 3 ? ParseFloat(tokens[2], where) : 0.0f};
}

}  // namespace wf
