#include "core/ogre_xml.h"
#include "tests/fuzz/harness/harness.h"

#include <stdexcept>

namespace hanim::fuzz {

void ogreXml(std::string_view text) {
  XmlLimits limits;
  limits.maxFileBytes = 1 << 20;
  try {
    const XmlDocument doc = XmlDocument::parseMemory(text, "fuzz.xml", limits);
    try {
      SkeletonFile s = readSkeletonXml(doc);
      (void)writeSkeletonXml(s.skeleton, s.clips);
    } catch (const InputError&) {
    }
    try {
      Mesh m = readMeshXml(doc);
      (void)writeMeshXml(m);
    } catch (const InputError&) {
    } catch (const std::invalid_argument&) {
      // the writer refuses meshes OGRE cannot take (e.g. duplicate material names): documented
    }
  } catch (const InputError&) {
  }
}

}  // namespace hanim::fuzz
