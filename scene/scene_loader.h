#pragma once
// Nori XML scene files: <scene> for renders, <test> for statistical tests.
// Strict like Nori: every error (malformed XML, unknown tag, attribute, plugin or property,
// wrong property type, unparseable or non-finite number, missing required value, missing or
// unreadable mesh) throws wf::Error whose message is one line "file:line:col: problem".

#include <cstdint>
#include <optional>
#include <string>

#include "scene/scene_desc.h"

namespace wf {

/// What a file holds: exactly one of the two is set.
struct SceneFile {
  std::optional<SceneDesc> scene;
  std::optional<TestDesc> test;
};

/// Scene files larger than this are refused unread (Nori's scenes are a few kilobytes; meshes
/// live in their own files). Like meshes, a scene path must name a regular file.
inline constexpr uint64_t kMaxSceneFileBytes = uint64_t(64) << 20;

/// Parses a file whose root is <scene> or <test>. Relative paths inside it (mesh filenames)
/// resolve against the file's directory, as in Nori.
SceneFile LoadSceneFile(const std::string& path);

/// Parses a file whose root must be <scene>.
SceneDesc LoadScene(const std::string& path);

/// Parses XML text; `fileName` names it in errors, relative paths resolve against `baseDir`.
SceneFile ParseSceneString(const std::string& xml, const std::string& fileName,
                           const std::string& baseDir);

}  // namespace wf
