// OGRE 1.12 XML: .skeleton.xml and .mesh.xml, read and write (ogre-xml.md §2, §3, §9). Every OGRE
// XML file the suite writes (x3d2ogre, pha bake, tests, viewer fixtures) comes from these writers.
//
// Writer guarantees (the §9 checklist): <bonehierarchy> always present; bone ids 0..N-1; unit
// rotation axes, radians, angles in [0, pi] (OGRE interpolates keys along the shortest path);
// floats as %.9g (float32 round-trips exactly) and computed values (rotations, key deltas) in the
// shortest form that reads back to the same double, so reading a written file gives back the
// model's floats bit for bit; no leading zeros; every scale written as x/y/z; keys at 0 and at the
// clip length (hold values added, noted as "ogre.endkeys"); keys written as deltas from the bind
// pose (translate = P - bindPos, rotate = bindOri^-1 * Q, scale = S / bindScale); explicit
// weights, at most 4 per vertex (lowest dropped, rest renormalised, reported); one distinct
// material name per submesh; use32bitindexes above 65535 vertices; triangle lists.
// Layout (deterministic: same model, same bytes): the UTF-8 XML declaration, two spaces per level,
// one <keyframe> and one <vertex> per line, empty containers self-closed.
//
// Reader: rejects what OGRE would silently mangle (missing <bonehierarchy>, bone id gaps or
// duplicates, two tracks for one bone, a missing `weight`, partial <scale>, <rotate> without
// <axis>, non-finite numbers) with an InputError naming file and line; keys come back as absolute
// local poses, within [0, length] (keys after the length are replaced by the pose OGRE shows at
// the length).
#pragma once

#include "core/clip.h"
#include "core/diagnostics.h"
#include "core/mesh.h"
#include "core/skeleton.h"
#include "core/xml_document.h"

#include <string>
#include <vector>

namespace hanim {

/// A skeleton file: the skeleton and its animations.
struct SkeletonFile {
  Skeleton skeleton;
  std::vector<Clip> clips;
  bool cumulative = false;  ///< blendmode="cumulative"
};

/// Serialises a skeleton and clips (`cumulative`: blendmode="cumulative", else "average"). Throws
/// std::invalid_argument when the model cannot be written faithfully (invalid skeleton, a track
/// naming a missing bone, two tracks for one bone, two clips of one name, a clip of length <= 0,
/// keys outside [0, length] or unsorted, non-finite values). Tracks without keys are left out.
/// Notes (end keys added) go to `report` when given.
std::string writeSkeletonXml(const Skeleton& skeleton, const std::vector<Clip>& clips, Diagnostics* report = nullptr,
                             bool cumulative = false);

/// Serialises a mesh. Bone assignments are limited to 4 per vertex and renormalised (a warning per
/// submesh that needed it goes to `report`). `boneCount` (0 = unchecked) bounds the bone indices.
/// Throws std::invalid_argument on an empty or duplicate material name, a reserved one
/// (BaseWhite, BaseWhiteNoLighting, DefaultSettings), indices out of range, attribute arrays of
/// the wrong length, or a triangle list whose length is not a multiple of 3.
std::string writeMeshXml(const Mesh& mesh, size_t boneCount = 0, Diagnostics* report = nullptr);

/// What readSkeletonXml gives for the file writeSkeletonXml writes of `written`, bit for bit,
/// computed without writing or parsing (the writer's and the reader's number paths,
/// core/ogre_xml_keys.h): bind rotations rebuilt from their written angle and axis, key poses from
/// their deltas, hold keys at both ends, key rotations hemisphere-continuous, tracks without keys
/// left out. A program that keeps the model in memory beside the file (x3d2ogre's conversion,
/// which pha loads .x3d clip files with) uses it so that memory and file agree.
SkeletonFile asRead(const SkeletonFile& written);

SkeletonFile readSkeletonXml(const XmlDocument& doc);
SkeletonFile readSkeletonXmlFile(const std::string& path);
Mesh readMeshXml(const XmlDocument& doc);
Mesh readMeshXmlFile(const std::string& path);

}  // namespace hanim
