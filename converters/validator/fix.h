// hanim-validate --fix: a corrected copy of an X3D file where fixing is mechanical — joint and segment aliases
// and joint names carrying a DEF-style prefix renamed to their 2.0 names (with their DEFs and every
// USE and ROUTE naming those DEFs), and joint
// DEF prefixes made the humanoid's common prefix (R3.4). Everything else stays byte for byte: the
// edits replace attribute values in the source text, nothing is re-serialised.
#pragma once

#include "core/diagnostics.h"

#include <string>

namespace hanim::x3d {
class Scene;
}

namespace hanim::validate {

struct FixResult {
  std::string text;   ///< the corrected file (== the input when nothing was fixable)
  int renamed = 0;    ///< joints and segments renamed from an alias
  int redefined = 0;  ///< DEFs changed (each also rewrites the USEs and ROUTEs naming it)
  Diagnostics notes;  ///< fix.applied / fix.skipped notes, with places in the input
};

/// Computes the corrected text of the scene's main file, in the encoding it was read in (XML,
/// ClassicVRML or VRML97; not gzipped). Never touches any file.
FixResult fixScene(const x3d::Scene& scene);

}  // namespace hanim::validate
