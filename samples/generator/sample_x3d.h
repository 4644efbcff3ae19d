// The sample humanoids and clip files as X3D 4.0 XML, written by core's X3D writer
// (core/x3d_writer.h; hanim.md §3, §5, §6, §7).
//
// Layout decisions (also in samples/README.md):
// - profile='Immersive' with <component name='HAnim' level='1'/> (no HAnimMotion, so level 1).
// - Every joint has one HAnimSegment (the standard segment of that joint); Sites sit in segments.
// - A segment's shapes are wrapped in one Transform whose translation equals the joint centre
//   (the Schematron convention, hanim.md §3.3), so the shape coordinates are relative to the centre.
// - joints/segments/sites are listed again as USE nodes (containerField joints/segments/sites).
// - A skin Shape USEs the humanoid's skinCoord/skinNormal nodes (hanim.md §5); every joint lists
//   one weight per skinCoordIndex, and each vertex's weights sum to exactly 1 (in 1/1000 steps).
#pragma once

#include "core/x3d_writer.h"
#include "samples/generator/body.h"
#include "samples/generator/clip_authoring.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace hanim::samples {

/// One joint's influence on a skin vertex (joint: index into HumanoidDoc::joints).
using Influence = X3dInfluence;

/// A skinned surface in humanoid coordinates, default pose.
struct SkinMesh {
  std::vector<glm::dvec3> positions;               ///< metres
  std::vector<glm::dvec3> normals;                 ///< unit, one per position
  std::vector<uint32_t> triangles;                 ///< 3 indices per triangle, counter-clockwise from outside
  std::vector<std::vector<Influence>> influences;  ///< per vertex, at most 4, summing to 1
};

/// The material of a shape (X3D Material fields).
struct MaterialDef {
  glm::dvec3 diffuse{0.8};
  glm::dvec3 specular{0.1};
  double shininess = 0.1;  ///< 0..1
};

/// Everything about one humanoid that goes into a file.
struct HumanoidDoc {
  std::string name;  ///< HAnimHumanoid name (the DEF is hanim_ + name)
  int loa = 1;
  std::vector<std::string> info;  ///< "key=value" strings for HAnimHumanoid.info
  std::vector<JointDef> joints;
  std::vector<SiteDef> sites;
  /// Optional X3D shape markup per joint, written inside the segment's Transform (coordinates
  /// relative to the joint centre). Joints without an entry get an empty segment.
  std::map<int, std::string> segmentShapes;
  bool hasSkin = false;
  SkinMesh skin;
  MaterialDef skinMaterial;
};

/// A whole X3D file: a humanoid plus clips (TimeSensor DEF = clip name, one interpolator per
/// animated joint, ROUTEs). `title` goes to the head meta and WorldInfo.
std::string writeX3d(const HumanoidDoc& humanoid, const std::vector<ClipDef>& clips, const std::string& title,
                     const std::string& description);

/// Decimal text of `v` with at most `decimals` fractional digits (core's formatDecimal).
inline std::string formatNumber(double v, int decimals) { return formatDecimal(v, decimals); }

}  // namespace hanim::samples
