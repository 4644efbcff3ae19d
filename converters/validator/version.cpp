// version / loa / component consistency, as the X3D Schematron checks it (hanim.md §7) without its
// known defects: the HAnim 1.x rules there test `humanoid_root` where 1.x files say HumanoidRoot
// (our alias table accepts both), and its commented-out version warnings stay out.
#include "converters/validator/x3d_humanoid.h"
#include "converters/x3d/scene.h"

#include <cstdlib>

namespace hanim::validate {

namespace {
int x3dMajor(const x3d::Scene& s) { return s.version.empty() ? 0 : std::atoi(s.version.c_str()); }
bool isProtoNode(const x3d::Node* n) { return n->type != "HAnimHumanoid"; }
}  // namespace

void checkVersion(const x3d::Scene& scene, const x3d::Node* h, const HumanoidReport& report, const Figure& f) {
  const int major = x3dMajor(scene);
  const bool proto = isProtoNode(h);
  if (report.version) {
    const std::string& v = *report.version;
    const bool ok = v == "2.0" || v == "1.0" || (proto && (v == "1.1" || v == "200x"));
    if (!ok)
      f.emit("version.value", f.where,
             "HAnimHumanoid version '" + v + "' is not '2.0' (X3D 4) or '1.0' (X3D 3); write version='" +
                 (major >= 4 ? "2.0" : "1.0") + "'",
             h->def, major >= 4 ? "2.0" : "1.0");
    if (!proto && v == "2.0" && major == 3)
      f.emit("version.x3d", f.where,
             "an H-Anim 2.0 humanoid in an X3D " + scene.version +
                 " file; H-Anim 2.0 nodes are X3D 4.0 (write <X3D version='4.0'>)",
             h->def);
  }
  const std::string effective = report.version ? *report.version : (major >= 4 ? "2.0" : "");
  if (report.declaredLoa && !effective.empty() && effective != "2.0")
    f.emit("version.loa", f.where, "loa is an H-Anim 2.0 field but the humanoid's version is '" + effective + "'",
           h->def);
}

void checkFileVersion(const x3d::Scene& scene, const Figure& f) {
  const int major = x3dMajor(scene);
  bool hasComponent = false;
  for (const auto& [name, level] : scene.components) {
    if (name != "HAnim" && name != "H-Anim") continue;
    hasComponent = true;
    if (major >= 4 && name == "H-Anim")
      f.emit("component.name", f.where, "X3D 4 names the component 'HAnim'; write <component name='HAnim' level='1'/>",
             {}, "HAnim");
    if (major == 3 && name == "HAnim")
      f.emit("component.name", f.where,
             "X3D 3 names the component 'H-Anim'; write <component name='H-Anim' level='1'/>", {}, "H-Anim");
  }
  bool hanimNodes = false;
  for (const x3d::Node* n : scene.allNodes()) {
    if (n->fromProto) continue;
    if (n->type.rfind("HAnim", 0) == 0) hanimNodes = true;
    if (n->type == "HAnimMotion" && major > 0 && major < 4)
      f.emit("version.motion", Where{n->place.line, n->place.column},
             "HAnimMotion is an X3D 4.0 node but the file is X3D " + scene.version + "; write <X3D version='4.0'>",
             n->def);
  }
  if (hanimNodes && !hasComponent && scene.profile != "Full")
    f.emit("component.missing", f.where,
           "HAnim nodes need profile='Full' or <component name='" + std::string(major >= 4 ? "HAnim" : "H-Anim") +
               "' level='1'/> in the head (profile is '" + scene.profile + "')",
           {});
}

}  // namespace hanim::validate
