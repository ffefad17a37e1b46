#pragma once
// Strict conversion of attribute text to values, as Nori's parser does it: a number must be
// the whole token (surrounding whitespace aside) and finite, an integer must have no fraction,
// a vector has exactly three components separated by commas and/or whitespace. Every failure
// throws wf::Error "file:line:col: problem" at the location given.

#include <string>
#include <string_view>
#include <vector>

#include "core/vec.h"
#include "scene/scene_desc.h"

namespace wf {

/// A finite float ("1e-6" is fine; "1.5x", "nan", "inf", "1e99" are errors).
float ParseFloat(std::string_view text, const SourceLocation& where);
/// A finite number at double precision (matrix entries keep their digits).
double ParseDouble(std::string_view text, const SourceLocation& where);
/// A base-10 integer that fits an int ("3.0" is an error, as in Nori).
int ParseInteger(std::string_view text, const SourceLocation& where);
/// "true" or "false" (any letter case, as Nori).
bool ParseBoolean(std::string_view text, const SourceLocation& where);
/// Tokens separated by commas and/or whitespace; empty tokens are skipped.
std::vector<std::string_view> SplitList(std::string_view text);
/// A list of finite floats, e.g. ttest references "0.1, 0.2 0.3".
std::vector<float> ParseFloatList(std::string_view text, const SourceLocation& where);
/// Exactly `count` finite doubles (3 for vectors, 16 for a matrix).
std::vector<double> ParseDoubles(std::string_view text, size_t count, const SourceLocation& where);
/// Exactly three finite floats: a point, vector or colour.
Vec3 ParseVec3(std::string_view text, const SourceLocation& where);
/// A point or vector of 3 numbers, or of 2 (the ETH edition's texture parameters; z = 0):
/// their count goes to *components.
Vec3 ParseVec2Or3(std::string_view text, const SourceLocation& where, int* components);

}  // namespace wf
