// The H-Anim view of a loaded X3D scene (x3d_scene.h): humanoids with their joint tree, segments,
// sites, skin and motions, read from X3D 3.x/4.x nodes with or without the `HAnim` prefix and
// from H-Anim 1.1 humanoids written as ProtoInstances (Humanoid/Joint/Segment/Site, whose root
// sits in `humanoidBody` or `skeleton`). Field values are the file's default pose, parsed but not
// interpreted (the OGRE mapping is converters/x3d2ogre/conversion.h's job).
#pragma once

#include "converters/x3d/scene.h"
#include "core/diagnostics.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace hanim::x3d {

/// Transform-like fields of a Joint, Site or Humanoid as written (X3D defaults when absent).
struct TransformFields {
  glm::dvec3 translation{0.0};      ///< metres (file units), parent frame
  glm::dvec4 rotation{0, 0, 1, 0};  ///< axis (any length) + angle in radians
  glm::dvec3 scale{1.0};            ///< per axis
  glm::dvec4 scaleOrientation{0, 0, 1, 0};
  glm::dvec3 center{0.0};  ///< pivot, in the node's parent frame
};

/// The 4x4 matrix of an X3D Transform: T * C * R * SR * S * SR^-1 * C^-1 (hanim.md §4.1).
/// Throws InputError ("x3d.rotation") for a zero rotation axis with a non-zero angle.
glm::dmat4 transformMatrix(const TransformFields& t, const Place& where = {});

/// Reads the transform fields of a node (absent fields keep their defaults). Throws InputError on
/// malformed numbers (rule "x3d.number").
TransformFields readTransformFields(const Node& node);

struct HumanoidJoint {
  const Node* node = nullptr;              ///< the joint node (resolved through USE)
  std::string name;                        ///< the `name` field as written ("" when missing)
  int parent = -1;                         ///< index into Humanoid::joints; -1 = a top-level joint
  TransformFields pose;                    ///< default pose (the file's field values)
  std::vector<int32_t> skinCoordIndex;     ///< as written (may be invalid; checked by the converter)
  std::vector<double> skinCoordWeight;     ///< as written
  std::vector<const Node*> segments;       ///< Segment children
  std::vector<const Node*> otherChildren;  ///< non-H-Anim children (Shapes, Transforms...): rigid geometry
  /// Empty for a joint in its parent joint's children. For a joint found below a segment or a
  /// grouping node of its parent joint (legal X3D, drawn by browsers, not H-Anim): the nodes on the
  /// way down from the parent joint, outermost first; their transforms (Transform, Site) lie between
  /// the parent joint's frame and this joint's.
  std::vector<const Node*> via;
};

struct HumanoidSite {
  const Node* node = nullptr;
  std::string name;
  int joint = -1;  ///< the joint whose frame it lives in; -1 = humanoid frame (top level)
};

struct Humanoid {
  const Node* node = nullptr;  ///< the HAnimHumanoid (or 1.1 `Humanoid` proto instance) node
  std::string name;            ///< `name` field ("" when missing)
  std::string version;         ///< `version` field as written
  int loa = -1;                ///< `loa` field; -1 when absent
  TransformFields transform;   ///< the humanoid's own translation/rotation/scale/center
  /// Joints in depth-first document order: every parent comes before its children. A joint reached
  /// twice (USE inside the skeleton) appears once, with a warning.
  std::vector<HumanoidJoint> joints;
  std::vector<HumanoidSite> sites;
  const Node* skinCoord = nullptr;   ///< Coordinate/CoordinateDouble in `skinCoord`, or nullptr
  const Node* skinNormal = nullptr;  ///< Normal in `skinNormal`, or nullptr
  /// The skin in the binding pose (H-Anim 2.0 skinBindingCoords/skinBindingNormals, hanim.md §4.4):
  /// indexed like skinCoord/skinNormal. Read from the X3D 4 SFNode (a Coordinate/Normal) or older
  /// X_ITE's singular skinBindingCoord/skinBindingNormal. `present` is false when absent; the values
  /// may still be unusable (count ≠ skinCoord's), which the mesh builder warns about.
  struct BindingArray {
    bool present = false;
    std::vector<glm::dvec3> values;
    Place place;  ///< the node or field that gave them
  };
  BindingArray skinBindingCoords, skinBindingNormals;
  std::vector<const Node*> skin;     ///< nodes in `skin` (Shapes, Groups, Transforms)
  std::vector<const Node*> motions;  ///< HAnimMotion nodes in `motions`
  std::string skeletalConfiguration = "BASIC";
  std::vector<glm::dvec3> jointBindingPositions;  ///< per `joints` list entry (H-Anim 2.0 §4.4); empty = none
  std::vector<glm::dvec4> jointBindingRotations;
  std::vector<glm::dvec3> jointBindingScales;
  std::vector<const Node*> jointsList;  ///< the `joints` field's nodes, in order

  /// Index of `node` in joints, or -1.
  int jointIndex(const Node* node) const;
  /// True when it has a skinCoord and at least one joint with skinCoordIndex (a skinned humanoid).
  bool skinned() const;
};

/// An SFString field's text ("" when absent; a quoted value is unquoted).
std::string stringField(const Node& n, const char* name);
/// What diagnostics call a node: its DEF, else its `name` field, else "".
std::string nodeLabel(const Node& n);

/// True for HAnimHumanoid / Humanoid (and likewise for the others), X3D prefix or 1.1 proto name.
bool isHumanoidNode(const Node& n);
bool isJointNode(const Node& n);
bool isSegmentNode(const Node& n);
bool isSiteNode(const Node& n);
bool isDisplacerNode(const Node& n);
bool isMotionNode(const Node& n);

/// Every humanoid of the scene (DEF'd nodes, not their USEs), in document order, including those in
/// Inline'd files. A joint below a segment or a grouping node of a joint joins the skeleton under
/// that joint, with its shapes and sites (HumanoidJoint::via; a warning
/// "hierarchy.joint-in-segment"). Structural problems (a joint reached twice) are warnings in
/// `diags`; malformed numbers throw InputError.
std::vector<Humanoid> findHumanoids(const Scene& scene, Diagnostics& diags);

}  // namespace hanim::x3d
