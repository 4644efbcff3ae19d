// The one X3D writer of the suite: an H-Anim 2.0 humanoid in an X3D 4.0 scene (XML encoding) with
// its clips as TimeSensors and interpolators. The sample generator writes the project's humanoids
// and clip libraries with it, and `pha bake --format x3d` its baked humanoids.
//
// What it writes (hanim.md §3, §5, §6, §7):
// - profile Immersive with <component name='HAnim' level='1'/>; title, description and further
//   <meta> entries in the head; WorldInfo, NavigationInfo EXAMINE, a front Viewpoint at the root
//   joint's height;
// - the HAnimHumanoid (DEF hanim_NAME, version 2.0, loa, info) with the joints nested as in the
//   skeleton (DEF hanim_JOINT, name, center in humanoid coordinates, the default pose), each with
//   its segment (DEF hanim_SEGMENT) holding its shape markup in a Transform at the joint centre
//   and its sites (translation in humanoid coordinates); skinCoordIndex/skinCoordWeight per joint;
//   the skin (a Coordinate skinCoord, a Normal skinNormal and one IndexedFaceSet Shape that USEs
//   them); the joints, segments and sites listed again as USEs (containerField joints, segments,
//   sites);
// - per clip a TimeSensor (DEF = the clip name; the first clip loops when `loop` says so), then
//   a PositionInterpolator per track that translates and an OrientationInterpolator per track
//   (DEF CLIP_JOINT_translation / CLIP_JOINT_rotation), and their ROUTEs.
// Numbers are decimal with at most the given fractional digits (trailing zeros removed, no "-0"):
// deterministic, the same scene gives the same bytes.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hanim {

/// `v` with at most `decimals` fractional digits, trailing zeros and "-0" removed ("0.125", "2").
std::string formatDecimal(double v, int decimals);

struct X3dJoint {
  std::string name;        ///< the joint's name (also its DEF, hanim_NAME)
  int parent = -1;         ///< index into X3dHumanoidScene::joints (parents first); -1: a root
  glm::dvec3 center{0.0};  ///< humanoid coordinates in the default pose, metres
  std::string segment;     ///< its segment's name; "" = no segment (its sites are then not written)
  /// X3D markup written inside the segment, in a Transform whose translation is the centre
  /// (coordinates relative to the centre); indentation should fit the writer's (8 + 2 per depth).
  std::string segmentShapes;
  std::vector<uint32_t> skinIndex;  ///< skinCoordIndex (into X3dSkin::positions)
  std::vector<double> skinWeight;   ///< skinCoordWeight, one per index, written with 3 decimals
};

struct X3dSite {
  std::string name;          ///< with its suffix (_tip, _pt, _view)
  int joint = -1;            ///< the joint whose segment holds it
  glm::dvec3 position{0.0};  ///< humanoid coordinates, default pose (written as translation)
};

struct X3dMaterial {
  glm::dvec3 diffuse{0.8};   ///< diffuseColor, RGB in [0, 1]
  glm::dvec3 specular{0.1};  ///< specularColor
  double shininess = 0.1;    ///< 0..1
};

/// One skinned surface in humanoid coordinates, default pose.
struct X3dSkin {
  std::vector<glm::dvec3> positions;  ///< metres
  std::vector<glm::dvec3> normals;    ///< unit, one per position (written with 3 decimals)
  std::vector<uint32_t> triangles;    ///< 3 indices per triangle, counter-clockwise from outside
  X3dMaterial material;
};

/// The keys of one joint: when not empty, a rotation per key (its `rotation` field) and a
/// translation per key (its `translation` field).
struct X3dTrack {
  int joint = 0;  ///< index into X3dHumanoidScene::joints
  std::vector<glm::dquat> rotations;
  std::vector<glm::dvec3> translations;
};

struct X3dClip {
  std::string name;            ///< TimeSensor DEF
  std::string description;     ///< one line, written as a comment before it ("" = none)
  double cycleInterval = 1.0;  ///< seconds, > 0
  bool loop = false;
  std::vector<double> fractions;  ///< key fractions in [0, 1], non-decreasing; at least 2
  std::vector<X3dTrack> tracks;   ///< each channel with one value per fraction, or empty
};

struct X3dHumanoidScene {
  std::string title, description;
  std::vector<std::pair<std::string, std::string>> meta;  ///< further <meta name content/>, in order
  std::string name;                                       ///< HAnimHumanoid name (DEF hanim_NAME)
  int loa = 1;
  std::vector<std::string> info;  ///< "key=value" strings for HAnimHumanoid.info
  std::vector<X3dJoint> joints;   ///< parents before children; joints[0] is a root (humanoid_root)
  std::vector<X3dSite> sites;
  std::optional<X3dSkin> skin;
  std::vector<X3dClip> clips;
  /// Fractional digits: positions (centres, sites, skin points, translations), rotation axes and
  /// angles, key fractions and cycle intervals.
  int positionDecimals = 4, rotationDecimals = 5, keyDecimals = 5;
};

/// The X3D text. Throws std::invalid_argument when the scene cannot be written as described (no
/// joints, a first joint that is not a root, a parent after its child, a clip with fewer than 2 keys, a track with
/// another number of values than keys, a skin index outside the skin).
std::string writeX3dHumanoid(const X3dHumanoidScene& scene);

}  // namespace hanim
