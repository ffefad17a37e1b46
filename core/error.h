#pragma once
// The one exception type of the project: a message ready to print as one line.
// Scene errors carry "file:line:col: " in front; callers print what() and exit non-zero.

#include <stdexcept>
#include <string>

namespace wf {

/// A user-facing error (bad scene, missing file, unwritable output). `what()` is one line.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wf
