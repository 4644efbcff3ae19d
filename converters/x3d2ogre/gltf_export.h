// `x3d2ogre --gltf`: the converted model as glTF 2.0 binary (architecture.md §4: "also Foo.glb").
#pragma once

#include "converters/x3d2ogre/conversion.h"
#include "core/diagnostics.h"

#include <string>

namespace hanim::x3d {

/// The .glb of a conversion, written by core/gltf_writer.h: the skeleton and the clips exactly as
/// the OGRE skeleton output holds them (Conversion::skeleton: same bones, bind pose and keys), and,
/// when the conversion has a mesh, the skinned mesh with its materials. An ImageTexture file that
/// is not PNG or JPEG (the image types glTF 2.0 allows) or cannot be read is left out with a
/// warning (rule "gltf.texture", one per file); the material keeps its colours.
std::string conversionGlb(const Conversion& conversion, Diagnostics& diags);

}  // namespace hanim::x3d
