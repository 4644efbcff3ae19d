#include "pha/bake_ogre.h"

#include "core/ogre_xml.h"

namespace hanim::pha {

std::string bakeOgreSkeletonXml(const Skeleton& skeleton, const Clip& baked, Diagnostics* report) {
  return writeSkeletonXml(skeleton, {baked}, report);
}

}  // namespace hanim::pha
