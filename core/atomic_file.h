#pragma once
// Atomic replacement of an output file: write everything to a temporary file in the same
// directory, then rename it over the target. A crash or an error half-way leaves the previous
// file (a good image from an earlier pass) untouched instead of a truncated one.

#include <functional>
#include <string>

namespace wf {

/// Writes `path` atomically. `write` receives a temporary path in the same directory as `path`
/// ("<path>.tmp-<pid>-<n>", already created empty and known to be writable) and must write the
/// complete file there. The temporary is then flushed to disk and renamed over `path`.
/// On any failure (directory missing or unwritable, `write` throws, rename fails) the temporary
/// is removed, `path` is left as it was, and a wf::Error naming `path` and the reason is thrown
/// (a wf::Error thrown by `write` is passed on unchanged).
void WriteFileAtomically(const std::string& path,
                         const std::function<void(const std::string& tempPath)>& write);

}  // namespace wf
