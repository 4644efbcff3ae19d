// hanim-validate: H-Anim naming, hierarchy, default-pose, skin and version checks for X3D
// humanoids (XML encoding) and OGRE .skeleton.xml files. Rules: docs/hanim-validate.md and
// validator_rules.h; contracts: architecture.md §4-§5.
#pragma once

#include "core/diagnostics.h"

#include <optional>
#include <string>
#include <vector>

namespace hanim {
class XmlDocument;
namespace x3d {
class Scene;
}
}  // namespace hanim

namespace hanim::validate {

struct Options {
  /// LOA (0..4) to check against; nullopt = the humanoid's declared loa (none declared or -1: the
  /// completeness checks are skipped, the hierarchy checks still run).
  std::optional<int> loa;
};

/// The findings for one humanoid (one JSON entry of "files", architecture.md §5). A file with no
/// humanoid, or one that cannot be read, still gives one entry holding its diagnostics.
struct HumanoidReport {
  std::string file;                     ///< path as given
  std::optional<std::string> humanoid;  ///< HAnimHumanoid name (OGRE: the skeleton file's base name)
  std::optional<std::string> version;   ///< HAnimHumanoid version as written (absent: nullopt)
  std::optional<int> declaredLoa;       ///< loa as written (absent: nullopt)
  int completeLoa = -1;                 ///< highest LOA whose joints are all present (names resolved
                                        ///< through aliases); -1 when not even humanoid_root is there
  int joints = 0;                       ///< joints in the skeleton (USE entries not counted)
  Diagnostics diagnostics;              ///< in source order within each check
};

struct FileReport {
  std::string file;
  bool unreadable = false;                ///< the file could not be read at all: exit status 2
  std::vector<HumanoidReport> humanoids;  ///< one per humanoid, at least one
};

/// Reads and checks one file: X3D when the root element is <X3D>, an OGRE skeleton when it is
/// <skeleton>. Never throws for bad input; every problem becomes a diagnostic.
FileReport validateFile(const std::string& path, const Options& options = {});
/// Checks an X3D scene that is already loaded (its loader diagnostics are included).
FileReport validateScene(const x3d::Scene& scene, const Options& options = {});
/// Checks a parsed OGRE .skeleton.xml document.
FileReport validateSkeletonDocument(const XmlDocument& doc, const std::string& file, const Options& options = {});

/// 2 if a file was unreadable; else 1 if any error (or, with `werror`, any warning); else 0.
int exitStatus(const std::vector<FileReport>& reports, bool werror);

/// GCC-style lines `FILE:LINE:COL: severity: message [rule]`, one per diagnostic.
std::string formatText(const std::vector<FileReport>& reports);
/// One summary line per humanoid ("Jin.x3d: humanoid 'Jin' 2.0, loa 4 (complete 2), 146 joints:
/// 0 errors, 1 warning, 0 notes").
std::string formatSummary(const std::vector<FileReport>& reports);
/// The JSON document of architecture.md §5 (keys in that order, 2-space indented, newline-terminated).
std::string formatJson(const std::vector<FileReport>& reports);

}  // namespace hanim::validate
