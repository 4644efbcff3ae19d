// The materials a model's submeshes name, by name: every .material script beside the model (and,
// for the viewer, in the resource folders), read by core's reader (core/material.h) with OGRE's
// pass defaults, and the folder of each script, against which its textures are resolved. Used by
// pha-view (drawing) and pha bake (the materials of X3D and glTF bakes).
#pragma once

#include "core/diagnostics.h"
#include "core/material.h"

#include <map>
#include <set>
#include <string>
#include <string_view>

namespace hanim {

/// A material of the library and where it was read.
struct ScriptMaterial {
  Material material;      ///< colours, texture and culling; material.line is its line in `file`
  std::string file;       ///< the .material script, for messages
  std::string scriptDir;  ///< that script's folder, against which material.texture is resolved; "" = none
};

class MaterialLibrary {
 public:
  /// Reads one .material file, once: a file already read (the same file by its canonical path,
  /// whatever folder spelling or link led to it) is skipped silently. An unreadable file is a
  /// warning ("material.read"); the script's problems are warnings at their lines (core's
  /// recovering reader) and what could be read is kept. A material whose name the library holds
  /// already keeps the first definition (OGRE refuses the second), with a warning
  /// ("material.duplicate").
  void loadScript(const std::string& path, Diagnostics& report);
  /// Adds the materials of a script held in memory: `file` names it in messages, `scriptDir`
  /// resolves its textures. Problems and duplicates as for loadScript.
  void addScript(std::string_view text, const std::string& file, const std::string& scriptDir, Diagnostics& report);
  /// Loads every *.material file of a folder (sorted by name, for deterministic results); a
  /// missing folder adds nothing.
  void loadFolder(const std::string& dir, Diagnostics& report);
  /// The material named `name`, or null.
  const ScriptMaterial* find(const std::string& name) const;
  size_t size() const { return materials_.size(); }

 private:
  std::map<std::string, ScriptMaterial> materials_;
  std::set<std::string> scriptsRead_;  // canonical paths
};

}  // namespace hanim
