#include "converters/bvh/bvh_humanoid.h"
#include "converters/bvh/bvh_reader.h"
#include "core/x3d_writer.h"
#include "tests/fuzz/harness/harness.h"

namespace hanim::fuzz {

void bvhReader(std::string_view bytes) {
  bvh::BvhLimits limits;  // robustness, not capacity: small enough for many runs per second
  limits.maxJoints = 512;
  limits.maxFrames = 10'000;
  limits.maxValues = 200'000;
  bvh::BvhFile file;
  try {
    file = bvh::parseBvh(bytes, "fuzz.bvh", limits);
  } catch (const InputError&) {
    return;
  }
  // what bvh2hanim does with it: the humanoid under each unit rule, and its X3D text
  for (bvh::Units units : {bvh::Units::Auto, bvh::Units::Centimetres}) {
    Diagnostics d;
    bvh::HumanoidOptions o;
    o.units = units;
    o.clipName = "fuzz";
    const bvh::HumanoidConversion h = bvh::bvhToHumanoid(file, o, d);
    (void)writeX3dHumanoid(h.scene);
  }
}

}  // namespace hanim::fuzz
