// The one X3D writer of the suite: an H-Anim 2.0 humanoid in an X3D 4.0 scene (XML encoding) with
// its clips as TimeSensors and interpolators. The sample generator writes the project's humanoids
// and clip libraries with it, and `pha bake --format x3d` its baked humanoids.
//
// What it writes (hanim.md §3, §5, §6, §7):
// - profile Immersive with <component name='HAnim' level='1'/>; title, description and further
//   <meta> entries in the head; WorldInfo, NavigationInfo EXAMINE; when asked, a Viewpoint that
//   follows a path (DEF FollowView, first, so browsers bind it), then a front Viewpoint at the
//   root joint's height;
// - the HAnimHumanoid (DEF hanim_NAME, version 2.0, loa, info) with the joints nested as in the
//   skeleton (DEF hanim_JOINT, name, center in humanoid coordinates, the default pose), each with
//   its segment (DEF hanim_SEGMENT) holding its shape markup in a Transform at the joint centre
//   and its sites (translation in humanoid coordinates); skinCoordIndex/skinCoordWeight per joint;
//   the skin (a Coordinate skinCoord, a Normal skinNormal when there are normals, and one
//   IndexedFaceSet Shape per skin part that USEs them, with its Material, an ImageTexture and the
//   skin's TextureCoordinate when the part is textured); the joints, segments and sites listed
//   again as USEs (containerField joints, segments, sites);
// - per clip a TimeSensor (DEF = the clip name; the first clip loops when `loop` says so), then
//   a PositionInterpolator per track that translates and an OrientationInterpolator per track
//   (DEF CLIP_JOINT_translation / CLIP_JOINT_rotation), and their ROUTEs; the follow viewpoint's
//   PositionInterpolator (DEF CLIP_FollowView_position) after the clip that drives it.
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

/// `v` with at most `decimals` fractional digits, trailing zeros and "-0" removed ("0.125", "2"):
/// the correctly rounded decimal of the binary value, as printf's "%.*f" gives it.
std::string formatDecimal(double v, int decimals);
/// The same appended to `out`.
void appendDecimal(std::string& out, double v, int decimals);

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

/// An X3D Material node. Colours and factors are written with 3 decimals; the optional fields
/// only when they differ from X3D's defaults.
struct X3dMaterial {
  std::string def;                ///< its DEF (unique in the scene); "" = none. A DEF seen before is USEd
  glm::dvec3 diffuse{0.8};        ///< diffuseColor, RGB in [0, 1]
  glm::dvec3 specular{0.1};       ///< specularColor, RGB in [0, 1]
  double shininess = 0.1;         ///< 0..1
  double ambientIntensity = 0.2;  ///< 0..1; written when not 0.2 (X3D's default)
  glm::dvec3 emissive{0.0};       ///< emissiveColor, RGB in [0, 1]; written when not black
  double transparency = 0.0;      ///< 0 (opaque) .. 1; written when not 0
};

/// One part of the skin drawn with one appearance: an IndexedFaceSet over the skin's points.
struct X3dSkinPart {
  /// 3 indices into X3dSkin::positions per triangle, counter-clockwise seen from outside.
  std::vector<uint32_t> triangles;
  X3dMaterial material;
  /// ImageTexture url entries, tried in order (relative to the X3D file or absolute); empty = no
  /// texture. A textured part uses the skin's texCoords.
  std::vector<std::string> textureUrls;
};

/// One skinned surface in humanoid coordinates, default pose: shared points (one Coordinate, so
/// every joint's skinCoordIndex reaches every part), drawn as one or more parts.
struct X3dSkin {
  std::vector<glm::dvec3> positions;  ///< metres
  /// Unit, one per position (written with 3 decimals); empty = none (browsers compute them).
  std::vector<glm::dvec3> normals;
  std::vector<glm::dvec2> texCoords;  ///< (s, t) per position, t pointing up (written with 5 decimals); empty = none
  std::vector<X3dSkinPart> parts;     ///< at least one
};

/// One joint's weight on a skin vertex.
struct X3dInfluence {
  int joint = 0;        ///< index into X3dHumanoidScene::joints
  double weight = 0.0;  ///< > 0; a vertex's influences sum to 1 (or are scaled to)
};

/// The weights of one vertex rounded to 1/1000 (skinCoordWeight is written with 3 decimals) so
/// that they sum to exactly 1: each but the largest is rounded and those that round to 0 are
/// dropped, the largest takes the rest; weights are first divided by their sum. Sorted by joint.
/// Throws std::invalid_argument for no influences or a sum that is not positive.
std::vector<X3dInfluence> quantiseSkinWeights(const std::vector<X3dInfluence>& influences);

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

/// A Viewpoint that one clip's TimeSensor moves along a path (a camera that keeps a moving figure
/// in view); its orientation stays fixed.
struct X3dFollowViewpoint {
  std::string description = "Follow";          ///< the browser's name for it
  int clip = 0;                                ///< index into X3dHumanoidScene::clips: the TimeSensor that moves it
  std::vector<glm::dvec3> positions;           ///< metres, one per key fraction of that clip
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};  ///< the view: the camera looks along -Z rotated by it
  glm::dvec3 centerOfRotation{0.0};            ///< EXAMINE's pivot, metres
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
  std::optional<X3dFollowViewpoint> followViewpoint;  ///< none by default
  /// Fractional digits: positions (centres, sites, skin points, translations), rotation axes and
  /// angles, key fractions and cycle intervals.
  int positionDecimals = 4, rotationDecimals = 5, keyDecimals = 5;
};

/// The X3D text. Throws std::invalid_argument when the scene cannot be written as described (no
/// joints, a first joint that is not a root, a parent after its child, a clip with fewer than 2 keys, a track with
/// another number of values than keys, a skin index outside the skin, a skin without parts, a
/// triangle index outside the skin, normals or texture coordinates not one per point, a textured
/// part without texture coordinates, a follow viewpoint whose clip does not exist or whose path has
/// another number of positions than that clip has keys).
std::string writeX3dHumanoid(const X3dHumanoidScene& scene);

}  // namespace hanim
