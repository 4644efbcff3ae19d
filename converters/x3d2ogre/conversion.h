// The conversion job X3D H-Anim -> OGRE (issue 3). Passes:
//   1. C++: load the scene (x3d_scene.h), take the H-Anim view (x3d_humanoid.h) and the clips
//      (x3d_animation.h); name the bones; compute the bind pose from the file's default-pose
//      transforms; turn clips into absolute bone poses at merged key times; build the mesh
//      (triangulation, vertex splitting, weights) and the materials.
//   2. XSLT: the model, written as a small intermediate XML document (docs/x3d2ogre.md §"The
//      intermediate document"), is mapped to OGRE skeleton XML and mesh XML by the stylesheets
//      xslt/skeleton.xsl and xslt/mesh.xsl; the maths they need (bind deltas, axis-angle) are C++
//      extension functions (xslt_extensions.h).
//   3. C++: the stylesheets' output is checked, so a broken user stylesheet is an error, not a bad
//      file: the skeleton's result tree gives the SkeletonFile core's OGRE XML reader would read from
//      the output (x3d_skeleton_output.h; an unusual tree is serialised and read back with the
//      reader itself), the mesh's result tree is checked likewise (x3d_mesh_output.h).
#pragma once

#include "converters/x3d/scene.h"
#include "core/diagnostics.h"
#include "core/material.h"
#include "core/mesh.h"
#include "core/ogre_xml.h"

#include <map>
#include <string>
#include <vector>

namespace hanim::x3d {

struct ConvertOptions {
  std::string name;            ///< output base name ("" = the input file name without .x3d)
  bool clipsOnly = false;      ///< skeleton + animations only (no mesh, no materials)
  bool keepNames = false;      ///< keep H-Anim 1.x joint names instead of mapping them to 2.0 names
  std::string xsltDir;         ///< folder with skeleton.xsl and mesh.xsl ("" = the installed default)
  LoadOptions load;            ///< scene loading limits; load.confineTo also bounds texture files
  int primitiveSegments = 24;  ///< divisions around Sphere/Cylinder/Cone (>= 3)
  /// Largest rotation between successive keys of a track, radians (> 0). Longer steps get extra
  /// keys sampled with X3D's slerp, so OGRE's default nlerp plays within ~2e-6 rad of X3D.
  double maxRotationStep = 0.1;
};

struct ClipSummary {
  std::string name;
  double length = 0;  ///< seconds
  size_t tracks = 0;
  size_t keys = 0;     ///< keys over all tracks as written
  std::string source;  ///< "TimeSensor" / "HAnimMotion"
};

struct ConversionSummary {
  std::string input;
  std::string humanoid;  ///< the humanoid's name (or DEF)
  size_t joints = 0;
  size_t bones = 0;
  size_t vertices = 0;
  size_t triangles = 0;
  size_t submeshes = 0;
  double height = 0;  ///< model-space extent of the bind-pose joints and vertices along Y, metres
  std::vector<ClipSummary> clips;
};

struct Conversion {
  std::string baseName;   ///< e.g. "JinLOA4"
  SkeletonFile skeleton;  ///< the skeleton file as core's reader reads the skeleton output (bit for bit)
  /// True when `skeleton` was built from the stylesheet's result tree and the C++ clips; false when
  /// the tree was unusual and the serialised output was read back with core's reader.
  bool skeletonFromTree = false;
  Mesh mesh;  ///< the mesh (empty when clipsOnly)
  std::vector<Material> materials;
  /// Material::texture -> the image file's path (for the glTF output, x3d_gltf.h).
  std::map<std::string, std::string> textureFiles;
  std::string skeletonXml;     ///< OGRE .skeleton.xml text
  std::string meshXml;         ///< OGRE .mesh.xml text ("" when clipsOnly or the humanoid has no geometry)
  std::string materialScript;  ///< OGRE .material text ("" likewise)
  ConversionSummary summary;
};

/// Converts the first humanoid of an X3D file. Throws InputError for unreadable input, input that
/// is not X3D, a file without a humanoid (rule "hanim.nohumanoid"), malformed numbers, or a
/// stylesheet that fails or produces OGRE XML the reader rejects (rule "xslt"). Warnings and notes
/// go to `diags` (the scene's own diagnostics are appended first). Broken references — a ROUTE
/// naming a missing node ("x3d.route"), a coordinate index outside its array ("x3d.geometry.index"; texture, normal and
/// colour index problems stay warnings: a default is used), a skinCoordIndex outside skinCoord ("skin.index") — are
/// reported as errors: the Conversion is still returned, and the CLI then writes nothing and exits 1.
Conversion convertX3d(const std::string& path, const ConvertOptions& options, Diagnostics& diags);

/// The skeleton and clips of an X3D file exactly as `x3d2ogre --clips-only` writes them (used by
/// the PHA loader to load `.x3d` clip files on the fly). Throws like convertX3d.
SkeletonFile convertClipsFromX3d(const std::string& path, Diagnostics& diags);

/// The stylesheet folder used when ConvertOptions::xsltDir is empty: $HANIM_XSLT_DIR if set, else
/// the build's xslt/ folder.
std::string defaultXsltDir();

}  // namespace hanim::x3d
