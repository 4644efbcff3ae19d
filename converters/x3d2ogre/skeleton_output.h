// The skeleton stylesheet's output without re-parsing it (issue 3, speed). Reading the serialised
// skeleton XML back with core's reader (the check that a user's stylesheet wrote a skeleton OGRE
// loads as meant) cost a third of a JinLOA4 conversion: a DOM of every keyframe, built and freed.
// Instead the result tree — before the keyframe lists are spliced in — gives the structure (bones,
// bind poses, hierarchy, animations, tracks), and the keys are computed from the C++ clips exactly
// as core's readSkeletonXml computes them back from the deltas the splice writes (same doubles,
// same rounding to float, same sort and hemisphere continuity), so the SkeletonFile is the one the
// reader would return. Tested for equality, to the bit, on every corpus humanoid.
#pragma once

#include "converters/x3d2ogre/xslt_bulk.h"
#include "core/ogre_xml.h"

#include <libxml/tree.h>

#include <optional>
#include <string>

namespace hanim::x3d {

/// The SkeletonFile that readSkeletonXml would read from `result` once serialised and spliced
/// with `bulk` (whose skeleton and clips must be set). Returns nullopt — the caller then reads the
/// serialised output back the slow, authoritative way, which also gives the reader's error
/// message — whenever the tree is not plainly the expected shape: a value the reader would reject
/// or round differently, a track whose first <keyframes> does not hold exactly one
/// <h:keyframes/> placeholder and nothing else, a placeholder anywhere else, literal <keyframe>
/// elements. Throws InputError as readPlaceholder does for a placeholder with bad indices.
std::optional<SkeletonFile> readSkeletonOutput(const xmlDoc* result, const BulkData& bulk, const std::string& name);

}  // namespace hanim::x3d
