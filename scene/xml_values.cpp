#include "scene/xml_values.h"

#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>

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

}  // namespace

double ParseDouble(std::string_view text, const SourceLocation& where) {
  // strtod needs a terminated string; the copy also stops it reading past the token.
  const std::string token(Trim(text));
  if (token.empty()) Fail(where, fmt::format("expected a number, got '{}'", text));
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size())
    Fail(where, fmt::format("cannot parse '{}' as a number", token));
  // Overflow gives HUGE_VAL; underflow to a tiny finite value is harmless and accepted.
  if (!std::isfinite(v) || (errno == ERANGE && std::fabs(v) > 1.0))
    Fail(where, fmt::format("'{}' is not a finite number", token));
  return v;
}

float ParseFloat(std::string_view text, const SourceLocation& where) {
  const double v = ParseDouble(text, where);
  // A double that overflows float would turn into inf only after the check above.
  if (std::fabs(v) > double(3.4028234663852886e38))
    Fail(where, fmt::format("'{}' is not a finite number (float overflow)", Trim(text)));
  return float(v);
}

int ParseInteger(std::string_view text, const SourceLocation& where) {
  const std::string token(Trim(text));
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(token.c_str(), &end, 10);
  if (token.empty() || end != token.c_str() + token.size())
    Fail(where, fmt::format("cannot parse '{}' as an integer", token));
  if (errno == ERANGE || v < INT_MIN || v > INT_MAX)
    Fail(where, fmt::format("integer '{}' is out of range", token));
  return int(v);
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

}  // namespace wf
