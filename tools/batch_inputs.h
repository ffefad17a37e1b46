#pragma once
// The scenes of a batch, from `render`'s inputs: scene files, directories (every *.xml beneath,
// recursively, in sorted order) and list files (`@list` or `*.txt`: one scene path per line,
// relative to the list's directory; blank lines and lines starting with '#' are ignored), and
// the integrator `--integrator` makes them all render with.

#include <string>
#include <vector>

#include "scene/scene_desc.h"

namespace wf {

/// One scene file of a batch, in render order.
struct BatchEntry {
  std::string scene;   ///< path of the XML file (relative to the working directory, or absolute)
  std::string origin;  ///< where it was named, for messages: "list.txt:3", "dir/" or "" (command line)
  /// Output path relative to an --output-dir, without extension: the path below the directory
  /// it was found in, else the file's stem.
  std::string outputName;
  /// Found by scanning a directory: a <test> file there is skipped with a note, not failed.
  bool fromDirectory = false;
  /// Non-empty: the entry cannot be rendered (a list names a missing file); "origin: problem".
  std::string error;
};

/// Expands the command line's inputs in order. A directory contributes its *.xml files, a list
/// file its lines (which may name scene files or directories, not other lists), anything else
/// is a scene file. Throws wf::Error for an input that does not exist, a list or directory that
/// cannot be read, or a list line naming another list ("list.txt:3: ...").
std::vector<BatchEntry> ExpandSceneInputs(const std::vector<std::string>& inputs);

/// The entries of a list file's `text`; `listPath` names it in messages and its directory
/// anchors relative paths. A line naming a missing file gives an entry with `error` set.
std::vector<BatchEntry> ParseSceneList(const std::string& text, const std::string& listPath);

/// Every *.xml file below `dir`, recursively, sorted by path. Throws wf::Error if it cannot be read.
std::vector<BatchEntry> ScanSceneDirectory(const std::string& dir);

/// Whether a command-line input names a list file: "@path", or a path ending in ".txt".
bool IsSceneList(const std::string& input);

/// `--integrator NAME`: the named integrator with its default properties, its `where` naming
/// the option. Throws wf::Error listing the known names for an unknown one, and for one that has
/// no default for a required property (`simple`: its light comes from the scene file).
IntegratorDesc MakeIntegratorOverride(const std::string& name);

}  // namespace wf
