// The editor's library: the clips of every clip file under ROOT and the procedures of every PHA
// module under it (pha-spec R4.4, R4.5, D4.9 dotted names), with each clip's length and the
// joints it moves, searchable by name.
#pragma once

#include "core/diagnostics.h"
#include "pha/loader.h"

#include <string>
#include <string_view>
#include <vector>

namespace hanim::pha::edit {

struct LibraryClip {
  std::string file;      ///< the clip file's dotted name (what `load src` takes), e.g. "feet_movements1.Steps"
  std::string name;      ///< the clip's name in it, e.g. "left_step"
  std::string path;      ///< the file as read
  double seconds = 0.0;  ///< the clip's length
  std::vector<std::string> joints;  ///< the bones its tracks drive, in the file's order
  std::string qualified() const { return file + "." + name; }
};

struct LibraryProcedure {
  std::string module;  ///< the module's dotted name (what `include src` takes), e.g. "basic_movements.Turns"
  std::string name;    ///< the procedure's name
  std::string path;    ///< the .pha file
  int line = 0;        ///< where it is defined
  std::vector<std::string> params;  ///< R10.1 parameter names, document order
  std::string qualified() const { return module + "." + name; }
};

struct Library {
  std::string root;
  std::vector<LibraryClip> clips;            ///< by file, then the file's order
  std::vector<LibraryProcedure> procedures;  ///< by module, then document order
  /// Files that could not be read: one error each, at the file.
  Diagnostics problems;

  /// Entries whose qualified name contains every space-separated word of `query`, case-insensitive
  /// ("" = all).
  std::vector<const LibraryClip*> findClips(std::string_view query) const;
  std::vector<const LibraryProcedure*> findProcedures(std::string_view query) const;
};

/// Reads every clip file (the extensions of clipFileExtensions(); the one R4.4 prefers where one
/// dotted name has several) and every `.pha` module under `root`, in name order, skipping hidden
/// folders. Clip files are read with readClipFile and `options` (its x3dClips converts X3D and
/// BVH files); a file that fails is named in `problems` and the scan goes on.
Library scanLibrary(const std::string& root, const LoadOptions& options);

}  // namespace hanim::pha::edit
