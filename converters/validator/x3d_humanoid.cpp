// X3D humanoids: builds the Figure of every HAnimHumanoid (and H-Anim 1.1 Humanoid proto) of a
// scene read by the shared reader (x3d_scene.h), checks the structure while walking it (joints in
// segments, USEs in the skeleton, foreign children), the joints list, skin, ROUTEs into
// translations, and hands the figure to the name/hierarchy/LOA/pose checks.
#include "converters/validator/x3d_humanoid.h"
#include "converters/validator/places.h"
#include "converters/x3d/scene.h"
#include "converters/x3d/skin_check.h"

#include "core/hanim_tables.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <map>
#include <set>

namespace hanim::validate {

namespace {

using x3d::Field;
using x3d::Node;

bool isType(const Node* n, const char* x3dName, const char* protoName) {
  return n->type == x3dName || n->type == protoName;
}
bool isHumanoid(const Node* n) { return isType(n, "HAnimHumanoid", "Humanoid"); }
bool isJoint(const Node* n) { return isType(n, "HAnimJoint", "Joint"); }
bool isSegment(const Node* n) { return isType(n, "HAnimSegment", "Segment"); }
bool isSite(const Node* n) { return isType(n, "HAnimSite", "Site"); }
bool isDisplacer(const Node* n) { return isType(n, "HAnimDisplacer", "Displacer"); }

/// The node's start tag ('<'), corrected for tags over several lines; the reader's place otherwise.
thread_local const SourceLocator* gLocator = nullptr;
Where whereOf(const Node* n) {
  if (gLocator && n->element && n->place.column == 0) {
    const auto [line, column] = gLocator->lineColumn(n->element);
    if (line > 0) return Where{line, column};
  }
  return Where{n->place.line, n->place.column};
}

/// Written fields only: a ProtoDeclare default does not count as written.
const Field* written(const Node* n, const char* name) {
  const Field* f = n->field(name);
  return f && !f->fromDefault ? f : nullptr;
}

std::string stringField(const Node* n, const char* name) {
  const Field* f = n->field(name);
  if (!f) return {};
  std::string v = f->value;
  // ProtoInstance SFString fieldValues are sometimes quoted ("l_hip").
  if (n->fromProto && v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
  return v;
}

/// X3D Transform matrix T * C * R * SR * S * SR^-1 * C^-1 (hanim.md §4.1) from a node's fields.
struct Trs {
  glm::dvec3 translation{0.0}, center{0.0}, scale{1.0};
  glm::dvec4 rotation{0, 0, 1, 0}, scaleOrientation{0, 0, 1, 0};
  glm::dmat4 matrix() const {
    auto rot = [](const glm::dvec4& r) {
      const glm::dvec3 axis(r.x, r.y, r.z);
      if (glm::length(axis) < 1e-12 || r.w == 0) return glm::dmat4(1.0);
      return glm::rotate(glm::dmat4(1.0), r.w, glm::normalize(axis));
    };
    const glm::dmat4 sr = rot(scaleOrientation);
    return glm::translate(glm::dmat4(1.0), translation) * glm::translate(glm::dmat4(1.0), center) * rot(rotation) * sr *
           glm::scale(glm::dmat4(1.0), scale) * glm::inverse(sr) * glm::translate(glm::dmat4(1.0), -center);
  }
};

double rotationAngle(const glm::dvec4& r) {
  if (glm::length(glm::dvec3(r.x, r.y, r.z)) < 1e-12) return 0.0;
  constexpr double twoPi = 6.283185307179586;
  const double a = std::fmod(std::abs(r.w), twoPi);
  return std::min(a, twoPi - a);
}

class Builder {
 public:
  Builder(const x3d::Scene& scene, HumanoidReport& report, Figure& fig) : scene_(scene), report_(report), fig_(fig) {}

  /// Reads a field with the reader's parser; a bad value becomes the reader's diagnostic.
  template <class T, class Parse>
  bool read(const Field* f, T& out, Parse parse) {
    if (!f) return false;
    try {
      out = parse(*f);
      return true;
    } catch (const InputError& e) {
      report_.diagnostics.items.push_back(e.diagnostic);
      return false;
    }
  }

  x3d::Place placeOf(Where w) const { return {report_.file, w.line, w.column}; }

  Trs trsOf(const Node* n) {
    Trs t;
    read(n->field("translation"), t.translation, x3d::parseSFVec3f);
    read(n->field("center"), t.center, x3d::parseSFVec3f);
    read(n->field("scale"), t.scale, x3d::parseSFVec3f);
    read(n->field("rotation"), t.rotation, x3d::parseSFRotation);
    read(n->field("scaleOrientation"), t.scaleOrientation, x3d::parseSFRotation);
    return t;
  }

  void build(const Node* h) {
    fig_.where = whereOf(h);
    protoHumanoid_ = h->fromProto;
    const Trs ht = trsOf(h);
    humanoidMatrix_ = ht.matrix();
    humanoidRotation_ = rotationAngle(ht.rotation);
    for (const Node* c : h->children) {
      if (c->containerField == x3d::kProtoBodyField) continue;
      const std::string& cf = c->containerField;
      const Node* r = c->resolved();
      if (cf == "skeleton" || cf == "humanoidBody") {
        if (isJoint(r))
          walkJoint(r, -1, humanoidMatrix_);
        else if (isSite(r))
          addSite(r, -1, humanoidMatrix_);
      } else if (cf == "joints") {
        listed_.push_back(c);
      } else if (cf == "segments" && isSegment(c) && !c->use) {
        fig_.emit("hierarchy.segment-parent", whereOf(c),
                  "segment '" + stringField(c, "name") +
                      "' is defined directly in the humanoid; define it inside its joint and USE it in 'segments'",
                  c->def);
      } else if (cf == "skinCoord" && !skin_.hasCoord) {
        std::vector<glm::dvec3> pts;
        skin_.hasCoord = true;
        skin_.coordPlace = placeOf(whereOf(c));
        skin_.coordNode = r->def;
        if (read(r->field("point"), pts, x3d::parseMFVec3f)) skin_.coordCount = pts.size();
      } else if (cf == "skin") {
        hasSkinShapes_ = true;
      }
    }
    skin_.humanoidPlace = placeOf(fig_.where);
    if (!skin_.hasCoord) skin_.coordPlace = skin_.humanoidPlace;
  }

  void walkJoint(const Node* n, int parent, const glm::dmat4& parentMatrix) {
    if (!visited_.insert(n).second) return;  // a cycle through USE; reported where the USE is
    FigureJoint j;
    j.name = stringField(n, "name");
    j.def = n->def;
    j.parent = parent;
    j.where = whereOf(n);
    j.standard = standardJointName(j.name).value_or("");
    const Trs t = trsOf(n);
    j.hasCenter = written(n, "center") != nullptr;
    j.center = t.center;
    j.restAngle = rotationAngle(t.rotation);
    j.restTranslation = t.translation;
    j.restScale = t.scale;
    const glm::dvec4 p = parentMatrix * glm::dvec4(t.center + t.translation, 1.0);
    j.position = glm::dvec3(p) / p.w;
    const int index = static_cast<int>(fig_.joints.size());
    fig_.joints.push_back(j);
    jointIndex_[n] = index;

    x3d::SkinJoint s{j.name, Figure::nodeOf(j), placeOf(j.where), {}, {}};
    const bool hasIndex = read(n->field("skinCoordIndex"), s.indices, x3d::parseMFInt32);
    const bool hasWeight = read(n->field("skinCoordWeight"), s.weights, x3d::parseMFFloat);
    if ((hasIndex && !s.indices.empty()) || (hasWeight && !s.weights.empty())) skin_.joints.push_back(s);

    const glm::dmat4 m = parentMatrix * t.matrix();
    walkChildren(n, index, m, false);
  }

  void walkChildren(const Node* n, int joint, const glm::dmat4& m, bool inSegment) {
    for (const Node* c : n->children) {
      if (c->containerField == x3d::kProtoBodyField || c->containerField == "metadata") continue;
      const Node* r = c->resolved();
      if (c->use && (isJoint(r) || isSegment(r))) {
        fig_.emit("hierarchy.use", whereOf(c),
                  "USE='" + r->def + "' puts " + (isJoint(r) ? "joint" : "segment") + " '" + stringField(r, "name") +
                      "' a second time into the skeleton; USE it only in the humanoid's joints/segments lists",
                  r->def);
        continue;
      }
      if (isJoint(r)) {
        if (inSegment)
          fig_.emit("hierarchy.joint-in-segment", whereOf(r),
                    "joint '" + stringField(r, "name") + "' is inside a segment of joint '" +
                        fig_.joints[size_t(joint)].name +
                        "'; joints go directly inside their parent joint (x3d2ogre takes it as a child of '" +
                        fig_.joints[size_t(joint)].name + "')",
                    r->def.empty() ? stringField(r, "name") : r->def);
        walkJoint(r, joint, m);
      } else if (isSegment(r)) {
        if (inSegment)
          fig_.emit("hierarchy.segment-in-segment", whereOf(r),
                    "segment '" + stringField(r, "name") + "' is inside another segment; put it inside its joint",
                    r->def.empty() ? stringField(r, "name") : r->def);
        FigureSegment s;
        s.name = stringField(r, "name");
        s.where = whereOf(r);
        s.node = r->def.empty() ? s.name : r->def;
        s.joint = joint;
        std::set<const Node*> stack;
        addBounds(r, m, s, stack);
        fig_.segments.push_back(s);
        walkChildren(r, joint, m, true);
      } else if (isSite(r)) {
        addSite(r, joint, m);
      } else if (isDisplacer(r) || inSegment) {
        // Segments hold their geometry (Shapes, Transforms); displacers are allowed anywhere.
      } else if (!isHumanoid(r)) {
        fig_.emit("hierarchy.child", whereOf(c),
                  "<" + r->type + "> directly inside joint '" + fig_.joints[joint].name +
                      "'; a joint holds only Joints, Segments, Sites and Displacers (put geometry in a Segment)",
                  r->def);
      }
    }
  }

  /// Grows `s`'s bounds by the points of the shapes below `n` (frame `m`): Coordinate points of a
  /// geometry's `coord`, the corners of Box, Sphere, Cylinder and Cone; through Transforms and
  /// grouping nodes, not into joints nor into sites (a site's children mark the feature point).
  void addBounds(const Node* n, const glm::dmat4& m, FigureSegment& s, std::set<const Node*>& stack) {
    n = n->resolved();
    if (isJoint(n) || isSite(n) || !stack.insert(n).second) return;
    const auto add = [&](const glm::dvec3& p) {
      const glm::dvec3 q = glm::dvec3(m * glm::dvec4(p, 1.0));
      s.lo = s.hasGeometry ? glm::min(s.lo, q) : q;
      s.hi = s.hasGeometry ? glm::max(s.hi, q) : q;
      s.hasGeometry = true;
    };
    const auto box = [&](const glm::dvec3& half) {
      for (int c = 0; c < 8; ++c) add({c & 1 ? half.x : -half.x, c & 2 ? half.y : -half.y, c & 4 ? half.z : -half.z});
    };
    if (n->type == "Shape") {
      for (const Node* g : n->childrenIn("geometry")) {
        glm::dvec3 v(0.0);
        double r = 1.0, h = 2.0;
        if (g->type == "Box") {
          v = glm::dvec3(2.0);
          read(g->field("size"), v, x3d::parseSFVec3f);
          box(v / 2.0);
        } else if (g->type == "Sphere") {
          read(g->field("radius"), r, x3d::parseSFFloat);
          box(glm::dvec3(r));
        } else if (g->type == "Cylinder" || g->type == "Cone") {
          read(g->field(g->type == "Cone" ? "bottomRadius" : "radius"), r, x3d::parseSFFloat);
          read(g->field("height"), h, x3d::parseSFFloat);
          box({r, h / 2, r});
        } else {
          for (const Node* c : g->childrenIn("coord")) {
            std::vector<glm::dvec3> pts;
            if (read(c->field("point"), pts, x3d::parseMFVec3f))
              for (const glm::dvec3& p : pts) add(p);
          }
        }
      }
    } else {
      const glm::dmat4 inner = n->type == "Transform" ? m * trsOf(n).matrix() : m;
      for (const Node* c : n->childrenIn("children")) addBounds(c, inner, s, stack);
    }
    stack.erase(n);
  }

  void addSite(const Node* n, int joint, const glm::dmat4& m) {
    FigureSite s;
    s.name = stringField(n, "name");
    s.where = whereOf(n);
    s.node = n->def.empty() ? s.name : n->def;
    s.joint = joint;
    const glm::dvec4 p = m * trsOf(n).matrix() * glm::dvec4(0, 0, 0, 1);
    s.position = glm::dvec3(p) / p.w;
    fig_.sites.push_back(s);
  }

  /// The humanoid's joints list against the skeleton.
  void checkJointsList() {
    std::set<int> listed;
    for (const Node* c : listed_) {
      const Node* r = c->resolved();
      auto it = jointIndex_.find(r);
      const std::string nm = stringField(r, "name");
      if (!isJoint(r) || it == jointIndex_.end()) {
        fig_.emit(
            "joints.unknown", whereOf(c),
            "the joints list names " +
                (isJoint(r) ? "joint '" + nm + "', which is not in this humanoid's skeleton" : "a <" + r->type + ">") +
                "; list only this humanoid's joints",
            r->def);
        continue;
      }
      if (!listed.insert(it->second).second)
        fig_.emit("joints.duplicate", whereOf(c), "joint '" + nm + "' is listed twice in the joints list; list it once",
                  r->def);
    }
    const bool skinned = !skin_.joints.empty() || hasSkinShapes_;
    if (listed_.empty()) {
      const std::string none = "none of its " + std::to_string(fig_.joints.size()) + " joints is listed";
      if (skinned)
        fig_.emit("joints.empty", fig_.where,
                  "the humanoid has a skin but no joints list (" + none +
                      "); some browsers (X_ITE) skin only the listed joints: USE every joint in 'joints'",
                  {});
      else if (!fig_.joints.empty() && !protoHumanoid_)  // an H-Anim 1.1 prototype may lack the field
        fig_.emit("joints.empty", fig_.where,
                  "the humanoid has no joints list (" + none +
                      "); tools find a humanoid's joints through it: USE every joint in 'joints'",
                  {});
      return;
    }
    for (size_t i = 0; i < fig_.joints.size(); ++i)
      if (!listed.count(static_cast<int>(i)))
        fig_.emit("joints.missing", fig_.joints[i].where,
                  "joint '" + fig_.joints[i].name + "' is not in the humanoid's joints list; " +
                      (fig_.joints[i].def.empty()
                           ? std::string("give it a DEF and USE it in 'joints'")
                           : "add <HAnimJoint USE='" + fig_.joints[i].def + "' containerField='joints'/>"),
                  Figure::nodeOf(fig_.joints[i]));
  }

  /// ROUTEs into the translation of a joint other than the root (R3.7).
  void checkRoutes() {
    for (const x3d::Route& r : scene_.routes) {
      if (!r.to) continue;
      auto it = jointIndex_.find(r.to->resolved());
      if (it == jointIndex_.end()) continue;
      const FigureJoint& j = fig_.joints[it->second];
      if (j.standard == "humanoid_root") continue;
      if (r.toField == "translation" || r.toField == "set_translation")
        fig_.emit("anim.translation", Where{r.place.line, r.place.column},
                  "a ROUTE animates the translation of joint '" + j.name +
                      "'; clips should only rotate joints (R3.7): translated clips do not transfer to figures of other "
                      "proportions",
                  Figure::nodeOf(j));
    }
  }

  double humanoidRotation_ = 0;
  x3d::SkinInput skin_;

 private:
  const x3d::Scene& scene_;
  HumanoidReport& report_;
  Figure& fig_;
  glm::dmat4 humanoidMatrix_{1.0};
  std::map<const Node*, int> jointIndex_;
  std::set<const Node*> visited_;
  std::vector<const Node*> listed_;
  bool hasSkinShapes_ = false;
  bool protoHumanoid_ = false;  ///< an expanded H-Anim 1.1 Humanoid ProtoInstance
};

}  // namespace

void validateHumanoid(const x3d::Scene& scene, const x3d::Node* h, bool oneHumanoid, const Options& options,
                      HumanoidReport& report) {
  Figure fig;
  fig.report = &report;
  const SourceLocator locator(scene.document);
  gLocator = &locator;
  struct Reset {
    ~Reset() { gLocator = nullptr; }
  } reset;
  report.humanoid = stringField(h, "name");
  if (const Field* v = written(h, "version")) report.version = v->value;
  if (const Field* l = written(h, "loa")) {
    int loa = -1;
    try {
      loa = x3d::parseSFInt32(*l);
      report.declaredLoa = loa;
    } catch (const InputError& e) {
      report.diagnostics.items.push_back(e.diagnostic);
    }
  }
  Builder b(scene, report, fig);
  b.build(h);
  report.joints = static_cast<int>(fig.joints.size());

  if (report.humanoid->empty())
    fig.emit("humanoid.name", fig.where,
             "the humanoid has no name; name it (it is the prefix of its joints in multi-humanoid files)", h->def);
  for (const Node* p = h->parent; p; p = p->parent)
    if (isHumanoid(p)) {
      fig.emit("humanoid.nested", fig.where, "a humanoid inside another humanoid; put them side by side in a Group",
               h->def);
      break;
    }
  if (b.humanoidRotation_ > 1e-5)
    fig.emit("pose.humanoid-rotation", fig.where,
             "the humanoid itself is rotated; the default pose faces +Z with +Y up (R3.1): keep HAnimHumanoid rotation "
             "0 0 1 0",
             h->def);
  if (report.declaredLoa && (*report.declaredLoa < -1 || *report.declaredLoa > 4))
    fig.emit("loa.value", fig.where, "loa='" + std::to_string(*report.declaredLoa) + "' is not -1 (none) or 0..4",
             h->def);

  checkVersion(scene, h, report, fig);
  checkJointNames(fig);
  checkDefs(fig, oneHumanoid);
  checkSegmentsAndSites(fig);
  checkHierarchy(fig);
  // loa is an H-Anim 2.0 field: a 1.x humanoid (1.1 protos, version 1.0) gets no "undeclared" note.
  const bool hanim1 = h->type != "HAnimHumanoid" || (report.version && *report.version == "1.0");
  if (!hanim1 || report.declaredLoa || options.loa) checkLoa(fig, report.declaredLoa, options.loa);
  checkPose(fig);
  x3d::checkSkin(b.skin_, x3d::SkinUse::Validate, report.diagnostics);
  b.checkJointsList();
  b.checkRoutes();
  report.completeLoa = completeLoa(fig);
}

std::vector<const x3d::Node*> findHumanoids(const x3d::Scene& scene) {
  std::vector<const x3d::Node*> r;
  std::set<const x3d::Node*> seen;
  for (const x3d::Node* n : scene.allNodes())
    if (!n->use && isHumanoid(n) && seen.insert(n).second) r.push_back(n);
  return r;
}

}  // namespace hanim::validate
