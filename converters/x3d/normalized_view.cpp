// Builds the normalised H-Anim document (normalized_view.h) with libxml2's tree API.
#include "converters/x3d/normalized_view.h"

#include "core/hanim_tables.h"
#include "core/xml_document.h"

#include <libxml/xmlsave.h>

#include <algorithm>
#include <set>

namespace hanim::x3d {

namespace {

const xmlChar* x(const char* s) { return reinterpret_cast<const xmlChar*>(s); }

/// A field's text as written (SFString values are sometimes quoted in the XML encoding: "l_hip").
std::string fieldText(const Node& n, const char* name, bool* present = nullptr) {
  const Field* f = n.field(name);
  if (present) *present = f && !f->fromDefault;
  if (!f) return {};
  std::string v = f->value;
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
  return v;
}

}  // namespace

NormalizedView::NormalizedView(const Scene& scene, const std::vector<Humanoid>& humanoids,
                               const std::vector<std::vector<X3dClip>>& clips)
    : doc_(xmlNewDoc(x("1.0"))), source_(scene.file()) {
  xmlNode* root = xmlNewDocNode(doc_.get(), nullptr, x("X3D"), nullptr);
  xmlDocSetRootElement(doc_.get(), root);
  ns_ = xmlNewNs(root, x(kHanimNamespace), x("h"));
  if (!scene.profile.empty()) setAttribute(root, "profile", scene.profile);
  setAttribute(root, "version", scene.version.empty() ? "4.0" : scene.version);
  xmlNode* head = addElement(root, "head");
  xmlNode* meta = addElement(head, "meta");
  setAttribute(meta, "name", "source");
  setAttribute(meta, "content", scene.file());
  xmlNode* sceneElement = addElement(root, "Scene");
  for (size_t i = 0; i < humanoids.size(); ++i)
    addHumanoid(sceneElement, humanoids[i], i, i < clips.size() ? clips[i].size() : 0);

  // Motions sit in their humanoid (X3D's `motions` field); TimeSensors at scene level, in
  // document order. Each carries the clips it gives each humanoid.
  std::map<const Node*, std::vector<std::pair<size_t, size_t>>> clipsOf;  // node -> (humanoid, clip)
  for (size_t h = 0; h < clips.size(); ++h)
    for (size_t c = 0; c < clips[h].size(); ++c) clipsOf[clips[h][c].node].push_back({h, c});
  std::set<const Node*> placedMotions;
  for (size_t h = 0; h < humanoids.size(); ++h)
    for (const Node* m : humanoids[h].motions) {
      if (!placedMotions.insert(m).second) continue;
      xmlNode* e = addElement(humanoids_[h], "HAnimMotion", m);
      setAttribute(e, "containerField", "motions");
      for (const char* f : {"name", "enabled", "loop", "frameDuration"}) {
        bool present = false;
        const std::string v = fieldText(*m, f, &present);
        if (present) setAttribute(e, f, v);
      }
      for (auto [hi, ci] : clipsOf[m]) addClip(e, clips[hi][ci], hi, ci);
    }
  for (const Node* n : scene.allNodes()) {
    if (n->use) continue;
    const bool motion = n->type == "HAnimMotion" || n->type == "Motion";
    if (n->type != "TimeSensor" && !(motion && !placedMotions.count(n))) continue;
    xmlNode* e = addElement(sceneElement, motion ? "HAnimMotion" : "TimeSensor", n);
    static const std::vector<const char*> motionFields{"name", "enabled", "loop", "frameDuration"},
        sensorFields{"cycleInterval", "loop", "enabled"};
    const std::vector<const char*>& fields = motion ? motionFields : sensorFields;
    for (const char* f : fields) {
      bool present = false;
      const std::string v = fieldText(*n, f, &present);
      if (present) setAttribute(e, f, v);
    }
    for (auto [hi, ci] : clipsOf[n]) addClip(e, clips[hi][ci], hi, ci);
  }
}

NormalizedView::NormalizedView(NormalizedView&&) noexcept = default;
NormalizedView& NormalizedView::operator=(NormalizedView&&) noexcept = default;
NormalizedView::~NormalizedView() = default;

size_t NormalizedView::refOf(const Node* node) {
  auto [it, added] = refs_.emplace(node, nodes_.size());
  if (added) nodes_.push_back(node);
  return it->second;
}

const std::vector<xmlNode*>& NormalizedView::elementsOf(const Node* node) const {
  static const std::vector<xmlNode*> none;
  auto it = elements_.find(node);
  return it == elements_.end() ? none : it->second;
}

xmlNode* NormalizedView::addElement(xmlNode* parent, const char* name, const Node* node, bool hanimNamespace) {
  // xmlNewChild would give a child without namespace its parent's namespace
  xmlNode* e = xmlAddChild(parent, xmlNewDocNode(doc_.get(), hanimNamespace ? ns_ : nullptr, x(name), nullptr));
  if (node) {
    if (!node->def.empty()) setAttribute(e, "DEF", node->def);
    setAttribute(e, "ref", std::to_string(refOf(node)), true);
    elements_[node].push_back(e);
  }
  return e;
}

void NormalizedView::setAttribute(xmlNode* element, const char* name, const std::string& value, bool hanimNamespace) {
  if (hanimNamespace)
    xmlSetNsProp(element, ns_, x(name), x(value.c_str()));
  else
    xmlSetProp(element, x(name), x(value.c_str()));
}

void NormalizedView::addHumanoid(xmlNode* scene, const Humanoid& h, size_t index, size_t clipCount) {
  xmlNode* e = addElement(scene, "HAnimHumanoid", h.node);
  humanoids_.push_back(e);
  for (const char* f : {"name", "version", "loa", "skeletalConfiguration"}) {
    bool present = false;
    const std::string v = fieldText(*h.node, f, &present);
    if (present) setAttribute(e, f, v);
  }
  setAttribute(e, "index", std::to_string(index), true);
  setAttribute(e, "skinned", h.skinned() ? "true" : "false", true);
  if (h.skinned()) {
    // The converter's clip of the default pose, after the humanoid's X3D clips.
    xmlNode* c = addElement(e, "clip", nullptr, true);
    setAttribute(c, "humanoid", std::to_string(index));
    setAttribute(c, "index", std::to_string(clipCount));
    setAttribute(c, "length", "1");
    setAttribute(c, "pose", "default");
  }
  for (size_t j = 0; j < h.joints.size(); ++j)
    if (h.joints[j].parent < 0) addJoint(e, h, j);
  for (const HumanoidSite& s : h.sites)
    if (s.joint < 0) {
      xmlNode* site = addElement(e, "HAnimSite", s.node);
      setAttribute(site, "containerField", "skeleton");
      if (!s.name.empty()) setAttribute(site, "name", s.name);
    }
}

void NormalizedView::addJoint(xmlNode* parent, const Humanoid& h, size_t joint) {
  const HumanoidJoint& j = h.joints[joint];
  xmlNode* e = addElement(parent, "HAnimJoint", j.node);
  if (j.parent < 0) setAttribute(e, "containerField", "skeleton");
  bool named = false;
  fieldText(*j.node, "name", &named);
  if (named) setAttribute(e, "name", j.name);
  setAttribute(e, "index", std::to_string(joint), true);
  if (!j.via.empty()) {
    std::string via;
    for (const Node* n : j.via) via += (via.empty() ? "" : " ") + std::to_string(refOf(n));
    setAttribute(e, "via", via, true);
  }
  if (const std::optional<std::string> standard = standardJointName(j.name)) {
    setAttribute(e, "standard", *standard, true);
    setAttribute(e, "loa", std::to_string(jointLoa(*standard)), true);
  }
  // Children in the order the file writes them: joints of this humanoid whose parent is this one,
  // its segments and its sites.
  std::map<const Node*, size_t> childJoint, site;
  for (size_t k = joint + 1; k < h.joints.size(); ++k)
    if (h.joints[k].parent == int(joint)) childJoint.emplace(h.joints[k].node, k);
  for (size_t s = 0; s < h.sites.size(); ++s)
    if (h.sites[s].joint == int(joint)) site.emplace(h.sites[s].node, s);
  const std::set<const Node*> segments(j.segments.begin(), j.segments.end());
  std::set<const Node*> done;
  for (const Node* c : j.node->childrenIn("children")) {
    if (!done.insert(c).second) continue;
    if (auto k = childJoint.find(c); k != childJoint.end()) {
      addJoint(e, h, k->second);
      childJoint.erase(k);
    } else if (segments.count(c)) {
      xmlNode* seg = addElement(e, "HAnimSegment", c);
      bool present = false;
      const std::string name = fieldText(*c, "name", &present);
      if (present) setAttribute(seg, "name", name);
    } else if (auto s = site.find(c); s != site.end()) {
      xmlNode* st = addElement(e, "HAnimSite", c);
      if (!h.sites[s->second].name.empty()) setAttribute(st, "name", h.sites[s->second].name);
    }
  }
  // Joints found below a segment or grouping node of this joint: they are its children in the
  // skeleton (HumanoidJoint::via), listed after the others in joint order.
  std::vector<size_t> nested;
  for (const auto& [node, k] : childJoint) nested.push_back(k);
  std::sort(nested.begin(), nested.end());
  for (size_t k : nested) addJoint(e, h, k);
}

void NormalizedView::addClip(xmlNode* parent, const X3dClip& clip, size_t humanoid, size_t index) {
  xmlNode* e = addElement(parent, "clip", nullptr, true);
  setAttribute(e, "humanoid", std::to_string(humanoid));
  setAttribute(e, "index", std::to_string(index));
  setAttribute(e, "length", formatFloat(float(clip.length)));
  setAttribute(e, "source", clip.source);
  for (const FieldTrack& t : clip.tracks) {
    xmlNode* d = addElement(e, "drives", nullptr, true);
    setAttribute(d, "joint", std::to_string(t.joint));
    std::string fields;
    if (!t.rotationTimes.empty()) fields += "rotation";
    if (!t.translationTimes.empty()) fields += std::string(fields.empty() ? "" : " ") + "translation";
    if (!t.scaleTimes.empty()) fields += std::string(fields.empty() ? "" : " ") + "scale";
    setAttribute(d, "fields", fields);
  }
}

std::string NormalizedView::text() const {
  xmlChar* buf = nullptr;
  int size = 0;
  xmlDocDumpFormatMemoryEnc(doc_.get(), &buf, &size, "UTF-8", 1);
  std::string out(reinterpret_cast<const char*>(buf), size_t(size));
  xmlFree(buf);
  return out;
}

}  // namespace hanim::x3d
