#pragma once
// The statements of an OBJ text by line, as tinyobjloader reads them: the line of every
// position (v), normal (vn), uv (vt) and face (f), so that an error found in the parsed tables
// names its line. The scan also checks what tinyobjloader lets through silently: a coordinate
// it cannot parse ("nan", "inf", "1e", "0x1p3", "1.5.3") or a missing one becomes 0 there.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace wf {

/// 1-based line numbers of an OBJ text's statements, in file order (tinyobjloader's order).
struct ObjLines {
  std::vector<uint32_t> positions;  ///< one per v line
  std::vector<uint32_t> normals;    ///< one per vn line
  std::vector<uint32_t> uvs;        ///< one per vt line
  std::vector<uint32_t> faces;      ///< one per f line with at least 3 corners (tinyobjloader drops the others)
};

/// Scans `text`, splitting lines as tinyobjloader does (at \n, \r\n or \r; a NUL ends a line's
/// content). Throws wf::Error "line N: problem" when a v, vn or vt line has a coordinate that
/// is not a decimal number ([+-] digits [. digits] [e [+-] digits]) or the wrong count of them
/// (v: at least 3, vn: 3, vt: 1 to 3; a token starting with # ends the statement).
ObjLines ScanObjLines(std::string_view text);

/// "line 12: " for index `i` of `lines`, or "" when the table does not cover it.
std::string LinePrefix(const std::vector<uint32_t>& lines, size_t i);

}  // namespace wf
