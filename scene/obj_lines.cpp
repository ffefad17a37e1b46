#include "scene/obj_lines.h"

#include <fmt/format.h>

#include <string>

#include "core/error.h"

namespace wf {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

/// tinyobjloader's number grammar, required to cover the whole token: a sign, digits with an
/// optional fraction (or a fraction alone), an optional exponent; at least one mantissa digit.
bool IsObjNumber(std::string_view t) {
  size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  size_t digits = 0;
  while (i < t.size() && IsDigit(t[i])) ++i, ++digits;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && IsDigit(t[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    size_t exponentDigits = 0;
    while (i < t.size() && IsDigit(t[i])) ++i, ++exponentDigits;
    if (exponentDigits == 0) return false;
  }
  return i == t.size();
}

/// The whitespace-separated tokens of a statement after its keyword, up to a '#' comment.
std::vector<std::string_view> Tokens(std::string_view rest) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < rest.size()) {
    while (i < rest.size() && IsSpace(rest[i])) ++i;
    const size_t start = i;
    while (i < rest.size() && !IsSpace(rest[i])) ++i;
    if (i == start) break;
    if (rest[start] == '#') break;
    tokens.push_back(rest.substr(start, i - start));
  }
  return tokens;
}

/// Checks the coordinates of one v / vn / vt statement.
void CheckCoordinates(std::string_view rest, const char* keyword, size_t least, size_t most, uint32_t line) {
  const std::vector<std::string_view> tokens = Tokens(rest);
  for (std::string_view t : tokens)
    if (!IsObjNumber(t)) {
      const std::string shown(t.substr(0, 40));
      throw Error(fmt::format("line {}: '{}{}' in a {} statement is not a number", line, shown,
                              t.size() > 40 ? "..." : "", keyword));
    }
  if (tokens.size() < least || tokens.size() > most) {
    const std::string count = least == most          ? fmt::format("{}", least)
                              : most == size_t(-1) ? fmt::format("at least {}", least)
                                                   : fmt::format("{} to {}", least, most);
    throw Error(fmt::format("line {}: {} takes {} coordinates, got {}", line, keyword, count, tokens.size()));
  }
}

}  // namespace

ObjLines ScanObjLines(std::string_view text) {
  ObjLines lines;
  uint32_t number = 0;
  size_t i = 0;
  while (i < text.size()) {
    // One line, split as tinyobjloader's safeGetline splits it.
    const size_t start = i;
    while (i < text.size() && text[i] != '\n' && text[i] != '\r') ++i;
    std::string_view line = text.substr(start, i - start);
    if (i < text.size()) i += (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ? 2 : 1;
    ++number;
    line = line.substr(0, line.find('\0'));  // tinyobjloader parses the line's C string
    size_t k = 0;
    while (k < line.size() && IsSpace(line[k])) ++k;
    const std::string_view s = line.substr(k);
    auto is = [&](std::string_view keyword) {
      return s.size() > keyword.size() && s.substr(0, keyword.size()) == keyword && IsSpace(s[keyword.size()]);
    };
    if (is("v")) {
      CheckCoordinates(s.substr(2), "v", 3, size_t(-1), number);
      lines.positions.push_back(number);
    } else if (is("vn")) {
      CheckCoordinates(s.substr(3), "vn", 3, 3, number);
      lines.normals.push_back(number);
    } else if (is("vt")) {
      CheckCoordinates(s.substr(3), "vt", 1, 3, number);
      lines.uvs.push_back(number);
    } else if (is("f")) {
      // Corners are not checked here: tinyobjloader reports bad indices itself.
      size_t corners = 0;
      for (size_t c = 1; c < s.size(); ++c) corners += !IsSpace(s[c]) && IsSpace(s[c - 1]);
      if (corners >= 3) lines.faces.push_back(number);
    }
  }
  return lines;
}

std::string LinePrefix(const std::vector<uint32_t>& lines, size_t i) {
  return i < lines.size() ? fmt::format("line {}: ", lines[i]) : std::string();
}

}  // namespace wf
