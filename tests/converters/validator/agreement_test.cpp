// The suite passes its own checks (docs/x3d2ogre.md "Humanoid scale", "Names"): hanim-validate on
// what x3d2ogre writes (.skeleton.xml) finds no error that it does not find on the X3D source, a
// clean source gives a clean skeleton, and the defects the converter carries over (a missing
// name, a repeated name, a missing center) report the same rule id on both.
#include "converters/x3d2ogre/conversion.h"
#include "tests/converters/validator/test_util.h"

#include <set>

using namespace hanim;
using namespace hanim::test;

namespace {

struct Verdicts {
  std::set<std::string> x3dErrors, skeletonErrors, x3dRules, skeletonRules;
  size_t x3dProblems = 0, skeletonProblems = 0;  ///< errors + warnings
  std::string skeletonText;
};

void collect(const validate::FileReport& r, std::set<std::string>& errors, std::set<std::string>& rules,
             size_t& problems) {
  for (const Diagnostic& d : allDiagnostics(r)) {
    if (d.severity == Severity::Note) continue;
    ++problems;
    rules.insert(d.rule);
    if (d.severity == Severity::Error) errors.insert(d.rule);
  }
}

Verdicts judge(const std::string& x3dPath, const std::string& text) {
  Verdicts v;
  Diagnostics d;
  const x3d::Conversion c = x3d::convertX3dText(text, x3dPath, {}, d);
  auto scene = x3d::Scene::loadMemory(text, x3dPath);
  collect(validate::validateScene(*scene), v.x3dErrors, v.x3dRules, v.x3dProblems);
  TempDir dir;
  const std::string sk = dir.file(c.baseName + ".skeleton.xml");
  writeText(sk, c.skeletonXml);
  collect(validate::validateFile(sk), v.skeletonErrors, v.skeletonRules, v.skeletonProblems);
  v.skeletonText = validate::formatText({validate::validateFile(sk)});
  return v;
}

std::string join(const std::set<std::string>& s) {
  std::string out;
  for (const std::string& x : s) out += x + " ";
  return out;
}

void expectAgreement(const Verdicts& v) {
  for (const std::string& e : v.skeletonErrors)
    EXPECT_TRUE(v.x3dErrors.count(e)) << "the skeleton has error [" << e << "], the source only " << join(v.x3dErrors)
                                      << "\n"
                                      << v.skeletonText;
  if (v.x3dProblems == 0) {
    EXPECT_EQ(v.skeletonProblems, 0u) << v.skeletonText;
  }
}

TEST(ValidatorAgreement, EveryCorpusFileAndSample) {
  std::vector<std::string> files;
  if (const std::string dir = corpusFile("x3d"); !dir.empty())
    for (const std::string& n : listDir(dir))
      if (n.size() > 4 && n.substr(n.size() - 4) == ".x3d" && n != "LOA1_WalkAnimation.x3d")  // no humanoid
        files.push_back(dir + "/" + n);
  for (const char* s : {"Mira", "Tomas"})
    files.push_back(std::string(HANIM_SOURCE_DIR) + "/samples/humanoids/" + s + ".x3d");
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    expectAgreement(judge(f, readText(f)));
  }
}

const char* kHead = "<?xml version='1.0' encoding='UTF-8'?>\n<X3D profile='Full' version='4.0'><Scene>\n";
const char* kTail = "</Scene></X3D>\n";

/// A clean four-joint figure (feet on the ground, symmetric) with `humanoidAttributes`, the left hip's
/// name attribute, and centers in metres times `k`.
std::string figure(const std::string& humanoidAttributes, const std::string& leftHip = "name='l_hip'", double k = 1.0) {
  const auto c = [k](double x, double y) {
    return "center='" + std::to_string(x * k) + " " + std::to_string(y * k) + " 0'";
  };
  return std::string(kHead) + "<HAnimHumanoid DEF='hanim_F' name='F' version='2.0' " + humanoidAttributes +
         ">\n<HAnimJoint DEF='hanim_humanoid_root' containerField='skeleton' name='humanoid_root' " + c(0, 0.9) +
         ">\n <HAnimJoint DEF='hanim_sacroiliac' name='sacroiliac' " + c(0, 0.95) +
         ">\n  <HAnimJoint DEF='hanim_l_hip' " + leftHip + " " + c(0.1, 0.9) +
         "/>\n  <HAnimJoint DEF='hanim_r_hip' name='r_hip' " + c(-0.1, 0.9) +
         "/>\n </HAnimJoint>\n</HAnimJoint>\n"
         "<HAnimJoint USE='hanim_humanoid_root' containerField='joints'/>"
         "<HAnimJoint USE='hanim_sacroiliac' containerField='joints'/>"
         "<HAnimJoint USE='hanim_l_hip' containerField='joints'/><HAnimJoint USE='hanim_r_hip' "
         "containerField='joints'/>"
         "\n</HAnimHumanoid>\n" +
         kTail;
}

TEST(ValidatorAgreement, AUniformHumanoidScaleLeavesBothClean) {
  // Centimetres scaled to metres by the humanoid: the skeleton carries no bone scale [pose.scale].
  const Verdicts v = judge("cm.x3d", figure("scale='0.01 0.01 0.01'", "name='l_hip'", 100.0));
  EXPECT_EQ(v.x3dProblems, 0u) << join(v.x3dRules);
  EXPECT_EQ(v.skeletonProblems, 0u) << v.skeletonText;
}

TEST(ValidatorAgreement, TheConvertersRenamesReportTheSourcesDefect) {
  // No name: name.missing on both (the bone is unnamed_hanim_l_hip), not a non-standard insertion.
  const Verdicts missing = judge("m.x3d", figure("", "name=''"));
  EXPECT_TRUE(missing.x3dRules.count("name.missing"));
  EXPECT_TRUE(missing.skeletonRules.count("name.missing")) << missing.skeletonText;
  EXPECT_FALSE(missing.skeletonRules.count("hierarchy.inserted")) << missing.skeletonText;
  expectAgreement(missing);
  // A repeated name: name.duplicate on both (the bone is r_hip_2).
  const Verdicts twice = judge("d.x3d", figure("", "name='r_hip'"));
  EXPECT_TRUE(twice.x3dRules.count("name.duplicate"));
  EXPECT_TRUE(twice.skeletonRules.count("name.duplicate")) << twice.skeletonText;
  EXPECT_FALSE(twice.skeletonRules.count("name.nonstandard")) << twice.skeletonText;
  expectAgreement(twice);
  // No center: pose.center on both (the bone sits at the origin).
  const Verdicts centre = judge("c.x3d", replaceOnce(figure(""), " center='0.100000 0.900000 0'", ""));
  EXPECT_TRUE(centre.x3dRules.count("pose.center"));
  EXPECT_TRUE(centre.skeletonRules.count("pose.center")) << centre.skeletonText;
  expectAgreement(centre);
}

}  // namespace
