// The fixer edits attribute values in the original text (located through libxml2's element
// lines; in a ClassicVRML/VRML97 file, the value tokens the reader marked), so comments,
// formatting, quoting and attribute order survive, and the file keeps its encoding. Only nodes of the main
// file's own scope are edited (not Inline'd files, not ProtoBody contents).
#include "converters/validator/fix.h"

#include "converters/validator/figure.h"
#include "converters/validator/places.h"
#include "converters/validator/x3d_humanoid.h"
#include "converters/x3d/scene.h"

#include "core/hanim_tables.h"

#include <algorithm>
#include <map>
#include <set>

namespace hanim::validate {

namespace {

using x3d::Node;

struct Span {
  size_t begin = 0, end = 0;  ///< the attribute value (without quotes) in the text
  bool found = false;
};

class TextEditor {
 public:
  explicit TextEditor(const XmlDocument& doc) : doc_(doc), locator_(doc), text_(doc.text()) {}

  /// The value span of attribute `attr` in the start tag of `e`; for a document read from VRML, the
  /// value's token as the reader marked it (a name, a DEF or USE name, a string's inside).
  Span attributeSpan(const xmlNode* e, const std::string& attr) const {
    Span s;
    if (doc_.adopted()) {
      const xmlAttr* a = xmlHasProp(e, reinterpret_cast<const xmlChar*>(attr.c_str()));
      const SourceMark* m = a ? doc_.mark(a) : nullptr;
      if (m && m->exact) s = Span{m->offset, m->offset + m->length, true};
      return s;
    }
    const size_t tag = startTag(e);
    if (tag == std::string::npos) return s;
    size_t p = tag + 1 + std::string(reinterpret_cast<const char*>(e->name)).size();
    while (p < text_.size()) {
      while (p < text_.size() && isSpace(text_[p])) ++p;
      if (p >= text_.size() || text_[p] == '>' || text_[p] == '/') return s;
      const size_t nameBegin = p;
      while (p < text_.size() && text_[p] != '=' && !isSpace(text_[p]) && text_[p] != '>') ++p;
      const std::string name = text_.substr(nameBegin, p - nameBegin);
      while (p < text_.size() && isSpace(text_[p])) ++p;
      if (p >= text_.size() || text_[p] != '=') return s;
      ++p;
      while (p < text_.size() && isSpace(text_[p])) ++p;
      if (p >= text_.size() || (text_[p] != '\'' && text_[p] != '"')) return s;
      const char q = text_[p++];
      const size_t vBegin = p;
      while (p < text_.size() && text_[p] != q) ++p;
      if (p >= text_.size()) return s;
      if (name == attr) return Span{vBegin, p, true};
      ++p;
    }
    return s;
  }

  /// Replaces the value of `attr` on `e` when it currently reads `expected`.
  bool replace(const xmlNode* e, const std::string& attr, const std::string& expected, const std::string& value) {
    const Span s = attributeSpan(e, attr);
    if (!s.found || text_.compare(s.begin, s.end - s.begin, expected) != 0) return false;
    if (!edited_.insert(s.begin).second) return true;
    edits_.push_back({s.begin, s.end - s.begin, value});
    return true;
  }

  std::string result() const {
    std::vector<Edit> e = edits_;
    std::sort(e.begin(), e.end(), [](const Edit& a, const Edit& b) { return a.offset > b.offset; });
    std::string out = text_;
    for (const Edit& x : e) out.replace(x.offset, x.length, x.value);
    return out;
  }

 private:
  struct Edit {
    size_t offset, length;
    std::string value;
  };
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  size_t startTag(const xmlNode* e) const { return locator_.startTag(e); }

  const XmlDocument& doc_;
  SourceLocator locator_;
  const std::string& text_;
  std::vector<Edit> edits_;
  std::set<size_t> edited_;
};

bool isJointNode(const Node* n) { return n->type == "HAnimJoint" || n->type == "Joint"; }

void collectJoints(const Node* n, std::vector<const Node*>& out, std::set<const Node*>& seen) {
  for (const Node* c : n->children) {
    if (c->use || c->containerField == x3d::kProtoBodyField) continue;
    if (isJointNode(c) && seen.insert(c).second) out.push_back(c);
    collectJoints(c, out, seen);
  }
}

void collectSegments(const Node* n, std::vector<const Node*>& out, std::set<const Node*>& seen) {
  for (const Node* c : n->children) {
    if (c->use || c->containerField == x3d::kProtoBodyField) continue;
    if ((c->type == "HAnimSegment" || c->type == "Segment") && seen.insert(c).second) out.push_back(c);
    collectSegments(c, out, seen);
  }
}

std::string nameOf(const Node* n) {
  const x3d::Field* f = n->field("name");
  return f ? f->value : std::string();
}

/// Elements of the main document outside ProtoDeclare bodies, in document order.
void mainElements(const xmlNode* n, std::vector<const xmlNode*>& out) {
  for (const xmlNode* c = n->children; c; c = c->next) {
    if (c->type != XML_ELEMENT_NODE) continue;
    if (nodeName(c) == "ProtoDeclare") continue;
    out.push_back(c);
    mainElements(c, out);
  }
}

}  // namespace

FixResult fixScene(const x3d::Scene& scene) {
  FixResult r;
  TextEditor ed(scene.document);
  const std::string file = scene.file();
  std::vector<const xmlNode*> elements;
  if (scene.document.root()) mainElements(scene.document.root(), elements);
  std::set<std::string> defsInUse;
  for (const xmlNode* e : elements)
    if (auto d = attribute(e, "DEF")) defsInUse.insert(*d);

  auto note = [&](const char* id, const Node* n, const std::string& msg) {
    r.notes.add(rule(id).severity, file, n->place.line, n->place.column, msg, id).node = n->def;
  };
  auto editable = [&](const Node* n) { return n->scope == 0 && n->element && n->element->doc == scene.document.get(); };

  // Renames the node's name (attribute, or the ProtoInstance's fieldValue).
  auto rename = [&](const Node* n, const std::string& oldName, const std::string& newName) {
    if (!n->fromProto) return ed.replace(n->element, "name", oldName, newName);
    bool ok = false;
    for (const xmlNode* fv = n->element->children; fv; fv = fv->next)
      if (fv->type == XML_ELEMENT_NODE && nodeName(fv) == "fieldValue" && attribute(fv, "name").value_or("") == "name")
        ok = ed.replace(fv, "value", oldName, newName);
    return ok;
  };
  // Changes a DEF and every USE / ROUTE naming it.
  auto redefine = [&](const Node* n, const std::string& oldDef, const std::string& newDef) {
    if (newDef == oldDef) return;
    if (defsInUse.count(newDef)) {
      note("fix.skipped", n, "DEF '" + oldDef + "' not changed to '" + newDef + "': that DEF is already used");
      return;
    }
    if (!ed.replace(n->element, "DEF", oldDef, newDef)) {
      note("fix.skipped", n, "DEF '" + oldDef + "' could not be located in the text");
      return;
    }
    defsInUse.erase(oldDef);
    defsInUse.insert(newDef);
    int refs = 0;
    for (const xmlNode* e : elements)
      for (const char* attr : {"USE", "fromNode", "toNode"})
        if (attribute(e, attr).value_or("") == oldDef) refs += ed.replace(e, attr, oldDef, newDef);
    ++r.redefined;
    note("fix.applied", n,
         "DEF '" + oldDef + "' -> '" + newDef + "' (" + std::to_string(refs) + " USE/ROUTE reference" +
             (refs == 1 ? "" : "s") + " updated)");
  };
  auto endsWith = [](const std::string& s, const std::string& x) {
    return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
  };

  for (const Node* h : findHumanoids(scene)) {
    std::vector<const Node*> joints;
    std::set<const Node*> seen;
    collectJoints(h, joints, seen);
    std::set<std::string> names;
    for (const Node* j : joints) {
      names.insert(nameOf(j));
      if (auto s = standardJointName(nameOf(j))) names.insert(*s);
    }
    // Final names first (aliases resolved where free), then the common prefix over them.
    std::map<const Node*, std::string> finalName;
    for (const Node* j : joints) {
      const std::string n = nameOf(j);
      finalName[j] = n;
      // An alias, or a name with a DEF-style prefix, becomes its 2.0 name.
      std::optional<std::string> target;
      if (auto a = jointAlias(n))
        target = a->standard;
      else if (auto p = prefixedJointName(n))
        target = p->standard;
      if (!target) continue;
      bool taken = false;
      for (const Node* o : joints) taken |= o != j && nameOf(o) == *target;
      if (taken) {
        note("fix.skipped", j, "'" + n + "' not renamed to '" + *target + "': another joint already has that name");
        continue;
      }
      if (!editable(j)) {
        note("fix.skipped", j, "'" + n + "' not renamed: the joint is not written in this file's own scope");
        continue;
      }
      finalName[j] = *target;
    }
    Figure fig;  // only for the shared prefix rule
    for (const Node* j : joints) {
      FigureJoint fj;
      fj.name = nameOf(j);
      fj.def = j->def;
      fig.joints.push_back(fj);
    }
    std::string prefix = commonDefPrefix(fig);
    if (prefix.empty()) prefix = "hanim_";

    for (const Node* j : joints) {
      if (!editable(j)) continue;
      const std::string oldName = nameOf(j), newName = finalName[j];
      // The name.
      if (newName != oldName) {
        if (!rename(j, oldName, newName)) {
          note("fix.skipped", j, "'" + oldName + "' not renamed: its name attribute could not be located in the text");
          continue;
        }
        ++r.renamed;
        note("fix.applied", j, "renamed joint '" + oldName + "' to '" + newName + "'");
      }
      // The DEF: common prefix + the final name, when the DEF already was some prefix + the old name.
      if (!j->def.empty() && endsWith(j->def, oldName)) redefine(j, j->def, prefix + newName);
    }

    // Segments with 1.x names (hanim.md §2.4): renamed like the joints, keeping their own DEF prefix.
    std::vector<const Node*> segments;
    collectSegments(h, segments, seen);
    std::set<std::string> segmentNames;
    for (const Node* g : segments) segmentNames.insert(nameOf(g));
    for (const Node* g : segments) {
      const std::string oldName = nameOf(g);
      const std::string newName = segmentAlias(oldName);
      if (newName.empty() || !editable(g)) continue;
      if (segmentNames.count(newName)) {
        note("fix.skipped", g,
             "segment '" + oldName + "' not renamed to '" + newName + "': another segment has that name");
        continue;
      }
      if (!rename(g, oldName, newName)) continue;
      segmentNames.insert(newName);
      ++r.renamed;
      note("fix.applied", g, "renamed segment '" + oldName + "' to '" + newName + "'");
      if (!g->def.empty() && endsWith(g->def, oldName))
        redefine(g, g->def, g->def.substr(0, g->def.size() - oldName.size()) + newName);
    }
  }
  r.text = ed.result();
  return r;
}

}  // namespace hanim::validate
