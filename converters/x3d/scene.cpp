// X3D scene loading from the XML encoding's tree (parsed, or built from ClassicVRML/VRML97 by
// vrml_reader.h): DEF/USE, ProtoDeclare/ProtoInstance expansion (fieldValue, IS/connect),
// ExternProtoDeclare to local files, Inline of local files, ROUTEs, typed fields.
#include "converters/x3d/scene.h"

#include "converters/x3d/scene_input.h"

#include <sys/stat.h>
#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>

namespace hanim::x3d {

// ---------------------------------------------------------------------------------------------
// Node accessors

const Field* Node::field(std::string_view name) const {
  for (const Field& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

std::vector<const Node*> Node::childrenIn(std::string_view cf) const {
  std::vector<const Node*> out;
  for (const Node* c : children)
    if (c->containerField == cf) out.push_back(c->resolved());
  return out;
}

Node* Scene::make() {
  arena_.push_back(std::make_unique<Node>());
  return arena_.back().get();
}

std::vector<const Node*> Scene::allNodes() const {
  std::vector<const Node*> out;
  if (!root) return out;
  std::vector<const Node*> stack{root};
  while (!stack.empty()) {
    const Node* n = stack.back();
    stack.pop_back();
    out.push_back(n);
    for (auto it = n->children.rbegin(); it != n->children.rend(); ++it) stack.push_back(*it);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Typed field parsing

namespace {

[[noreturn]] void badNumber(const Field& f, const std::string& why) {
  throw InputError(f.place.file, f.place.line, f.place.column, "field '" + f.name + "': " + why, "x3d.number");
}

/// Numbers separated by whitespace and/or commas (X3D allows commas between values).
std::vector<double> numbers(const Field& f) {
  std::vector<double> out;
  const char* p = f.value.data();
  const char* end = p + f.value.size();
  while (p < end) {
    while (p < end && (std::isspace(static_cast<unsigned char>(*p)) || *p == ',')) ++p;
    if (p >= end) break;
    const char* start = p;
    if (*p == '+') ++p;  // from_chars does not accept a leading '+'
    double v = 0;
    auto r = std::from_chars(p, end, v);
    if (r.ec == std::errc::result_out_of_range)
      badNumber(f, "number out of range near '" + inputExcerpt(std::string_view(start, size_t(end - start)), 20) + "'");
    if (r.ec != std::errc() || (r.ptr < end && !std::isspace(static_cast<unsigned char>(*r.ptr)) && *r.ptr != ','))
      badNumber(f, "not a number near '" + inputExcerpt(std::string_view(start, size_t(end - start)), 20) + "'");
    if (!std::isfinite(v)) badNumber(f, "NaN or infinite value");
    // Every output format (OGRE XML, glTF) holds 32-bit floats: a value beyond their range would
    // become infinite there (hostile-input table, docs/reliability.md).
    if (std::abs(v) > double(std::numeric_limits<float>::max()))
      badNumber(f, "number too large for a 32-bit float near '" +
                       inputExcerpt(std::string_view(start, size_t(end - start)), 20) + "' (|x| <= 3.4e38)");
    out.push_back(v);
    p = r.ptr;
  }
  return out;
}

std::vector<double> exactly(const Field& f, size_t n) {
  auto v = numbers(f);
  if (v.size() != n) badNumber(f, "expected " + std::to_string(n) + " numbers, found " + std::to_string(v.size()));
  return v;
}

std::vector<double> multipleOf(const Field& f, size_t n) {
  auto v = numbers(f);
  if (v.size() % n != 0)
    badNumber(f, "expected a multiple of " + std::to_string(n) + " numbers, found " + std::to_string(v.size()));
  return v;
}

}  // namespace

double parseSFFloat(const Field& f) { return exactly(f, 1)[0]; }

int parseSFInt32(const Field& f) {
  double v = exactly(f, 1)[0];
  if (v != std::floor(v) || v < -2147483648.0 || v > 2147483647.0) badNumber(f, "not a 32-bit integer");
  return int(v);
}

bool parseSFBool(const Field& f) {
  std::string s;
  for (char c : f.value)
    if (!std::isspace(static_cast<unsigned char>(c))) s += char(std::tolower(static_cast<unsigned char>(c)));
  if (s == "true") return true;
  if (s == "false") return false;
  throw InputError(f.place.file, f.place.line, f.place.column,
                   "field '" + f.name + "': expected true or false, found '" + inputExcerpt(f.value, 20) + "'",
                   "x3d.bool");
}

glm::dvec3 parseSFVec3f(const Field& f) {
  auto v = exactly(f, 3);
  return {v[0], v[1], v[2]};
}
glm::dvec2 parseSFVec2f(const Field& f) {
  auto v = exactly(f, 2);
  return {v[0], v[1]};
}
glm::dvec4 parseSFRotation(const Field& f) {
  auto v = exactly(f, 4);
  return {v[0], v[1], v[2], v[3]};
}
std::vector<double> parseMFFloat(const Field& f) { return numbers(f); }

std::vector<int32_t> parseMFInt32(const Field& f) {
  std::vector<int32_t> out;
  for (double v : numbers(f)) {
    if (v != std::floor(v) || v < -2147483648.0 || v > 2147483647.0) badNumber(f, "not a 32-bit integer");
    out.push_back(int32_t(v));
  }
  return out;
}

std::vector<glm::dvec3> parseMFVec3f(const Field& f) {
  auto v = multipleOf(f, 3);
  std::vector<glm::dvec3> out(v.size() / 3);
  for (size_t i = 0; i < out.size(); ++i) out[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
  return out;
}
std::vector<glm::dvec2> parseMFVec2f(const Field& f) {
  auto v = multipleOf(f, 2);
  std::vector<glm::dvec2> out(v.size() / 2);
  for (size_t i = 0; i < out.size(); ++i) out[i] = {v[2 * i], v[2 * i + 1]};
  return out;
}
std::vector<glm::dvec4> parseMFRotation(const Field& f) {
  auto v = multipleOf(f, 4);
  std::vector<glm::dvec4> out(v.size() / 4);
  for (size_t i = 0; i < out.size(); ++i) out[i] = {v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]};
  return out;
}
std::vector<glm::dvec4> parseMFColor(const Field& f, int components) {
  if (components != 3 && components != 4) throw std::invalid_argument("parseMFColor: components must be 3 or 4");
  auto v = multipleOf(f, size_t(components));
  std::vector<glm::dvec4> out(v.size() / size_t(components));
  for (size_t i = 0; i < out.size(); ++i) {
    const double* c = &v[i * size_t(components)];
    out[i] = {c[0], c[1], c[2], components == 4 ? c[3] : 1.0};
  }
  return out;
}

std::vector<std::string> parseMFString(const Field& f) {
  std::vector<std::string> out;
  const std::string& s = f.value;
  size_t i = 0;
  auto skipSpace = [&] {
    while (i < s.size() && (std::isspace(static_cast<unsigned char>(s[i])) || s[i] == ',')) ++i;
  };
  skipSpace();
  if (i < s.size() && s[i] != '"') {
    // A bare word (SFString-style value written into an MFString): one string, trimmed.
    std::string v = s.substr(i);
    while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back()))) v.pop_back();
    out.push_back(v);
    return out;
  }
  while (i < s.size()) {
    if (s[i] != '"')
      throw InputError(f.place.file, f.place.line, f.place.column,
                       "field '" + f.name + "': MFString values must be quoted", "x3d.string");
    ++i;
    std::string v;
    bool closed = false;
    while (i < s.size()) {
      if (s[i] == '\\' && i + 1 < s.size()) {
        v += s[i + 1];
        i += 2;
      } else if (s[i] == '"') {
        ++i;
        closed = true;
        break;
      } else {
        v += s[i++];
      }
    }
    if (!closed)
      throw InputError(f.place.file, f.place.line, f.place.column, "field '" + f.name + "': unterminated string",
                       "x3d.string");
    out.push_back(v);
    skipSpace();
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Loading

namespace {

/// The XML encoding's default containerField of a node type (X3D 19776-1 tables; only the types
/// this suite reads need to be exact, everything else defaults to "children").
std::string defaultContainerField(std::string_view type) {
  static const std::map<std::string_view, const char*> table = {
      {"Coordinate", "coord"},
      {"CoordinateDouble", "coord"},
      {"Normal", "normal"},
      {"TextureCoordinate", "texCoord"},
      {"MultiTextureCoordinate", "texCoord"},
      {"TextureCoordinateGenerator", "texCoord"},
      {"Color", "color"},
      {"ColorRGBA", "color"},
      {"Appearance", "appearance"},
      {"Material", "material"},
      {"PhysicalMaterial", "material"},
      {"UnlitMaterial", "material"},
      {"TwoSidedMaterial", "material"},
      {"ImageTexture", "texture"},
      {"PixelTexture", "texture"},
      {"MovieTexture", "texture"},
      {"MultiTexture", "texture"},
      {"TextureTransform", "textureTransform"},
      {"FontStyle", "fontStyle"},
      {"LineProperties", "lineProperties"},
      {"FillProperties", "fillProperties"},
      {"HAnimDisplacer", "displacers"},
      {"Displacer", "displacers"},
      {"HAnimMotion", "motions"},
      {"IndexedFaceSet", "geometry"},
      {"IndexedTriangleSet", "geometry"},
      {"TriangleSet", "geometry"},
      {"IndexedTriangleStripSet", "geometry"},
      {"TriangleStripSet", "geometry"},
      {"IndexedTriangleFanSet", "geometry"},
      {"TriangleFanSet", "geometry"},
      {"IndexedLineSet", "geometry"},
      {"LineSet", "geometry"},
      {"PointSet", "geometry"},
      {"Box", "geometry"},
      {"Sphere", "geometry"},
      {"Cylinder", "geometry"},
      {"Cone", "geometry"},
      {"Text", "geometry"},
      {"ElevationGrid", "geometry"},
      {"Extrusion", "geometry"},
      {"MetadataString", "metadata"},
      {"MetadataFloat", "metadata"},
      {"MetadataDouble", "metadata"},
      {"MetadataInteger", "metadata"},
      {"MetadataBoolean", "metadata"},
      {"MetadataSet", "metadata"},
      {"FogCoordinate", "fogCoord"},
      {"HAnimHumanoid", "children"},
  };
  auto it = table.find(type);
  return it == table.end() ? "children" : it->second;
}

}  // namespace

std::string dirOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? std::string("/") : path.substr(0, slash);
}

bool insideFolder(const std::string& path, const std::string& folder) {
  char a[PATH_MAX], b[PATH_MAX];
  if (!::realpath(path.c_str(), a) || !::realpath(folder.c_str(), b)) return false;
  const std::string file(a), dir(b);
  if (dir == "/") return true;
  return file.size() > dir.size() && file.compare(0, dir.size(), dir) == 0 && file[dir.size()] == '/';
}

namespace {

bool isRegularFile(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

/// A URL the loader may open: no scheme (or file:), relative to the including file's folder.
std::optional<std::string> localPath(const std::string& url, const std::string& baseDir) {
  std::string u = url;
  if (u.rfind("file://", 0) == 0)
    u = u.substr(7);
  else if (u.rfind("file:", 0) == 0)
    u = u.substr(5);
  else if (u.find("://") != std::string::npos || u.rfind("urn:", 0) == 0 || u.rfind("data:", 0) == 0)
    return std::nullopt;
  if (u.empty()) return std::nullopt;
  return u[0] == '/' ? u : baseDir + "/" + u;
}

struct InterfaceField {
  std::string name, type, accessType;
  std::optional<std::string> value;
  const xmlNode* element = nullptr;
};

struct ProtoDef {
  std::string name;
  const xmlNode* declare = nullptr;  ///< <ProtoDeclare> (nullptr for an unresolved extern)
  const XmlDocument* doc = nullptr;
  std::string file;
  std::vector<InterfaceField> fields;
  std::shared_ptr<std::map<std::string, ProtoDef>> visible;  ///< protos visible in the body
  // ExternProtoDeclare: resolved on first use.
  bool isExtern = false;
  bool externTried = false;
  std::vector<std::string> urls;
  Place place;
};

using ProtoMap = std::map<std::string, ProtoDef>;

struct Scope {
  int id = 0;
  std::string file;
  const XmlDocument* doc = nullptr;
  std::map<std::string, Node*>* defs = nullptr;
  std::shared_ptr<ProtoMap> protos;
  Node* instance = nullptr;                                      ///< the ProtoInstance whose body this is
  std::vector<std::pair<const xmlNode*, size_t>> pendingRoutes;  ///< resolved at the scope's end
  int depth = 0;                                                 ///< proto/Inline nesting
};

}  // namespace

class SceneLoader {
 public:
  SceneLoader(Scene& scene, const LoadOptions& options) : s_(scene), opt_(options) {}
  // A ProtoDef lives in a ProtoMap and points (`visible`) at the map its body sees, usually its
  // own: a shared_ptr cycle. Every map is made by newProtoMap() and emptied here, which breaks
  // the cycles (found by LeakSanitizer).
  ~SceneLoader() {
    for (const auto& m : protoMaps_) m->clear();
  }
  SceneLoader(const SceneLoader&) = delete;
  SceneLoader& operator=(const SceneLoader&) = delete;

  void loadMain(XmlDocument doc, const std::string& name) {
    confineTo_ = opt_.confineTo.empty() ? dirOf(name) : opt_.confineTo;
    s_.file_ = name;
    s_.document = std::move(doc);
    const xmlNode* x3d = s_.document.root();
    if (nodeName(x3d) != "X3D")
      throw InputError(name, lineOf(x3d), s_.document.columnOf(x3d),
                       "not an X3D file: the root element is <" + std::string(nodeName(x3d)) + ">, expected <X3D>",
                       "x3d");
    s_.version = attribute(x3d, "version").value_or("");
    s_.profile = attribute(x3d, "profile").value_or("");
    if (const xmlNode* head = child(x3d, "head"))
      for (const xmlNode* c = head->children; c; c = c->next)
        if (c->type == XML_ELEMENT_NODE && nodeName(c) == "component") {
          int level = 0;
          if (auto l = attribute(c, "level")) level = std::atoi(l->c_str());
          s_.components.emplace_back(attribute(c, "name").value_or(""), level);
        }
    const xmlNode* sceneEl = child(x3d, "Scene");
    if (!sceneEl)
      throw InputError(name, s_.document.lineAt(x3d), s_.document.columnOf(x3d), "X3D file has no <Scene>", "x3d");
    s_.root = s_.make();
    s_.root->type = "Scene";
    s_.root->element = sceneEl;
    s_.root->place = placeOf(sceneEl, name, &s_.document);
    Scope scope;
    scope.id = 0;
    scope.file = name;
    scope.doc = &s_.document;
    scope.defs = &s_.defs;
    scope.protos = newProtoMap();
    buildChildren(sceneEl, s_.root, scope, "");
    finishScope(scope);
  }

 private:
  Scene& s_;
  LoadOptions opt_;
  std::string confineTo_;  // Inline/ExternProto files must lie inside it (LoadOptions::confineTo)
  int nextScope_ = 1;
  std::vector<const ProtoDef*> expanding_;  ///< the prototypes whose bodies are being built, outermost first
  std::vector<std::unique_ptr<std::map<std::string, Node*>>> scopeDefs_;
  std::vector<std::shared_ptr<ProtoMap>> protoMaps_;  // every ProtoMap made, emptied on destruction

  static Place placeOf(const xmlNode* e, const std::string& file, const XmlDocument* doc) {
    return Place{file, doc ? doc->lineAt(e) : lineOf(e), doc ? doc->columnOf(e) : 0};
  }

  Diagnostics& diags() { return s_.diagnostics; }

  void warn(const Place& p, const std::string& msg, const std::string& rule) {
    diags().warning(p.file, p.line, p.column, msg, rule);
  }

  /// A new node for element `c`. Every node made counts towards the expansion limit's nodes:
  /// prototype instances are built out as they are read (each its own copy of the body), so nested
  /// prototypes (a body with three instances of a prototype whose body has three instances...)
  /// grow the scene exponentially before checkExpansion could measure it. Past the limit the load
  /// stops with the same rule.
  Node* makeNode(const xmlNode* c, Node* parent, const Scope& scope) {
    Node* n = s_.make();
    n->element = c;
    n->place = placeOf(c, scope.file, scope.doc);
    n->parent = parent;
    n->scope = scope.id;
    if (s_.arena_.size() > opt_.expansion.maxNodes) {
      const std::string limit = std::to_string(opt_.expansion.maxNodes);
      throw InputError(n->place.file, n->place.line, n->place.column,
                       scope.instance ? "the scene grows past " + limit +
                                            " nodes while prototype instances are expanded (here in the body of '" +
                                            scope.instance->protoName + "', " + std::to_string(expanding_.size()) +
                                            " prototypes deep), over the limit of " + limit + " for the whole scene"
                                      : "the scene has more than " + limit + " nodes, over the limit of " + limit,
                       "limit");
    }
    return n;
  }

  /// Builds the element children of `el` as children of `parent`. `forcedCf` (non-empty) is the
  /// containerField every child gets (fieldValue / ProtoBody contents).
  void buildChildren(const xmlNode* el, Node* parent, Scope& scope, const std::string& forcedCf) {
    for (const xmlNode* c = el->children; c; c = c->next) {
      if (c->type != XML_ELEMENT_NODE) continue;
      buildElement(c, parent, scope, forcedCf);
    }
  }

  void buildElement(const xmlNode* c, Node* parent, Scope& scope, const std::string& forcedCf) {
    const std::string_view name = nodeName(c);
    if (name == "ROUTE") {
      Route r;
      r.fromNode = attribute(c, "fromNode").value_or("");
      r.fromField = attribute(c, "fromField").value_or("");
      r.toNode = attribute(c, "toNode").value_or("");
      r.toField = attribute(c, "toField").value_or("");
      r.place = placeOf(c, scope.file, scope.doc);
      r.scope = scope.id;
      s_.routes.push_back(r);
      scope.pendingRoutes.emplace_back(c, s_.routes.size() - 1);
      return;
    }
    if (name == "ProtoDeclare") return declareProto(c, scope);
    if (name == "ExternProtoDeclare") return declareExternProto(c, scope);
    if (name == "ProtoInstance") return instantiate(c, parent, scope, forcedCf);
    // Interface and wiring elements that are not scene nodes.
    if (name == "IS" || name == "connect" || name == "field" || name == "fieldValue" || name == "ProtoInterface" ||
        name == "ProtoBody" || name == "head" || name == "meta" || name == "component" || name == "unit" ||
        name == "EXPORT" || name == "IMPORT")
      return;

    Node* n = makeNode(c, parent, scope);
    n->type = std::string(name);
    n->fromProto = scope.instance != nullptr;
    if (scope.instance) n->protoName = scope.instance->protoName;
    std::optional<std::string> cf = attribute(c, "containerField");
    n->containerField = !forcedCf.empty() ? forcedCf : cf ? *cf : defaultContainerField(n->type);
    parent->children.push_back(n);

    if (resolveUse(c, n, parent, scope)) return;  // a USE carries no fields or children
    for (const xmlAttr* a = c->properties; a; a = a->next) {
      const std::string an = reinterpret_cast<const char*>(a->name);
      if (an == "DEF" || an == "USE" || an == "containerField") continue;
      if (a->ns) continue;  // xsd:noNamespaceSchemaLocation and other namespaced attributes
      xmlChar* v = xmlNodeGetContent(reinterpret_cast<const xmlNode*>(a));
      Place fp = n->place;  // the element's; a VRML field's own place where the reader kept it
      if (scope.doc && scope.doc->adopted())
        if (const SourceMark* m = scope.doc->mark(a)) fp.line = m->line, fp.column = m->column;
      n->fields.push_back(Field{an, v ? reinterpret_cast<const char*>(v) : "", fp, false});
      xmlFree(v);
    }
    if (auto def = attribute(c, "DEF")) {
      n->def = *def;
      if (!def->empty()) {
        if (scope.defs->count(*def))
          warn(n->place, "DEF='" + *def + "' is defined twice in the same scope; the later node wins for USE and ROUTE",
               "x3d.def");
        (*scope.defs)[*def] = n;
      }
    }
    if (scope.instance) applyIs(c, n, scope);
    buildChildren(c, n, scope, "");
    if (n->type == "Inline" && opt_.loadInlines) loadInline(n, scope);
  }

  /// IS/connect inside a ProtoBody: copy the instance's field values into the body node.
  void applyIs(const xmlNode* el, Node* n, Scope& scope) {
    const xmlNode* is = child(el, "IS");
    if (!is) return;
    for (const xmlNode* c = is->children; c; c = c->next) {
      if (c->type != XML_ELEMENT_NODE || nodeName(c) != "connect") continue;
      IsConnect ic{attribute(c, "nodeField").value_or(""), attribute(c, "protoField").value_or(""), scope.instance};
      if (ic.nodeField.empty() || ic.protoField.empty()) {
        warn(placeOf(c, scope.file, scope.doc), "<connect> needs nodeField and protoField", "x3d.proto");
        continue;
      }
      if (const Field* pf = scope.instance->field(ic.protoField)) {
        Field f = *pf;
        f.name = ic.nodeField;
        auto it =
            std::find_if(n->fields.begin(), n->fields.end(), [&](const Field& x) { return x.name == ic.nodeField; });
        if (it != n->fields.end())
          *it = f;
        else
          n->fields.push_back(f);
      }
      n->connects.push_back(ic);
    }
  }

  static std::vector<InterfaceField> interfaceFields(const xmlNode* parent) {
    std::vector<InterfaceField> out;
    for (const xmlNode* f = parent ? parent->children : nullptr; f; f = f->next) {
      if (f->type != XML_ELEMENT_NODE || nodeName(f) != "field") continue;
      InterfaceField i;
      i.name = attribute(f, "name").value_or("");
      i.type = attribute(f, "type").value_or("");
      i.accessType = attribute(f, "accessType").value_or("");
      i.value = attribute(f, "value");
      i.element = f;
      out.push_back(i);
    }
    return out;
  }

  void declareProto(const xmlNode* c, Scope& scope) {
    ProtoDef d;
    d.name = attribute(c, "name").value_or("");
    d.declare = c;
    d.doc = scope.doc;
    d.file = scope.file;
    d.place = placeOf(c, scope.file, scope.doc);
    d.fields = interfaceFields(child(c, "ProtoInterface"));
    if (d.name.empty()) return warn(d.place, "ProtoDeclare without a name is ignored", "x3d.proto");
    d.visible = scope.protos;  // the body sees the protos declared so far in this scope (and itself)
    (*scope.protos)[d.name] = std::move(d);
  }

  void declareExternProto(const xmlNode* c, Scope& scope) {
    ProtoDef d;
    d.name = attribute(c, "name").value_or("");
    d.isExtern = true;
    d.file = scope.file;
    d.place = placeOf(c, scope.file, scope.doc);
    d.fields = interfaceFields(c);
    Field urlField{"url", attribute(c, "url").value_or(""), d.place, false};
    try {
      d.urls = parseMFString(urlField);
    } catch (const InputError& e) {
      warn(d.place, e.what(), "x3d.externproto");
    }
    if (d.name.empty()) return warn(d.place, "ExternProtoDeclare without a name is ignored", "x3d.proto");
    (*scope.protos)[d.name] = std::move(d);
  }

  /// Finds the ProtoDeclare of an extern in a local X3D file (the first usable url).
  void resolveExtern(ProtoDef& d, int depth) {
    d.externTried = true;
    if (!opt_.resolveExternProtos) return;
    if (depth >= opt_.maxInlineDepth) {
      warn(d.place, "ExternProtoDeclare '" + d.name + "' nested too deeply; not resolved", "x3d.externproto");
      return;
    }
    std::vector<std::string> tried;
    for (const std::string& url : d.urls) {
      const size_t hash = url.find('#');
      const std::string file = url.substr(0, hash);
      const std::string protoName = hash == std::string::npos ? d.name : url.substr(hash + 1);
      auto path = localPath(file, dirOf(d.file));
      if (!path) continue;
      if (!isRegularFile(*path)) {
        tried.push_back(*path);
        continue;
      }
      if (!insideFolder(*path, confineTo_)) {
        warn(d.place,
             "ExternProtoDeclare '" + d.name + "': '" + *path + "' lies outside the input's folder '" + confineTo_ +
                 "'; not read",
             "x3d.path");
        continue;
      }
      const XmlDocument* doc = nullptr;
      try {
        doc = openDocument(*path);
      } catch (const InputError& e) {
        diags().items.push_back(e.diagnostic);
        diags().items.back().severity = Severity::Warning;
        continue;
      }
      const xmlNode* sceneEl = doc->root() ? child(doc->root(), "Scene") : nullptr;
      const xmlNode* found = nullptr;
      std::function<void(const xmlNode*)> find = [&](const xmlNode* e) {
        for (const xmlNode* c = e->children; c && !found; c = c->next) {
          if (c->type != XML_ELEMENT_NODE) continue;
          if (nodeName(c) == "ProtoDeclare" && attribute(c, "name").value_or("") == protoName) found = c;
        }
      };
      if (sceneEl) find(sceneEl);
      if (!found) {
        warn(d.place, "'" + *path + "' has no ProtoDeclare named '" + protoName + "'", "x3d.externproto");
        continue;
      }
      // Protos declared in that file before the target are visible in its body.
      auto visible = newProtoMap();
      Scope tmp;
      tmp.file = *path;
      tmp.doc = doc;
      tmp.protos = visible;
      for (const xmlNode* c = sceneEl->children; c; c = c->next)
        if (c->type == XML_ELEMENT_NODE && (nodeName(c) == "ProtoDeclare" || nodeName(c) == "ExternProtoDeclare")) {
          if (nodeName(c) == "ProtoDeclare")
            declareProto(c, tmp);
          else
            declareExternProto(c, tmp);
          if (c == found) break;
        }
      ProtoDef& target = (*visible)[protoName];
      // The extern's own declaration gives the interface (without values); the target's defaults win.
      d.declare = target.declare;
      d.doc = doc;
      d.file = *path;
      d.visible = visible;
      for (const InterfaceField& tf : target.fields) {
        auto it =
            std::find_if(d.fields.begin(), d.fields.end(), [&](const InterfaceField& f) { return f.name == tf.name; });
        if (it == d.fields.end())
          d.fields.push_back(tf);
        else if (!it->value)
          it->value = tf.value, it->element = tf.element;
      }
      return;
    }
    std::string msg = "ExternProtoDeclare '" + d.name + "': no url names a local X3D or VRML file that exists";
    if (!tried.empty()) msg += " (tried " + tried.front() + ")";
    warn(d.place, msg + "; instances stay unexpanded", "x3d.externproto");
  }

  const XmlDocument* openDocument(const std::string& path) {
    XmlDocument doc = openSceneDocument(path, opt_.limits);
    s_.inlined_.push_back(std::make_unique<XmlDocument>(std::move(doc)));
    return s_.inlined_.back().get();
  }

  // A USE element names a node DEF'd earlier in the same scope: `n` becomes a reference to it (or
  // is dropped, with a warning, when the DEF is unknown). Returns false when `c` is not a USE.
  bool resolveUse(const xmlNode* c, Node* n, Node* parent, Scope& scope) {
    auto use = attribute(c, "USE");
    if (!use) return false;
    auto it = scope.defs->find(*use);
    if (it == scope.defs->end()) {
      warn(n->place, "USE='" + *use + "' names no DEF'd node before it in this scope; the USE is ignored", "x3d.use");
      parent->children.pop_back();
    } else {
      n->use = it->second;
      n->def = "";
    }
    return true;
  }

  std::shared_ptr<ProtoMap> newProtoMap() {
    protoMaps_.push_back(std::make_shared<ProtoMap>());
    return protoMaps_.back();
  }

  std::map<std::string, Node*>* newDefs() {
    scopeDefs_.push_back(std::make_unique<std::map<std::string, Node*>>());
    return scopeDefs_.back().get();
  }

  void instantiate(const xmlNode* c, Node* parent, Scope& scope, const std::string& forcedCf) {
    Node* n = makeNode(c, parent, scope);
    const std::string protoName = attribute(c, "name").value_or("");
    n->type = protoName;
    n->fromProto = true;
    n->protoName = protoName;
    auto cf = attribute(c, "containerField");
    n->containerField = !forcedCf.empty() ? forcedCf : cf ? *cf : "children";
    parent->children.push_back(n);
    if (resolveUse(c, n, parent, scope)) return;
    if (auto def = attribute(c, "DEF")) {
      n->def = *def;
      if (!def->empty()) {
        if (scope.defs->count(*def))
          warn(n->place, "DEF='" + *def + "' is defined twice in the same scope; the later node wins for USE and ROUTE",
               "x3d.def");
        (*scope.defs)[*def] = n;
      }
    }
    if (protoName.empty()) return warn(n->place, "ProtoInstance without a name", "x3d.proto");
    // fieldValues (values and node children).
    for (const xmlNode* fv = c->children; fv; fv = fv->next) {
      if (fv->type != XML_ELEMENT_NODE || nodeName(fv) != "fieldValue") continue;
      const std::string fname = attribute(fv, "name").value_or("");
      if (fname.empty()) {
        warn(placeOf(fv, scope.file, scope.doc), "<fieldValue> without a name is ignored", "x3d.proto");
        continue;
      }
      if (auto v = attribute(fv, "value"))
        n->fields.push_back(Field{fname, *v, placeOf(fv, scope.file, scope.doc), false});
      buildChildren(fv, n, scope, fname);
    }
    auto it = scope.protos->find(protoName);
    if (it == scope.protos->end()) {
      warn(n->place,
           "ProtoInstance of '" + protoName + "', which is not declared before it; kept as a '" + protoName +
               "' node with its fieldValues",
           "x3d.proto");
      return;
    }
    ProtoDef& d = it->second;
    if (d.isExtern && !d.externTried) resolveExtern(d, scope.depth + 1);
    // Interface defaults for fields the instance does not set.
    for (const InterfaceField& f : d.fields) {
      if (n->field(f.name)) continue;
      bool hasNodes = std::any_of(n->children.begin(), n->children.end(),
                                  [&](const Node* ch) { return ch->containerField == f.name; });
      if (hasNodes) continue;
      if (f.value) n->fields.push_back(Field{f.name, *f.value, placeOf(f.element, d.file, d.doc), true});
    }
    if (!d.declare) return;  // unresolved extern: warned already
    // An instance inside its own prototype's body (directly or through others) would expand forever.
    if (std::find(expanding_.begin(), expanding_.end(), &d) != expanding_.end())
      return warn(n->place,
                  "ProtoInstance '" + protoName +
                      "' inside the body of its own prototype (a recursive prototype, which would expand forever); "
                      "not expanded",
                  "x3d.proto");
    if (scope.depth >= opt_.maxInlineDepth + 8)
      return warn(n->place,
                  "ProtoInstance '" + protoName + "' nested more than " + std::to_string(opt_.maxInlineDepth + 8) +
                      " prototype and Inline levels deep; not expanded",
                  "x3d.proto");
    const xmlNode* body = child(d.declare, "ProtoBody");
    if (!body) return warn(d.place, "ProtoDeclare '" + protoName + "' has no ProtoBody", "x3d.proto");
    Scope bodyScope;
    bodyScope.id = nextScope_++;
    bodyScope.file = d.file;
    bodyScope.doc = d.doc;
    bodyScope.defs = newDefs();
    bodyScope.protos = d.visible ? d.visible : newProtoMap();
    bodyScope.instance = n;
    bodyScope.depth = scope.depth + 1;
    expanding_.push_back(&d);
    buildChildren(body, n, bodyScope, kProtoBodyField);
    expanding_.pop_back();  // an InputError abandons the whole load, so no guard is needed
    finishScope(bodyScope);
  }

  void loadInline(Node* n, Scope& scope) {
    const Field* urlField = n->field("url");
    if (!urlField) return;
    if (const Field* load = n->field("load")) {
      try {
        if (!parseSFBool(*load)) return;
      } catch (const InputError&) {
      }
    }
    std::vector<std::string> urls;
    try {
      urls = parseMFString(*urlField);
    } catch (const InputError& e) {
      return warn(n->place, e.what(), "x3d.inline");
    }
    if (scope.depth >= opt_.maxInlineDepth) return warn(n->place, "Inline nested too deeply; not loaded", "x3d.inline");
    std::string firstLocal;
    for (const std::string& url : urls) {
      auto path = localPath(url.substr(0, url.find('#')), dirOf(scope.file));
      if (!path) continue;
      if (firstLocal.empty()) firstLocal = *path;
      if (!isRegularFile(*path)) continue;
      if (!insideFolder(*path, confineTo_)) {
        warn(n->place, "Inline '" + *path + "' lies outside the input's folder '" + confineTo_ + "'; not loaded",
             "x3d.path");
        return;
      }
      const XmlDocument* doc = nullptr;
      try {
        doc = openDocument(*path);
      } catch (const InputError& e) {
        warn(n->place, "Inline '" + *path + "' cannot be loaded: " + e.diagnostic.format(), "x3d.inline");
        return;
      }
      const xmlNode* sceneEl = doc->root() && nodeName(doc->root()) == "X3D" ? child(doc->root(), "Scene") : nullptr;
      if (!sceneEl) return warn(n->place, "Inline '" + *path + "' is not an X3D file with a <Scene>", "x3d.inline");
      Scope in;
      in.id = nextScope_++;
      in.file = *path;
      in.doc = doc;
      in.defs = newDefs();
      in.protos = newProtoMap();
      in.depth = scope.depth + 1;
      buildChildren(sceneEl, n, in, "children");
      finishScope(in);
      return;
    }
    warn(n->place,
         firstLocal.empty() ? "Inline has no local url; not loaded"
                            : "Inline file '" + firstLocal + "' not found; not loaded",
         "x3d.inline");
  }

  void finishScope(Scope& scope) {
    for (auto& [el, index] : scope.pendingRoutes) {
      Route& r = s_.routes[index];
      auto find = [&](const std::string& def) -> const Node* {
        auto it = scope.defs->find(def);
        return it == scope.defs->end() ? nullptr : it->second;
      };
      r.from = find(r.fromNode);
      r.to = find(r.toNode);
      if (!r.from || !r.to) {
        const std::string missing = !r.from ? r.fromNode : r.toNode;
        warn(r.place, "ROUTE names '" + missing + "', which is not a DEF'd node in this scope; the ROUTE is ignored",
             "x3d.route");
      } else if (r.fromField.empty() || r.toField.empty()) {
        warn(r.place, "ROUTE without fromField/toField is ignored", "x3d.route");
        r.from = r.to = nullptr;
      }
    }
  }
};

namespace {
std::unique_ptr<Scene> loadInput(SceneInput in, const std::string& name, const LoadOptions& options) {
  auto scene = std::make_unique<Scene>();
  scene->encoding = in.encoding;
  scene->gzipped = in.gzipped;
  SceneLoader loader(*scene, options);
  loader.loadMain(parseSceneDocument(std::move(in), name, options.limits), name);
  checkExpansion(*scene, options.expansion);
  return scene;
}
}  // namespace

std::unique_ptr<Scene> Scene::loadMemory(std::string_view text, const std::string& name, const LoadOptions& options) {
  return loadInput(sceneInputFromMemory(text, name, options.limits), name, options);
}

std::unique_ptr<Scene> Scene::load(const std::string& path, const LoadOptions& options) {
  return loadInput(readSceneInput(path, options.limits), path, options);
}

}  // namespace hanim::x3d
