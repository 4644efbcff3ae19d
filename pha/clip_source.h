// Where the clips of a `load` come from (R4.4): OGRE skeleton XML is read by core; `.x3d` clip
// files need the X3D converter, which lives in another library, so the loader takes it as a
// pluggable function set by the program (the `pha` CLI wires converters/x3d2ogre/conversion.h in when
// that library is built).
#pragma once

#include "core/ogre_xml.h"

#include <functional>
#include <string>

namespace hanim::pha {

/// Converts the clips of an X3D file (TimeSensor + interpolators, or HAnimMotion) into a skeleton
/// file with its animations. Throws hanim::InputError (with file/line) or std::exception on
/// failure; the loader reports the failure at the `load` element.
using X3dClipLoader = std::function<SkeletonFile(const std::string& path)>;

}  // namespace hanim::pha
