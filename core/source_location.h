#pragma once
// Where an object was declared in a scene file, for error messages ("file:line:col").

#include <string>

namespace wf {

/// A position in a scene file; line and column count from 1 (0: unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string ToString() const { return file + ":" + std::to_string(line) + ":" + std::to_string(column); }
};

}  // namespace wf
