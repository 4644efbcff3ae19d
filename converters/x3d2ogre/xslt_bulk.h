// Bulk numeric data for the stylesheets (issue 3, speed): the stylesheets map structure (bones,
// hierarchy, animations, tracks, submeshes, materials) from a compact intermediate document and
// mark where the long numeric lists go with placeholder elements in the converter's namespace
// (urn:hanim:x3d2ogre, prefix h). After the transformation C++ writes each list straight into the
// serialised output in place of its placeholder, so libxslt allocates per structural node, not per
// vertex or keyframe attribute, and no list is copied through XPath strings or result-tree text.
//
//   <h:keyframes clip="C" track="T"/>   the <keyframe> elements of track T (0-based, order of the
//                                       intermediate document) of clip C: time, and the pose as a
//                                       delta from the track bone's bind pose (translate = key -
//                                       bind, rotate = axis-angle of bind^-1 * key, scale =
//                                       key / bind; ogre-xml.md §5.2)
//   <h:vertices submesh="S"/>           the <vertex> elements of submesh S (position, then normal,
//                                       colour_diffuse, texcoord when the submesh has them)
//   <h:faces submesh="S"/>              its <face v1 v2 v3/> elements
//   <h:bone-assignments submesh="S"/>   its <vertexboneassignment/> elements
//
// A placeholder of another name in that namespace, a missing or out-of-range index, or one whose
// data is not bound (a mesh placeholder in the skeleton stylesheet) is an error [xslt].
#pragma once

#include "core/clip.h"
#include "core/mesh.h"
#include "core/quaternion.h"
#include "core/skeleton.h"

#include <libxml/tree.h>

#include <string>
#include <vector>

namespace hanim::x3d {

/// The bind pose a track's keyframe deltas are taken from, as the writer uses it: the bind
/// rotation and scale as they read back from their %.9g text (the intermediate document used to
/// carry them as text and the stylesheet passed them to h:delta-*, so the numbers written stayed
/// the same when the lists moved to C++).
struct DeltaBase {
  explicit DeltaBase(const Transform& bind);
  glm::vec3 translation;       ///< bind position
  glm::dquat inverseRotation;  ///< bind^-1
  glm::dvec3 scale;            ///< bind scale (non-zero: readPlaceholder checks)
};

/// One keyframe as written (ogre-xml.md §5.2): translate = key - bind, rotate = axis-angle of
/// bind^-1 * key (angle in [0, pi]), scale = key / bind, each written with formatDoubleTo (the
/// shortest text that reads back to the same double).
struct KeyDelta {
  glm::dvec3 translate{0.0};
  AxisAngle rotate;
  glm::dvec3 scale{1.0};
};
KeyDelta keyDelta(const Key& key, const DeltaBase& base);

/// keyDelta() of every key of every track: [clip][track][key], for clips in intermediate-document
/// order (computed once, used by the splice and by readSkeletonOutput).
using KeyDeltas = std::vector<std::vector<std::vector<KeyDelta>>>;
/// The deltas of `clips`' keys from `skeleton`'s bind poses (tracks naming no bone get none).
KeyDeltas computeKeyDeltas(const Skeleton& skeleton, const std::vector<Clip>& clips);

/// What the placeholders refer to. Pointers are borrowed; null = not available.
struct BulkData {
  const Skeleton* skeleton = nullptr;        ///< bind poses of the keyframe deltas (bone by name)
  const std::vector<Clip>* clips = nullptr;  ///< clips in intermediate-document order
  const Mesh* mesh = nullptr;                ///< submeshes in intermediate-document order
  const KeyDeltas* keyDeltas = nullptr;      ///< computeKeyDeltas(*skeleton, *clips); null = computed per list
};

/// One placeholder element found in a result tree.
struct BulkPlaceholder {
  enum Kind { Keyframes, Vertices, Faces, BoneAssignments } kind;
  size_t a = 0;  ///< clip (Keyframes) or submesh index
  size_t b = 0;  ///< track index (Keyframes)
};

/// Parses a placeholder element (an element in the converter namespace). Throws InputError(`name`,
/// 0, 0, why, "xslt") for an unknown name, a missing/non-integer index or one out of `data`'s range.
BulkPlaceholder readPlaceholder(const xmlNode* n, const BulkData& data, const std::string& name);
/// True for elements in the converter namespace.
bool isPlaceholder(const xmlNode* n);

/// Replaces every placeholder of `result` (modified: each becomes a processing instruction
/// `<?hanim-bulk N?>`), serialises it with `serialise`, and writes each list in place of its
/// instruction. Throws InputError as readPlaceholder does, and when the stylesheet itself wrote a
/// `hanim-bulk` instruction.
template <class Serialise>
std::string serialiseWithBulk(xmlDoc* result, const BulkData& data, const std::string& name, Serialise serialise);

/// The lists written in place of the placeholders: one element per line, each line indented for
/// the default stylesheets' layout; the first line's indentation and the last newline are left
/// to the serialiser's layout around the placeholder.
std::string keyframesXml(const Track& track, const Transform& bind);
std::string verticesXml(const Geometry& g);
std::string facesXml(const SubMesh& sm);
std::string boneAssignmentsXml(const SubMesh& sm);

// ---- implementation detail of serialiseWithBulk ---------------------------------------------------

/// Replaces placeholders by numbered instructions; returns them in document order.
std::vector<BulkPlaceholder> markPlaceholders(xmlDoc* result, const BulkData& data, const std::string& name);
/// Writes `serialised` with each `<?hanim-bulk N?>` replaced by the list of `marks[N]`.
std::string spliceBulk(const std::string& serialised, const std::vector<BulkPlaceholder>& marks, const BulkData& data,
                       const std::string& name);

template <class Serialise>
std::string serialiseWithBulk(xmlDoc* result, const BulkData& data, const std::string& name, Serialise serialise) {
  const std::vector<BulkPlaceholder> marks = markPlaceholders(result, data, name);
  return spliceBulk(serialise(result), marks, data, name);
}

}  // namespace hanim::x3d
