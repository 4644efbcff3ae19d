// `pha bake --format ogre`: the baked clip as OGRE skeleton XML (core/ogre_xml.h writer: keys as
// deltas from the bind pose, ogre-xml.md §9), one animation named after the entry procedure.
#pragma once

#include "core/clip.h"
#include "core/diagnostics.h"
#include "core/skeleton.h"

#include <string>

namespace hanim::pha {

/// The .skeleton.xml text: `skeleton` (the model's bones, unchanged) with the one animation `baked`.
/// Throws std::invalid_argument when the writer refuses (see writeSkeletonXml).
std::string bakeOgreSkeletonXml(const Skeleton& skeleton, const Clip& baked, Diagnostics* report = nullptr);

}  // namespace hanim::pha
