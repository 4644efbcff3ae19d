// Bulk numeric data for the stylesheets (issue 3, speed): the stylesheets map structure (bones,
// hierarchy, animations, tracks, submeshes, materials) from a compact intermediate document, and
// pull the long numeric lists — keyframes of a track, a submesh's vertices, faces and bone
// assignments — as ready-made OGRE XML text from C++ extension functions, written into the output
// unescaped (`xsl:value-of ... disable-output-escaping="yes"`). libxslt then allocates per
// structural node instead of per vertex/keyframe attribute.
//
//   h:keyframes(clip, track)        -> the <keyframe> elements of track `track` (0-based, order of
//                                      the intermediate document) of clip `clip`: time, and the
//                                      pose as a delta from the track bone's bind pose
//                                      (translate = key - bind, rotate = axis-angle of
//                                      bind^-1 * key, scale = key / bind; ogre-xml.md §5.2)
//   h:vertices(submesh)             -> the <vertex> elements of submesh `submesh` (position, then
//                                      normal, colour_diffuse, texcoord when the submesh has them)
//   h:faces(submesh)                -> its <face v1 v2 v3/> elements
//   h:bone-assignments(submesh)     -> its <vertexboneassignment/> elements
//
// Each list starts with a newline and ends with a newline and the indentation of the closing tag
// of the default stylesheets, so the output stays readable. An index outside the data, or a call
// while no data is bound (e.g. an edited stylesheet calling h:vertices from the skeleton
// stylesheet), raises an XPath error, which fails the transformation ([xslt]).
#pragma once

#include "core/clip.h"
#include "core/mesh.h"
#include "core/skeleton.h"

#include <string>
#include <vector>

namespace hanim::x3d {

/// What the bulk functions of the current thread read. Pointers are borrowed; null = not bound.
struct BulkData {
  const Skeleton* skeleton = nullptr;        ///< bind poses of the keyframe deltas (bone lookup by name)
  const std::vector<Clip>* clips = nullptr;  ///< clips in intermediate-document order
  const Mesh* mesh = nullptr;                ///< submeshes in intermediate-document order
};

/// The lists the bulk functions returned while a scope was bound, kept so that the caller can
/// check that the stylesheet placed them (see x3d_mesh_output.h). Empty string = not produced.
struct BulkProduced {
  std::vector<std::string> vertices, faces, boneAssignments;  ///< per submesh index
};

/// Binds `data` for the current thread for the scope's lifetime (restores the previous binding).
class BulkDataScope {
 public:
  explicit BulkDataScope(const BulkData& data);
  ~BulkDataScope();
  /// What was produced so far in this scope (moved out; the scope keeps nothing afterwards).
  BulkProduced takeProduced();
  BulkDataScope(const BulkDataScope&) = delete;
  BulkDataScope& operator=(const BulkDataScope&) = delete;

 private:
  BulkData previous_;
  BulkProduced* previousProduced_;
  BulkProduced produced_;
};

/// The text h:keyframes returns (exposed for tests and the documentation's examples).
std::string keyframesXml(const Track& track, const Transform& bind);
/// The texts h:vertices, h:faces and h:bone-assignments return.
std::string verticesXml(const Geometry& g);
std::string facesXml(const SubMesh& sm);
std::string boneAssignmentsXml(const SubMesh& sm);

/// Registers the bulk functions in the extension namespace (called by registerXsltExtensions).
void registerXsltBulkFunctions();

}  // namespace hanim::x3d
