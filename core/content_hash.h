#pragma once
// A 64-bit content hash (FNV-1a) of byte strings and files: what tells two copies of a scene
// (on different machines, under different paths) to be the same scene. Not cryptographic: it
// guards against mixing parts of different renders by mistake, not against forgery.

#include <cstddef>
#include <cstdint>
#include <string>

namespace wf {

/// FNV-1a over everything added, in order. Adding "ab" equals adding "a" then "b".
class ContentHash {
 public:
  /// Adds `size` bytes at `data`.
  void Add(const void* data, size_t size);
  /// Adds a string's bytes, then its length (so "a"+"bc" and "ab"+"c" differ).
  void AddField(const std::string& s);
  /// Adds the whole file at `path`, then its length. Throws wf::Error naming the file when it
  /// cannot be read.
  void AddFile(const std::string& path);
  /// The hash so far.
  uint64_t Value() const { return state_; }
  /// The hash so far as 16 lower-case hex digits.
  std::string Hex() const;

 private:
  uint64_t state_ = 0xcbf29ce484222325ull;  // the FNV-1a 64-bit offset basis
};

}  // namespace wf
