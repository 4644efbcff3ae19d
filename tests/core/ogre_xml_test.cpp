// OGRE XML writer and reader (ogre-xml.md §2, §3, §9): round trips and rejections.
#include "core/ogre_xml.h"
#include "core/quaternion.h"
#include "tests/support/test_model.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::test;

namespace {

// q and -q are the same orientation; the reader makes tracks sign-continuous (R7.8)
bool sameBits(const glm::quat& a, const glm::quat& b) { return a == b || a == -b; }

SkeletonFile parseSkeleton(const std::string& xml) {
  return readSkeletonXml(XmlDocument::parseMemory(xml, "t.skeleton.xml"));
}
Mesh parseMesh(const std::string& xml) { return readMeshXml(XmlDocument::parseMemory(xml, "t.mesh.xml")); }

// The line of the InputError raised by `f`, or -1 if none was raised.
template <class F>
int errorLine(F f, std::string* message = nullptr) {
  try {
    f();
  } catch (const InputError& e) {
    if (message) *message = e.what();
    return e.diagnostic.line;
  }
  return -1;
}

}  // namespace

TEST(OgreXmlWriter, FollowsTheChecklist) {
  const std::string xml = writeSkeletonXml(testSkeleton(), testClips());
  EXPECT_NE(xml.find("<bonehierarchy>"), std::string::npos);
  EXPECT_NE(xml.find("<bone id=\"5\" name=\"l_radiocarpal\">"), std::string::npos);
  EXPECT_EQ(xml.find("factor="), std::string::npos) << "scale is always written as x/y/z";
  EXPECT_NE(xml.find("<scale x=\"1\" y=\"1\" z=\"1\"/>"), std::string::npos);
  // l_shoulder's first key is at 0.5: a hold key at 0 and one at the length 2 are added
  const size_t track = xml.find("<track bone=\"l_shoulder\">");
  ASSERT_NE(track, std::string::npos);
  const size_t end = xml.find("</track>", track);
  const std::string t = xml.substr(track, end - track);
  EXPECT_NE(t.find("<keyframe time=\"0\">"), std::string::npos);
  EXPECT_NE(t.find("<keyframe time=\"2\">"), std::string::npos);
  // the bind pose of a bone with identity bind rotation writes angle 0 about X
  EXPECT_NE(xml.find("<bone id=\"4\" name=\"l_elbow\">\n      <position x=\"0.300000012\" y=\"0\" z=\"0\"/>\n      "
                     "<rotation angle=\"0\">\n        <axis x=\"1\" y=\"0\" z=\"0\"/>"),
            std::string::npos);
}

TEST(OgreXmlWriter, FloatsRoundTripExactly) {
  // %.9g: every float32 comes back bit for bit
  for (float v : {0.1f, 1.0f / 3.0f, 123456.789f, -1.17549435e-38f, 3.40282347e38f, 1e-7f}) {
    const std::string s = formatFloat(v);
    EXPECT_EQ(std::strtof(s.c_str(), nullptr), v) << s;
  }
  EXPECT_EQ(formatFloat(-0.0f), "0");
  EXPECT_EQ(formatFloat(0.300000012f), "0.300000012");
}

TEST(OgreXmlRoundTrip, SkeletonBindPoseIsExact) {
  const Skeleton s = testSkeleton();
  const SkeletonFile r = parseSkeleton(writeSkeletonXml(s, {}));
  ASSERT_EQ(r.skeleton.bones.size(), s.bones.size());
  for (size_t i = 0; i < s.bones.size(); ++i) {
    EXPECT_EQ(r.skeleton.bones[i].name, s.bones[i].name);
    EXPECT_EQ(r.skeleton.bones[i].parent, s.bones[i].parent);
    EXPECT_EQ(r.skeleton.bones[i].bind.translation, s.bones[i].bind.translation) << "positions are bitwise exact";
    EXPECT_EQ(r.skeleton.bones[i].bind.scale, s.bones[i].bind.scale);
    // rotations pass through OGRE's angle-axis form, computed in double: still bit for bit
    EXPECT_TRUE(sameBits(r.skeleton.bones[i].bind.rotation, s.bones[i].bind.rotation)) << s.bones[i].name;
  }
}

TEST(OgreXmlRoundTrip, TextIsStableAfterOneRoundTrip) {
  // write -> read -> write gives the same bytes (the format is a fixed point after one pass)
  const std::string a = writeSkeletonXml(testSkeleton(), testClips());
  const SkeletonFile r = parseSkeleton(a);
  const std::string b = writeSkeletonXml(r.skeleton, r.clips);
  const SkeletonFile r2 = parseSkeleton(b);
  EXPECT_EQ(writeSkeletonXml(r2.skeleton, r2.clips), b);
}

TEST(OgreXmlRoundTrip, ClipKeysComeBackAsAbsolutePosesBitForBit) {
  const Skeleton s = testSkeleton();
  const std::vector<Clip> clips = testClips();
  const SkeletonFile r = parseSkeleton(writeSkeletonXml(s, clips));
  ASSERT_EQ(r.clips.size(), clips.size());
  for (size_t c = 0; c < clips.size(); ++c) {
    EXPECT_EQ(r.clips[c].name, clips[c].name);
    EXPECT_EQ(r.clips[c].length, clips[c].length);
    ASSERT_EQ(r.clips[c].tracks.size(), clips[c].tracks.size());
    for (size_t t = 0; t < clips[c].tracks.size(); ++t) {
      const Track& o = clips[c].tracks[t];
      const Track& b = r.clips[c].tracks[t];
      EXPECT_EQ(b.bone, o.bone);
      // the writer pins hold keys at 0 and at the length; the original keys follow bit for bit
      const size_t offset = o.keys.front().time > 0.0f ? 1 : 0;
      const size_t extra = offset + (o.keys.back().time < clips[c].length ? 1 : 0);
      ASSERT_EQ(b.keys.size(), o.keys.size() + extra) << o.bone;
      for (size_t k = 0; k < o.keys.size(); ++k) {
        const Key& x = b.keys[k + offset];
        EXPECT_EQ(x.time, o.keys[k].time);
        EXPECT_EQ(x.pose.translation, o.keys[k].pose.translation) << o.bone << " key " << k;
        EXPECT_TRUE(sameBits(x.pose.rotation, o.keys[k].pose.rotation)) << o.bone << " key " << k;
        EXPECT_EQ(x.pose.scale, o.keys[k].pose.scale);
      }
      EXPECT_EQ(b.keys.front().time, 0.0f);
      EXPECT_EQ(b.keys.back().time, clips[c].length);
    }
  }
}

TEST(OgreXmlRoundTrip, DeltaFromBindIsWhatTheFileHolds) {
  // bind rotation Rz(30°), key Ry(40°)·Rz(30°) => the file's rotate is Rz(-30°)·Ry(40°)·Rz(30°)
  const std::string xml = writeSkeletonXml(testSkeleton(), testClips());
  const size_t t = xml.find("<track bone=\"humanoid_root\">");
  const size_t k = xml.find("<keyframe time=\"0.800000012\">", t);
  ASSERT_NE(k, std::string::npos);
  // translate delta (0.1, -0.05, 0.3)
  // the delta is computed in double from the floats 0.1, 0.95 - 1.0 and 0.32 - 0.02
  const double dx = double(0.1f), dy = double(1.0f - 0.05f) - 1.0, dz = double(0.02f + 0.3f) - double(0.02f);
  const std::string expect =
      "<translate x=\"" + formatDouble(dx) + "\" y=\"" + formatDouble(dy) + "\" z=\"" + formatDouble(dz) + "\"/>";
  EXPECT_NE(xml.find(expect, k), std::string::npos) << expect << "\n" << xml.substr(k, 300);
  const size_t a = xml.find("angle=\"", k) + 7;
  EXPECT_NEAR(std::stod(xml.substr(a)), 40.0 * 3.14159265358979 / 180.0, 1e-6);  // conjugation keeps the angle
}

TEST(OgreXmlRoundTrip, MeshIsExactAndWeightsLimitedToFour) {
  const Mesh m = testMesh();
  Diagnostics report;
  const std::string xml = writeMeshXml(m, 6, &report);
  ASSERT_EQ(report.count(Severity::Warning), 1u) << report.format();
  EXPECT_NE(report.items[0].message.find("1 vertices had more than 4"), std::string::npos) << report.items[0].message;
  const Mesh r = parseMesh(xml);
  ASSERT_EQ(r.submeshes.size(), 2u);
  EXPECT_EQ(r.skeletonLink, "model.skeleton");
  for (size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(r.submeshes[s].material, m.submeshes[s].material);
    EXPECT_EQ(r.submeshes[s].indices, m.submeshes[s].indices);
    EXPECT_EQ(r.submeshes[s].geometry.positions, m.submeshes[s].geometry.positions);
    EXPECT_EQ(r.submeshes[s].geometry.normals, m.submeshes[s].geometry.normals);
    EXPECT_EQ(r.submeshes[s].geometry.uvs, m.submeshes[s].geometry.uvs);
    EXPECT_EQ(r.submeshes[s].geometry.colours, m.submeshes[s].geometry.colours);
  }
  // vertex 6 kept 0.30, 0.25, 0.20, 0.12 of bones 3, 4, 2, 5, renormalised by 0.87
  std::vector<BoneAssignment> v6;
  for (const BoneAssignment& a : r.submeshes[0].assignments)
    if (a.vertex == 6) v6.push_back(a);
  ASSERT_EQ(v6.size(), 4u);
  EXPECT_EQ(v6[0].bone, 3);
  EXPECT_NEAR(v6[0].weight, 0.30f / 0.87f, 1e-7f);
  EXPECT_EQ(v6[3].bone, 5);
  EXPECT_NEAR(v6[3].weight, 0.12f / 0.87f, 1e-7f);
  // and a second write of what was read is identical (the weights sum to 1 already)
  EXPECT_EQ(writeMeshXml(r, 6), xml);
}

TEST(OgreXmlWriter, Uses32BitIndicesAbove65535Vertices) {
  Mesh m;
  SubMesh s;
  s.material = "big";
  for (uint32_t i = 0; i < 65536 + 2; ++i) s.geometry.positions.emplace_back(float(i % 100), float(i / 100), 0.0f);
  s.indices = {0, 1, 65537};
  m.submeshes.push_back(s);
  const std::string xml = writeMeshXml(m);
  EXPECT_NE(xml.find("use32bitindexes=\"true\""), std::string::npos);
  m.submeshes[0].geometry.positions.resize(65535);
  m.submeshes[0].indices = {0, 1, 2};
  EXPECT_NE(writeMeshXml(m).find("use32bitindexes=\"false\""), std::string::npos);
}

TEST(OgreXmlWriter, RejectsWhatOgreWouldMangle) {
  Mesh m = testMesh();
  m.submeshes[1].material = m.submeshes[0].material;
  EXPECT_THROW(writeMeshXml(m), std::invalid_argument) << "duplicate material";
  m.submeshes[1].material = "BaseWhite";
  EXPECT_THROW(writeMeshXml(m), std::invalid_argument) << "reserved material";
  m = testMesh();
  m.submeshes[0].indices.push_back(999);
  EXPECT_THROW(writeMeshXml(m), std::invalid_argument);
  std::vector<Clip> c = testClips();
  c[0].tracks.push_back(c[0].tracks[0]);
  EXPECT_THROW(writeSkeletonXml(testSkeleton(), c), std::invalid_argument) << "two tracks for one bone";
  c = testClips();
  c[0].tracks[0].bone = "nosuch";
  EXPECT_THROW(writeSkeletonXml(testSkeleton(), c), std::invalid_argument);
  c = testClips();
  c[1].length = 0.0f;
  EXPECT_THROW(writeSkeletonXml(testSkeleton(), c), std::invalid_argument);
}

TEST(OgreXmlReader, RejectsMissingBoneHierarchy) {
  std::string msg;
  EXPECT_EQ(
      errorLine([] { parseSkeleton("<skeleton>\n<bones>\n<bone id=\"0\" name=\"a\"/>\n</bones>\n</skeleton>\n"); },
                &msg),
      1);
  EXPECT_NE(msg.find("bonehierarchy"), std::string::npos);
}

TEST(OgreXmlReader, RejectsIdGapsAndDuplicates) {
  EXPECT_EQ(errorLine([] {
              parseSkeleton(
                  "<skeleton>\n<bones>\n<bone id=\"0\" name=\"a\"/>\n<bone id=\"2\" "
                  "name=\"b\"/>\n</bones>\n<bonehierarchy/>\n</skeleton>\n");
            }),
            4);
  EXPECT_EQ(errorLine([] {
              parseSkeleton(
                  "<skeleton>\n<bones>\n<bone id=\"0\" name=\"a\"/>\n<bone id=\"0\" "
                  "name=\"b\"/>\n</bones>\n<bonehierarchy/>\n</skeleton>\n");
            }),
            4);
  EXPECT_EQ(errorLine([] {
              parseSkeleton(
                  "<skeleton>\n<bones>\n<bone id=\"0\" name=\"a\"/>\n<bone id=\"01\" "
                  "name=\"b\"/>\n</bones>\n<bonehierarchy/>\n</skeleton>\n");
            }),
            4)
      << "leading zero = octal in OGRE";
}

TEST(OgreXmlReader, RejectsTwoTracksForOneBone) {
  const std::string xml =
      "<skeleton>\n<bones>\n<bone id=\"0\" name=\"a\"/>\n</bones>\n<bonehierarchy/>\n<animations>\n"
      "<animation name=\"x\" length=\"1\">\n<tracks>\n<track bone=\"a\"/>\n<track "
      "bone=\"a\"/>\n</tracks>\n</animation>\n</animations>\n</skeleton>\n";
  std::string msg;
  EXPECT_EQ(errorLine([&] { parseSkeleton(xml); }, &msg), 10);
  EXPECT_NE(msg.find("two tracks"), std::string::npos);
}

TEST(OgreXmlReader, RejectsMissingWeightAndPartialScale) {
  const std::string mesh =
      "<mesh>\n<submeshes>\n<submesh material=\"m\" usesharedvertices=\"false\">\n<faces count=\"0\"/>\n"
      "<geometry vertexcount=\"1\">\n<vertexbuffer positions=\"true\">\n<vertex><position x=\"0\" y=\"0\" "
      "z=\"0\"/></vertex>\n"
      "</vertexbuffer>\n</geometry>\n<boneassignments>\n<vertexboneassignment vertexindex=\"0\" boneindex=\"0\"/>\n"
      "</boneassignments>\n</submesh>\n</submeshes>\n</mesh>\n";
  std::string msg;
  EXPECT_EQ(errorLine([&] { parseMesh(mesh); }, &msg), 11);
  EXPECT_NE(msg.find("weight"), std::string::npos);
  const std::string sk =
      "<skeleton>\n<bones>\n<bone id=\"0\" name=\"a\">\n<scale "
      "x=\"2\"/>\n</bone>\n</bones>\n<bonehierarchy/>\n</skeleton>\n";
  EXPECT_EQ(errorLine([&] { parseSkeleton(sk); }), 4);
}

TEST(OgreXmlReader, RejectsBadNumbersAndBadXml) {
  EXPECT_EQ(errorLine([] {
              parseSkeleton(
                  "<skeleton>\n<bones>\n<bone id=\"0\" name=\"a\">\n<position x=\"nan\" y=\"0\" "
                  "z=\"0\"/>\n</bone>\n</bones>\n<bonehierarchy/>\n</skeleton>\n");
            }),
            4);
  EXPECT_EQ(errorLine([] { parseSkeleton("<skeleton>\n<bones>\n</skeleton>\n"); }), 3);
  EXPECT_EQ(errorLine([] { parseSkeleton("<mesh/>"); }), 1);
}

TEST(XmlDocument, RefusesEntityDeclarations) {
  // billion laughs and external entities never get expanded
  const std::string bomb =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE lolz [\n<!ENTITY lol \"lol\">\n<!ENTITY lol2 "
      "\"&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;\">\n]>\n"
      "<skeleton>&lol2;</skeleton>\n";
  std::string msg;
  EXPECT_EQ(errorLine([&] { XmlDocument::parseMemory(bomb, "bomb.xml"); }, &msg), 2);
  EXPECT_NE(msg.find("entit"), std::string::npos) << msg;
  const std::string xxe =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE x [<!ENTITY e SYSTEM \"file:///etc/passwd\">]>\n<x>&e;</x>\n";
  EXPECT_EQ(errorLine([&] { XmlDocument::parseMemory(xxe, "xxe.xml"); }, &msg), 2);
}

TEST(XmlDocument, ColumnsOfElements) {
  const XmlDocument d = XmlDocument::parseMemory("<a>\n  <b/><c/>\n    <b x='1'/>\n</a>\n", "c.xml");
  const xmlNode* b1 = child(d.root(), "b");
  EXPECT_EQ(lineOf(b1), 2);
  EXPECT_EQ(d.columnOf(b1), 3);
  const xmlNode* c = child(d.root(), "c");
  EXPECT_EQ(d.columnOf(c), 7);
}
