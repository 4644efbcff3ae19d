#include "samples/generator/sample_set.h"

#include "samples/generator/clip_library.h"
#include "samples/generator/pha_programs.h"
#include "samples/generator/sample_x3d.h"
#include "samples/generator/segment_shapes.h"
#include "samples/generator/skin_builder.h"

#include <string>

namespace hanim::samples {

namespace {

std::string heightInfo(double h) { return "height=" + formatNumber(h, 2); }

HumanoidDoc mira(bool withSkin) {
  const BodyProportions p = miraProportions();
  HumanoidDoc h;
  h.name = "Mira";
  h.loa = 2;
  h.joints = buildJoints(p, 2);
  h.sites = buildSites(p, h.joints, 2);
  h.info = {"authorName=hanim-sample-gen", "copyright=CC0 1.0 (public domain dedication)",
            "usageRestrictions=none",      "humanoidVersion=1",
            heightInfo(p.height),          "gender=female"};
  if (withSkin) {
    h.hasSkin = true;
    h.skin = buildSkin(h.joints, p);
    h.skinMaterial = {{0.86, 0.66, 0.55}, {0.18, 0.16, 0.15}, 0.12};
  }
  return h;
}

HumanoidDoc tomas() {
  const BodyProportions p = tomasProportions();
  HumanoidDoc h;
  h.name = "Tomas";
  h.loa = 1;
  h.joints = buildJoints(p, 1);
  h.sites = buildSites(p, h.joints, 1);
  h.info = {"authorName=hanim-sample-gen", "copyright=CC0 1.0 (public domain dedication)",
            "usageRestrictions=none",      "humanoidVersion=1",
            heightInfo(p.height),          "gender=male"};
  h.segmentShapes = buildSegmentShapes(h.joints, p);
  return h;
}

}  // namespace

std::vector<SampleFile> generateSamples() {
  std::vector<SampleFile> out;
  out.push_back({"humanoids/Mira.x3d", writeX3d(mira(true), {}, "Mira: skinned LOA2 H-Anim humanoid, 1.65 m",
                                                "One seamless skin with smooth weights over 71 joints, in the H-Anim "
                                                "default pose (pha-spec R3.1-R3.5).")});
  out.push_back({"humanoids/Tomas.x3d", writeX3d(tomas(), {}, "Tomas: segmented LOA1 H-Anim humanoid, 1.85 m",
                                                 "One rigid shape per segment, 18 joints, in the H-Anim default pose "
                                                 "(pha-spec R3.1-R3.5).")});
  // The clips are authored on Mira's skeleton; the clip files carry that skeleton without a skin.
  const HumanoidDoc skeleton = mira(false);
  for (const ClipFile& f : clipLibrary(skeleton.joints, miraProportions()))
    out.push_back({"programs/" + f.path, writeX3d(skeleton, f.clips, f.title,
                                                  "Clip library file: one TimeSensor per clip (DEF = clip name), "
                                                  "rotation-only except humanoid_root (pha-spec R3.7).")});
  for (auto& f : phaPrograms()) out.push_back(f);
  return out;
}

}  // namespace hanim::samples
