// OGRE .skeleton.xml: bone names and parents against the H-Anim tables, bind rotations and scales
// identity (R3.3, the converter's BASIC bind pose), the bind pose's model-space positions through
// the same pose checks as X3D centres, and animations that translate bones other than the root
// (R3.7).
#include "converters/validator/figure.h"

#include "core/hanim_tables.h"
#include "core/ogre_xml.h"
#include "core/xml_document.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

namespace hanim::validate {

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

/// Places of <bone> (by name) and <track> (by animation and bone) elements.
struct OgrePlaces {
  std::map<std::string, Where> bones;
  std::map<std::pair<std::string, std::string>, Where> tracks;
  Where root;
};

OgrePlaces placesOf(const XmlDocument& doc) {
  OgrePlaces p;
  const xmlNode* root = doc.root();
  p.root = Where{lineOf(root), doc.columnOf(root)};
  auto elements = [](const xmlNode* parent, const char* name) {
    std::vector<const xmlNode*> r;
    if (!parent) return r;
    for (const xmlNode* c = parent->children; c; c = c->next)
      if (c->type == XML_ELEMENT_NODE && nodeName(c) == name) r.push_back(c);
    return r;
  };
  for (const xmlNode* b : elements(child(root, "bones"), "bone"))
    p.bones.emplace(attribute(b, "name").value_or(""), Where{lineOf(b), doc.columnOf(b)});
  for (const xmlNode* a : elements(child(root, "animations"), "animation")) {
    const std::string an = attribute(a, "name").value_or("");
    for (const xmlNode* t : elements(child(a, "tracks"), "track"))
      p.tracks.emplace(std::make_pair(an, attribute(t, "bone").value_or("")), Where{lineOf(t), doc.columnOf(t)});
  }
  return p;
}

std::string baseName(const std::string& path) {
  std::string b = path.substr(path.find_last_of('/') + 1);
  for (const char* ext : {".skeleton.xml", ".xml"})
    if (b.size() > std::strlen(ext) && b.compare(b.size() - std::strlen(ext), std::string::npos, ext) == 0)
      return b.substr(0, b.size() - std::strlen(ext));
  return b;
}

/// x3d2ogre's two renames (xslt/skeleton.xsl), read back as the defects they stand for, so a
/// skeleton reports what its X3D source reports: `unnamed_DEF` / `unnamed_N` is a joint without a
/// name (DEF kept for the suggestion), `NAME_N` (N >= 2) beside a bone NAME is a second joint of
/// that name.
void readConverterMarkers(const Skeleton& sk, const std::string& bone, FigureJoint& j) {
  if (bone.rfind("unnamed_", 0) == 0) {
    j.placeholder = bone;
    j.name.clear();
    j.standard.clear();
    const std::string rest = bone.substr(8);
    if (!rest.empty() && rest.find_first_not_of("0123456789") != std::string::npos) j.def = rest;
    return;
  }
  if (!j.standard.empty()) return;
  const size_t u = bone.rfind('_');
  if (u == std::string::npos || u + 1 >= bone.size() ||
      bone.find_first_not_of("0123456789", u + 1) != std::string::npos)
    return;
  const std::string base = bone.substr(0, u);
  if (std::stoul(bone.substr(u + 1, 9)) < 2 || sk.find(base) < 0) return;
  if (auto std = standardJointName(base)) {
    j.standard = *std;
    j.placeholder = bone;
  }
}

}  // namespace

FileReport validateSkeletonDocument(const XmlDocument& doc, const std::string& file, const Options& options) {
  FileReport fr;
  fr.file = file;
  fr.humanoids.emplace_back();
  HumanoidReport& report = fr.humanoids.back();
  report.file = file;
  report.humanoid = baseName(file);
  SkeletonFile sk;
  try {
    sk = readSkeletonXml(doc);
  } catch (const InputError& e) {
    report.diagnostics.items.push_back(e.diagnostic);
    return fr;
  } catch (const std::exception& e) {
    report.diagnostics.add(Severity::Error, file, 0, 0, e.what(), "input.invalid");
    return fr;
  }
  const OgrePlaces places = placesOf(doc);
  Figure fig;
  fig.ogre = true;
  fig.report = &report;
  fig.where = places.root;
  const std::vector<Transform> model = sk.skeleton.bindModel();
  for (size_t i = 0; i < sk.skeleton.bones.size(); ++i) {
    const Bone& b = sk.skeleton.bones[i];
    FigureJoint j;
    j.name = b.name;
    j.standard = standardJointName(b.name).value_or("");
    readConverterMarkers(sk.skeleton, b.name, j);
    j.parent = b.parent;
    auto w = places.bones.find(b.name);
    if (w != places.bones.end()) j.where = w->second;
    j.position = glm::dvec3(model[i].translation);
    // A bone exactly at the origin stands for a joint without a center (what x3d2ogre makes of
    // one): left out of the figure's measures and reported, as the X3D validator does.
    j.hasCenter = j.standard == "humanoid_root" || b.parent < 0 || j.position != glm::dvec3(0.0);
    const double cw = std::min(1.0, std::abs(static_cast<double>(b.bind.rotation.w)));
    j.restAngle = 2.0 * std::acos(cw);
    j.checkTranslation = false;
    j.restScale = glm::dvec3(b.bind.scale);
    fig.joints.push_back(j);
  }
  report.joints = static_cast<int>(fig.joints.size());
  checkJointNames(fig);
  checkHierarchy(fig);
  checkLoa(fig, std::nullopt, options.loa);
  checkPose(fig);
  for (const Clip& c : sk.clips) {
    for (const Track& t : c.tracks) {
      const int bi = sk.skeleton.find(t.bone);
      if (bi < 0 || fig.joints[bi].standard == "humanoid_root") continue;
      const glm::vec3 bind = sk.skeleton.bones[bi].bind.translation;
      double most = 0;
      for (const Key& k : t.keys) most = std::max(most, static_cast<double>(glm::length(k.pose.translation - bind)));
      // float keys written as deltas and read back: anything above float noise is a translation.
      if (most > 1e-5 * std::max(1.0, static_cast<double>(glm::length(bind)))) {
        Where w = fig.joints[bi].where;
        auto tw = places.tracks.find({c.name, t.bone});
        if (tw != places.tracks.end()) w = tw->second;
        fig.emit("anim.translation", w,
                 "animation '" + c.name + "' translates bone '" + t.bone + "' by up to " + num(most) +
                     "; clips should only rotate joints and translate humanoid_root (R3.7), or they do not transfer to "
                     "other proportions",
                 t.bone);
      }
    }
  }
  report.completeLoa = completeLoa(fig);
  return fr;
}

}  // namespace hanim::validate
