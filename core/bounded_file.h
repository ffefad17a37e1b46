#pragma once
// Reading an input file whole, with the checks that keep a wrong path from exhausting the
// machine: only regular files (a mesh named /dev/zero or a FIFO is refused at once instead of
// read forever), at most a given size, and no growing while being read.

#include <cstdint>
#include <string>

namespace wf {

/// Throws wf::Error with the bare reason unless `path` names a regular file (symbolic links
/// followed): "No such file or directory", "Is a directory", "not a regular file (a character
/// device)". The caller adds the file's name.
void CheckRegularFile(const std::string& path);

/// The whole content of the regular file at `path`. Throws wf::Error with the bare reason (the
/// caller adds the file's name) for what CheckRegularFile refuses, a file larger than
/// `maxBytes` ("the file has 5.12 GB; at most 4 GB are read"), one that grows while it is read,
/// and read errors. The file is checked on the descriptor it is read from, so a path swapped
/// between the check and the read cannot get past it.
std::string ReadBoundedFile(const std::string& path, uint64_t maxBytes);

}  // namespace wf
