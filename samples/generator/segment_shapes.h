// Rigid segment shapes of the LOA1 sample humanoid: one Shape per segment, from X3D primitives
// (Sphere, Box, Cylinder) and IndexedFaceSet tapered capsules, in coordinates relative to the
// joint centre (the segment's Transform carries the centre, see x3d_writer.h).
#pragma once

#include "samples/generator/body.h"

#include <map>
#include <string>
#include <vector>

namespace hanim::samples {

/// X3D markup per joint index for HumanoidDoc::segmentShapes. Indentation fits the writer.
std::map<int, std::string> buildSegmentShapes(const std::vector<JointDef>& joints, const BodyProportions& body);

}  // namespace hanim::samples
