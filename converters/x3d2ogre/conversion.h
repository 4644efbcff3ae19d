// The conversion job X3D H-Anim -> OGRE (docs/x3d2ogre.md). Passes, each in its own file:
//   1. read the scene (converters/x3d/scene.h), its humanoids (humanoid.h) and clips (animation.h);
//   2. per humanoid, the maths: the bind pose (bind_pose.h), the clips' keys (clip_keys.h) and
//      the mesh (humanoid_mesh.h: triangulation, normals, vertex splitting, weights, materials);
//   3. the normalised H-Anim document (converters/x3d/normalized_view.h) with the submeshes the
//      mesh pass made;
//   4. the stylesheets xslt/skeleton.xsl and xslt/mesh.xsl map that document — which humanoid,
//      bone names, which clips and their names, material names — and their result trees are read
//      back and checked (skeleton_output.h, mesh_output.h);
//   5. the OGRE files are written from the model with those decisions by core's one writer per
//      format (core/ogre_xml.h, core/material.h), so the names the stylesheets chose are the ones
//      every file uses (mesh -> material -> skeleton link).
#pragma once

#include "converters/x3d/scene.h"
#include "converters/x3d2ogre/coverage.h"
#include "core/diagnostics.h"
#include "core/material.h"
#include "core/mesh.h"
#include "core/ogre_xml.h"

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace hanim::x3d {

struct ConvertOptions {
  std::string name;            ///< output base name ("" = the input file name without .x3d)
  bool clipsOnly = false;      ///< skeleton + animations only (no mesh, no materials)
  bool keepNames = false;      ///< keep H-Anim 1.x joint names instead of mapping them to 2.0 names
  std::string xsltDir;         ///< folder with skeleton.xsl and mesh.xsl ("" = defaultXsltDir())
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
  /// Every H-Anim and animation node of the input and where it went (coverage.h).
  std::vector<CoverageEntry> coverage;
};

struct Conversion {
  std::string baseName;             ///< e.g. "JinLOA4"
  SkeletonFile skeleton;            ///< what skeletonXml holds: reading skeletonXml back gives it bit for bit
  Mesh mesh;                        ///< what meshXml holds (empty when clipsOnly or without geometry)
  std::vector<Material> materials;  ///< one per submesh of `mesh`, same order (what materialScript holds)
  /// Material::texture -> the image file's path (for the glTF output, x3d_gltf.h).
  std::map<std::string, std::string> textureFiles;
  std::string skeletonXml;     ///< OGRE .skeleton.xml text
  std::string meshXml;         ///< OGRE .mesh.xml text ("" when clipsOnly or the humanoid has no geometry)
  std::string materialScript;  ///< OGRE .material text ("" likewise)
  ConversionSummary summary;
};

/// Converts the humanoid of an X3D file the skeleton stylesheet chooses (the first, by default).
/// Throws InputError for unreadable input, input that is not X3D, a file without a humanoid (rule
/// "humanoid.missing"), malformed numbers, or a stylesheet that fails or whose result cannot give
/// consistent files (rule "xslt", at the stylesheet line). Warnings and notes go to `diags` in
/// input order (Diagnostics::sortByPlace). Broken references — a ROUTE naming a missing node
/// ("x3d.route"), a coordinate index outside its array ("x3d.geometry.index"; texture, normal and
/// colour index problems stay warnings: a default is used), a skinCoordIndex outside skinCoord
/// ("skin.index-range") — are errors: the Conversion is still returned, and the CLI then writes
/// nothing and exits 1.
Conversion convertX3d(const std::string& path, const ConvertOptions& options, Diagnostics& diags);

/// The same for X3D text in memory, named `name` in diagnostics (Inline, ExternProto and texture
/// URLs resolve against name's folder, as for a file of that name).
Conversion convertX3dText(std::string_view text, const std::string& name, const ConvertOptions& options,
                          Diagnostics& diags);

/// The skeleton and clips of an X3D file exactly as `x3d2ogre --clips-only` writes them (used by
/// the PHA loader to load `.x3d` clip files on the fly). Throws like convertX3d.
SkeletonFile convertClipsFromX3d(const std::string& path, Diagnostics& diags);

/// The normalised H-Anim document of an X3D file exactly as the stylesheets read it (with the
/// submeshes unless options.clipsOnly), as indented XML (`x3d2ogre --normalized`). Throws like
/// convertX3d.
std::string normalizedDocument(const std::string& path, const ConvertOptions& options, Diagnostics& diags);

/// The stylesheet folder used when ConvertOptions::xsltDir is empty: $HANIM_XSLT_DIR if set, else
/// the build's xslt/ folder.
std::string defaultXsltDir();

}  // namespace hanim::x3d
