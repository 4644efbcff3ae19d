// libFuzzer target: the OGRE XML readers (skeleton and mesh) on arbitrary bytes. Any InputError is
// a correct answer; a crash, leak, hang or other exception is a bug.
#include "core/ogre_xml.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  hanim::XmlLimits limits;
  limits.maxFileBytes = 1 << 20;
  try {
    const hanim::XmlDocument doc = hanim::XmlDocument::parseMemory(text, "fuzz.xml", limits);
    try {
      hanim::SkeletonFile s = hanim::readSkeletonXml(doc);
      (void)hanim::writeSkeletonXml(s.skeleton, s.clips);
    } catch (const hanim::InputError&) {
    }
    try {
      hanim::Mesh m = hanim::readMeshXml(doc);
      (void)hanim::writeMeshXml(m);
    } catch (const hanim::InputError&) {
    } catch (const std::invalid_argument&) {
      // the writer refuses meshes OGRE cannot take (e.g. duplicate material names): fine
    }
  } catch (const hanim::InputError&) {
  }
  return 0;
}
