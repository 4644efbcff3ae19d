// ClassicVRML / VRML97 into the XML encoding's tree (vrml_reader.h): a recursive-descent parser over
// VrmlLexer tokens that writes libxml2 elements as it goes.
#include "converters/x3d/vrml_reader.h"

#include "converters/x3d/vrml_lexer.h"
#include "core/diagnostics.h"

#include <libxml/dict.h>
#include <libxml/tree.h>

#include <cstring>
#include <map>
#include <memory_resource>
#include <set>
#include <unordered_map>
#include <vector>

namespace hanim::x3d {

namespace {

const xmlChar* x(const char* s) { return reinterpret_cast<const xmlChar*>(s); }

/// X3D accessType of a VRML97 or X3D interface keyword, or nullptr when `w` is not one.
const char* accessType(std::string_view w) {
  if (w == "field" || w == "initializeOnly") return "initializeOnly";
  if (w == "exposedField" || w == "inputOutput") return "inputOutput";
  if (w == "eventIn" || w == "inputOnly") return "inputOnly";
  if (w == "eventOut" || w == "outputOnly") return "outputOnly";
  return nullptr;
}

/// MFString fields of the standard nodes (a single string without brackets is then still written
/// quoted, as the XML encoding writes an MFString).
bool isStandardMFString(std::string_view field) {
  static const std::set<std::string_view> names = {
      "url",      "info",    "string",   "family", "justify",    "parameter",      "backUrl",     "bottomUrl",
      "frontUrl", "leftUrl", "rightUrl", "topUrl", "objectType", "transitionType", "mustEvaluate"};
  return names.count(field) > 0;
}

/// A prototype known in a scope: its fields' types (for writing values as the XML encoding does).
struct ProtoInfo {
  std::map<std::string, std::string, std::less<>> types;  ///< field name -> SFString, MFNode, ...
};

/// What a USE of a DEF name writes: the element name (in the document's dictionary) and, for a
/// ProtoInstance, the prototype's name.
struct DefInfo {
  const xmlChar* element = nullptr;
  std::string_view proto;
};

struct ParseScope {
  explicit ParseScope(std::pmr::memory_resource* pool) : defs(pool) {}
  std::map<std::string, ProtoInfo, std::less<>> protos;
  /// DEF name -> its node (for USE elements). The names are views into the text being read.
  std::pmr::unordered_map<std::string_view, DefInfo> defs;
};

class VrmlReader {
 public:
  VrmlReader(std::string_view text, const std::string& name, const XmlLimits& limits)
      : lex_(text, name), text_(text), name_(name), limits_(limits) {}

  xmlDoc* read(std::vector<SourceMark>& marks) {
    marks_.reserve(text_.size() / 64 + 64);  // one mark per element and attribute: grown once or twice
    doc_ = xmlNewDoc(x("1.0"));
    doc_->dict = xmlDictCreate();  // element and attribute names interned, as the XML parser does
    try {
      parseFile();
    } catch (...) {
      xmlFreeDoc(doc_);
      throw;
    }
    marks = std::move(marks_);
    return doc_;
  }

 private:
  VrmlLexer lex_;
  std::string_view text_;
  std::string name_;
  XmlLimits limits_;
  xmlDoc* doc_ = nullptr;
  xmlNode* head_ = nullptr;
  std::vector<SourceMark> marks_;
  /// The DEF tables' entries: freed all at once with the reader.
  std::pmr::monotonic_buffer_resource pool_{16384};
  std::vector<ParseScope> scopes_;
  uint64_t elements_ = 0;
  int depth_ = 0;  // element nesting below the root
  std::string value_;

  [[noreturn]] void fail(const Token& t, const std::string& msg) {
    throw InputError(name_, t.line, t.column, "VRML: " + msg, "vrml");
  }

  static std::string quoted(const Token& t) {
    if (t.kind == TokenKind::End) return "the end of the file";
    if (t.kind == TokenKind::String) return "a string";
    return "'" + std::string(t.text) + "'";
  }

  /// The next token, which must be of kind `k`; else the error "expected WHAT, found ...", WHAT the
  /// concatenation of the parts (made only then).
  Token expect(TokenKind k, std::string_view what, std::string_view what2 = {}, std::string_view what3 = {}) {
    Token t = lex_.next();
    if (t.kind != k)
      fail(t, "expected " + std::string(what) + std::string(what2) + std::string(what3) + ", found " + quoted(t));
    return t;
  }

  Token word(std::string_view what, std::string_view what2 = {}, std::string_view what3 = {}) {
    return expect(TokenKind::Word, what, what2, what3);
  }

  /// `s` in the document's dictionary, where the XML parser keeps element and attribute names.
  const xmlChar* intern(std::string_view s) { return xmlDictLookup(doc_->dict, x(s.data()), int(s.size())); }

  void mark(const void* what, const Token& at, size_t offset, size_t length) {
    marks_.push_back(SourceMark{what, at.line, at.column, offset, length});
  }
  /// The mark of an attribute whose value is the token `value` (a string: the text inside the quotes).
  void markValue(const xmlAttr* a, const Token& place, const Token& value) {
    const size_t offset = value.kind == TokenKind::String ? value.offset + 1 : value.offset;
    marks_.push_back(SourceMark{a, place.line, place.column, offset, value.text.size(), true});
  }

  xmlNode* element(xmlNode* parent, std::string_view elementName, const Token& at) {
    return element(parent, intern(elementName), at);
  }
  /// An element named `elementName` (from the dictionary) under `parent`, marked at `at`.
  xmlNode* element(xmlNode* parent, const xmlChar* elementName, const Token& at) {
    if (++elements_ > limits_.maxElements)
      throw InputError(name_, at.line, at.column, "more than " + std::to_string(limits_.maxElements) + " nodes",
                       "limit");
    xmlNode* e = xmlNewDocNodeEatName(doc_, nullptr, const_cast<xmlChar*>(elementName), nullptr);
    if (parent) xmlAddChild(parent, e);
    e->line = static_cast<unsigned short>(at.line < 65535 ? at.line : 65535);
    mark(e, at, at.offset, at.text.size());
    return e;
  }

  xmlAttr* attribute(xmlNode* e, std::string_view attr, std::string_view value) {
    return attribute(e, intern(attr), value);
  }
  /// The attribute `attr` (from the dictionary) of `e` with the text `value`.
  xmlAttr* attribute(xmlNode* e, const xmlChar* attr, std::string_view value) {
    xmlAttr* a = xmlNewNsPropEatName(e, nullptr, const_cast<xmlChar*>(attr), nullptr);
    xmlNode* text = xmlNewDocTextLen(doc_, nullptr, 0);
    if (value.size() < sizeof text->properties + sizeof text->nsDef) {
      // A short value is held in the text node itself, in the two pointers a text node does not use,
      // as libxml2's parser holds short text with XML_PARSE_COMPACT (libxml2 frees and edits such
      // nodes knowing this).
      xmlChar* inside = reinterpret_cast<xmlChar*>(&text->properties);
      std::memcpy(inside, value.data(), value.size());
      inside[value.size()] = 0;
      text->content = inside;
    } else {
      text->content = xmlStrndup(x(value.data()), int(value.size()));
    }
    a->children = a->last = text;
    text->parent = reinterpret_cast<xmlNode*>(a);
    return a;
  }

  struct Nest {
    int& depth;
    Nest(VrmlReader& r, const Token& at) : depth(r.depth_) {
      if (++depth > r.limits_.maxDepth)
        throw InputError(r.name_, at.line, at.column, "nodes nested deeper than " + std::to_string(r.limits_.maxDepth),
                         "limit");
    }
    ~Nest() { --depth; }
  };

  const ProtoInfo* findProto(std::string_view name) const {
    for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
      auto p = it->protos.find(name);
      if (p != it->protos.end()) return &p->second;
    }
    return nullptr;
  }

  // ---- the file --------------------------------------------------------------------------------

  void parseFile() {
    Token first{};
    first.line = first.column = 1;
    const std::string_view text = text_;
    std::string version;
    if (text.rfind("#X3D V", 0) == 0) {
      size_t e = 6;
      while (e < text.size() && text[e] != ' ' && text[e] != '\t' && text[e] != '\r' && text[e] != '\n') ++e;
      version = std::string(text.substr(6, e - 6));
      if (version.empty() || !(version[0] == '3' || version[0] == '4'))
        fail(first, "the header names X3D version '" + version + "'; ClassicVRML files are X3D 3.x or 4.x");
    } else if (text.rfind("#VRML V2.0", 0) != 0) {
      fail(first, "expected the header '#X3D V3.x utf8', '#X3D V4.x utf8' or '#VRML V2.0 utf8'");
    }
    const bool x3d = !version.empty();
    xmlNode* root = element(nullptr, "X3D", first);
    xmlDocSetRootElement(doc_, root);
    if (x3d) attribute(root, "version", version);
    head_ = element(root, "head", first);
    scopes_.emplace_back(&pool_);
    // The X3D header statements, in order (19776-2 §6.2): PROFILE, COMPONENT, UNIT, META.
    for (;;) {
      const Token& t = lex_.peek();
      if (t.kind != TokenKind::Word || !x3d || lex_.peek2().kind == TokenKind::OpenBrace) break;
      if (t.text == "PROFILE") {
        lex_.next();
        attribute(root, "profile", word("a profile name").text);
      } else if (t.text == "COMPONENT") {
        parseComponent();
      } else if (t.text == "UNIT") {
        const Token at = lex_.next();
        xmlNode* u = element(head_, "unit", at);
        attribute(u, "category", word("a unit category").text);
        attribute(u, "name", word("a unit name").text);
        attribute(u, "conversionFactor", expect(TokenKind::Number, "a conversion factor").text);
      } else if (t.text == "META") {
        const Token at = lex_.next();
        xmlNode* m = element(head_, "meta", at);
        attribute(m, "name", unescapeString(expect(TokenKind::String, "the META name (a string)").text));
        attribute(m, "content", unescapeString(expect(TokenKind::String, "the META content (a string)").text));
      } else {
        break;
      }
    }
    const Token& s = lex_.peek();
    xmlNode* sceneEl = element(root, "Scene", s.kind == TokenKind::End ? first : s);
    while (lex_.peek().kind != TokenKind::End) statement(sceneEl, {});
  }

  void parseComponent() {
    const Token at = lex_.next();
    const Token n = word("a component name and level (COMPONENT HAnim:1)");
    std::string nameLevel(n.text);
    // "HAnim:1" is one word; "HAnim : 1" or "HAnim :1" are accepted too.
    if (nameLevel.find(':') == std::string::npos || nameLevel.back() == ':') {
      if (nameLevel.back() != ':') {
        const Token colon = word("':' and the component level");
        nameLevel += std::string(colon.text);
      }
      if (nameLevel.back() == ':') nameLevel += std::string(expect(TokenKind::Number, "the component level").text);
    }
    const size_t colon = nameLevel.find(':');
    xmlNode* c = element(head_, "component", at);
    attribute(c, "name", std::string_view(nameLevel).substr(0, colon));
    attribute(c, "level", std::string_view(nameLevel).substr(colon + 1));
  }

  /// One statement in a Scene, ProtoBody or node body: a node, PROTO, EXTERNPROTO, ROUTE, IMPORT or
  /// EXPORT. `cf` is the containerField for a node (a null view: none written, the default for its
  /// type applies).
  void statement(xmlNode* parent, std::string_view cf) {
    const Token& t = lex_.peek();
    if (t.kind != TokenKind::Word) fail(t, "expected a node, PROTO, EXTERNPROTO or ROUTE, found " + quoted(t));
    if (t.text == "PROTO") return parseProto(parent);
    if (t.text == "EXTERNPROTO") return parseExternProto(parent);
    if (t.text == "ROUTE") return parseRoute(parent);
    if (t.text == "IMPORT") return parseImport(parent);
    if (t.text == "EXPORT") return parseExport(parent);
    node(parent, parent, cf);
  }

  // ---- nodes -----------------------------------------------------------------------------------

  /// A node statement (DEF name Type { ... } | USE name | Type { ... }) written under `parent`.
  /// `sink` receives ROUTE/PROTO statements written inside the node body. `cf` sets containerField
  /// (a null view: none written, the type's default applies).
  void node(xmlNode* parent, xmlNode* sink, std::string_view cf) {
    const Token start = lex_.next();
    const Token& at = start;
    Nest nest(*this, start);
    if (start.kind != TokenKind::Word) fail(start, "expected a node, found " + quoted(start));
    if (start.text == "USE") {
      const Token n = word("a DEF name after USE");
      // DEF names do not cross prototype scopes: only the innermost scope is searched.
      DefInfo use;
      auto d = scopes_.back().defs.find(n.text);
      if (d != scopes_.back().defs.end()) use = d->second;
      xmlNode* e = use.element ? element(parent, use.element, start) : element(parent, "Group", start);
      if (!use.proto.empty()) attribute(e, "name", use.proto);
      markValue(attribute(e, "USE", n.text), n, n);
      if (cf.data()) attribute(e, "containerField", cf);
      return;
    }
    Token def{}, type = start;
    if (start.text == "DEF") {
      def = word("a name after DEF");
      type = word("a node type after DEF ", def.text);
    }
    if (type.text == "NULL") fail(type, "NULL is not a node here");
    const ProtoInfo* proto = findProto(type.text);
    const xmlChar* typeName = intern(proto ? std::string_view("ProtoInstance") : type.text);
    xmlNode* e = element(parent, typeName, at);
    if (proto) attribute(e, "name", type.text);
    if (def.kind == TokenKind::Word) {
      markValue(attribute(e, "DEF", def.text), def, def);
      scopes_.back().defs[def.text] = DefInfo{typeName, proto ? type.text : std::string_view()};
    }
    if (cf.data()) attribute(e, "containerField", cf);
    expect(TokenKind::OpenBrace, "'{' after ", type.text);
    xmlNode* is = nullptr;
    xmlNode* innerSink = proto ? sink : e;
    for (;;) {
      const Token& t = lex_.peek();
      if (t.kind == TokenKind::CloseBrace) {
        lex_.next();
        break;
      }
      if (t.kind != TokenKind::Word)
        fail(t, "expected a field name or '}' in " + std::string(type.text) + ", found " + quoted(t));
      if (t.text == "ROUTE" || t.text == "PROTO" || t.text == "EXTERNPROTO") {
        statement(innerSink, {});
        continue;
      }
      if (const char* access = accessType(t.text)) {
        // An interface field of a Script or shader node (or of a prototype's body node).
        const Token kw = lex_.next();
        interfaceField(e, kw, access, true, &is);
        continue;
      }
      const Token fieldName = lex_.next();
      fieldValue(e, proto, fieldName, innerSink, &is);
    }
  }

  /// The IS element of `e` (made on first use) with a connect nodeField -> protoField.
  void connect(xmlNode* e, xmlNode** is, const Token& fieldName, const Token& protoField) {
    if (!*is) *is = element(e, "IS", fieldName);
    xmlNode* c = element(*is, "connect", fieldName);
    attribute(c, "nodeField", fieldName.text);
    attribute(c, "protoField", protoField.text);
  }

  /// The value of field `fieldName` of node `e` (a ProtoInstance when `proto`).
  void fieldValue(xmlNode* e, const ProtoInfo* proto, const Token& fieldName, xmlNode* sink, xmlNode** is) {
    const std::string_view field = fieldName.text;
    std::string_view type;
    if (proto) {
      auto it = proto->types.find(field);
      if (it != proto->types.end()) type = it->second;
    }
    const Token& t = lex_.peek();
    if (t.kind == TokenKind::Word && t.text == "IS") {
      lex_.next();
      connect(e, is, fieldName, word("a prototype field after ", field, " IS"));
      return;
    }
    // Node values.
    xmlNode* holder = nullptr;  // fieldValue element of a ProtoInstance
    auto nodeParent = [&]() -> xmlNode* {
      if (!proto) return e;
      if (!holder) {
        holder = element(e, "fieldValue", fieldName);
        attribute(holder, "name", field);
      }
      return holder;
    };
    if (t.kind == TokenKind::Word && t.text == "NULL") {
      lex_.next();
      if (proto) nodeParent();
      return;
    }
    if (startsNode()) {
      xmlNode* p = nodeParent();
      node(p, sink, proto ? std::string_view() : field);
      return;
    }
    if (t.kind == TokenKind::OpenBracket) {
      lex_.next();
      const Token& first = lex_.peek();
      if (first.kind == TokenKind::CloseBracket) {
        lex_.next();
        // An empty list: no nodes, or an empty MF value (written as an empty attribute).
        const bool nodes = proto ? (type == "MFNode" || type == "SFNode") : isNodeField(field);
        if (nodes) {
          if (proto) nodeParent();
        } else {
          writeValue(e, proto, fieldName, std::string_view(""), nullptr);
        }
        return;
      }
      if (startsNode()) {
        xmlNode* p = nodeParent();
        while (lex_.peek().kind != TokenKind::CloseBracket) {
          if (!startsNode())
            fail(lex_.peek(),
                 "expected a node or ']' in field " + std::string(field) + ", found " + quoted(lex_.peek()));
          node(p, sink, proto ? std::string_view() : field);
        }
        lex_.next();
        return;
      }
      Token single{};
      values(true, type, field, &single);
      expect(TokenKind::CloseBracket, "']' closing the values of ", field);
      writeValue(e, proto, fieldName, value_, nullptr);
      return;
    }
    if (!isValue(t)) fail(t, "expected a value for field " + std::string(field) + ", found " + quoted(t));
    Token single{};
    const int n = values(false, type, field, &single);
    writeValue(e, proto, fieldName, value_, n == 1 ? &single : nullptr);
  }

  static bool isNodeField(std::string_view f) {
    static const std::set<std::string_view> names = {"children",
                                                     "skeleton",
                                                     "joints",
                                                     "segments",
                                                     "sites",
                                                     "skin",
                                                     "viewpoints",
                                                     "motions",
                                                     "displacers",
                                                     "humanoidBody",
                                                     "geometry",
                                                     "appearance",
                                                     "material",
                                                     "texture",
                                                     "coord",
                                                     "normal",
                                                     "color",
                                                     "texCoord",
                                                     "metadata",
                                                     "skinCoord",
                                                     "skinNormal",
                                                     "fontStyle",
                                                     "textureTransform",
                                                     "proxy",
                                                     "choice",
                                                     "level",
                                                     "addChildren",
                                                     "removeChildren",
                                                     "skinBindingCoords",
                                                     "skinBindingNormals",
                                                     "shaders",
                                                     "attrib",
                                                     "fogCoord",
                                                     "source",
                                                     "value"};
    return names.count(f) > 0;
  }

  bool startsNode() {
    const Token& t = lex_.peek();
    if (t.kind != TokenKind::Word) return false;
    if (t.text == "DEF" || t.text == "USE") return true;
    if (t.text == "TRUE" || t.text == "FALSE" || t.text == "NULL") return false;
    return lex_.peek2().kind == TokenKind::OpenBrace;
  }

  static bool isValue(const Token& t) {
    return t.kind == TokenKind::Number || t.kind == TokenKind::String ||
           (t.kind == TokenKind::Word && (t.text == "TRUE" || t.text == "FALSE"));
  }

  /// Reads value tokens into value_ (XML encoding text). In a bracketed list, until ']' (not
  /// consumed); else the run of value tokens. Returns how many tokens were read (`single` = the last).
  int values(bool bracketed, std::string_view type, std::string_view field, Token* single) {
    value_.clear();
    int count = 0, strings = 0;
    for (;;) {
      if (lex_.peek().kind == TokenKind::Number) {  // the common case: a run of numbers, read in one go
        Token last{};
        const int n = lex_.appendNumbers(value_, last);
        count += n;
        if (n) *single = last;
        continue;
      }
      const Token& t = lex_.peek();
      if (!isValue(t)) {
        if (bracketed && t.kind != TokenKind::CloseBracket)
          fail(t, "expected a value or ']' in field " + std::string(field) + ", found " + quoted(t));
        break;
      }
      Token v = lex_.next();
      *single = v;
      ++count;
      if (!value_.empty()) value_ += ' ';
      if (v.kind == TokenKind::String) {
        ++strings;
        value_ += '"';
        value_.append(v.text.data(), v.text.size());
        value_ += '"';
      } else if (v.kind == TokenKind::Word) {
        value_ += v.text == "TRUE" ? "true" : "false";
      } else {
        appendNumberText(value_, v.text);
      }
    }
    // An SFString is written unquoted in the XML encoding; an MFString (brackets, several strings,
    // a declared or standard MFString) stays quoted.
    if (strings == 1 && count == 1 && !bracketed) {
      const bool mf = type.empty() ? isStandardMFString(field) : type == "MFString";
      if (!mf) value_ = unescapeString(single->text);
    }
    return count;
  }

  /// Writes a value: an attribute of a standard node, a fieldValue of a ProtoInstance.
  void writeValue(xmlNode* e, const ProtoInfo* proto, const Token& fieldName, std::string_view value,
                  const Token* single) {
    const std::string_view field = fieldName.text;
    xmlNode* target = e;
    const xmlChar* attr;
    if (proto) {
      target = element(e, "fieldValue", fieldName);
      attribute(target, "name", field);
      attr = intern("value");
    } else {
      attr = intern(field);
      // Every attribute of `e` is named from the dictionary: the same name is the same pointer.
      bool twice = field == "DEF" || field == "USE" || field == "containerField";
      for (const xmlAttr* a = e->properties; a && !twice; a = a->next) twice = a->name == attr;
      if (twice) fail(fieldName, "field " + std::string(field) + " is given twice or is not a field name");
    }
    xmlAttr* a = attribute(target, attr, value);
    if (single)
      markValue(a, fieldName, *single);
    else
      marks_.push_back(SourceMark{a, fieldName.line, fieldName.column, fieldName.offset, 0, false});
  }

  // ---- interface declarations --------------------------------------------------------------------

  /// `access type name [value | IS name]` after the access keyword `kw`, as a <field> child of
  /// `parent`. `withValue`: the declaration may carry a value (PROTO, Script; not EXTERNPROTO).
  xmlNode* interfaceField(xmlNode* parent, const Token& kw, const char* access, bool withValue, xmlNode** is,
                          ProtoInfo* info = nullptr) {
    const Token type = word("a field type (SFVec3f, MFNode...)");
    const Token name = word("a field name");
    xmlNode* f = element(parent, "field", kw);
    attribute(f, "name", name.text);
    attribute(f, "type", type.text);
    attribute(f, "accessType", access);
    if (info) info->types[std::string(name.text)] = std::string(type.text);
    const bool takesValue = std::strcmp(access, "initializeOnly") == 0 || std::strcmp(access, "inputOutput") == 0;
    const Token& t = lex_.peek();
    if (is && t.kind == TokenKind::Word && t.text == "IS") {
      lex_.next();
      connect(parent, is, name, word("a prototype field after IS"));
      return f;
    }
    if (!withValue || !takesValue) return f;
    if (type.text == "SFNode" || type.text == "MFNode") {
      if (t.kind == TokenKind::Word && t.text == "NULL") {
        lex_.next();
      } else if (t.kind == TokenKind::OpenBracket) {
        lex_.next();
        while (lex_.peek().kind != TokenKind::CloseBracket) node(f, f, {});
        lex_.next();
      } else if (startsNode()) {
        node(f, f, {});
      } else {
        fail(t, "expected the default of " + std::string(type.text) + " field " + std::string(name.text) +
                    " (NULL, a node or [ ])");
      }
      return f;
    }
    Token single{};
    int n = 0;
    const std::string fieldName(name.text);
    if (t.kind == TokenKind::OpenBracket) {
      lex_.next();
      n = values(true, type.text, fieldName, &single);
      expect(TokenKind::CloseBracket, "']' closing the default of ", fieldName);
      n = 2;  // bracketed: no single-token span
    } else {
      if (!isValue(t))
        fail(t, "expected the default value of " + std::string(type.text) + " field " + fieldName + ", found " +
                    quoted(t));
      n = values(false, type.text, fieldName, &single);
    }
    xmlAttr* a = attribute(f, "value", value_);
    if (n == 1)
      markValue(a, name, single);
    else
      marks_.push_back(SourceMark{a, name.line, name.column, name.offset, 0, false});
    return f;
  }

  /// The `[ declarations ]` of PROTO or EXTERNPROTO into `parent`.
  void interfaceList(xmlNode* parent, bool withValues, ProtoInfo& info) {
    expect(TokenKind::OpenBracket, "'[' and the prototype's field declarations");
    for (;;) {
      const Token t = lex_.next();
      if (t.kind == TokenKind::CloseBracket) return;
      const char* access = t.kind == TokenKind::Word ? accessType(t.text) : nullptr;
      if (!access)
        fail(t, "expected a field declaration (field, exposedField, inputOutput, ...) or ']', found " + quoted(t));
      interfaceField(parent, t, access, withValues, nullptr, &info);
    }
  }

  void parseProto(xmlNode* parent) {
    const Token kw = lex_.next();
    Nest nest(*this, kw);
    const Token name = word("a prototype name after PROTO");
    xmlNode* d = element(parent, "ProtoDeclare", kw);
    attribute(d, "name", name.text);
    xmlNode* iface = element(d, "ProtoInterface", kw);
    ProtoInfo info;
    interfaceList(iface, true, info);
    // Known from here on in this scope (also inside its own body).
    scopes_.back().protos[std::string(name.text)] = info;
    const Token open = expect(TokenKind::OpenBrace, "'{' and the prototype body");
    xmlNode* body = element(d, "ProtoBody", open);
    scopes_.emplace_back(&pool_);
    while (lex_.peek().kind != TokenKind::CloseBrace) {
      if (lex_.peek().kind == TokenKind::End)
        fail(lex_.peek(), "the body of PROTO " + std::string(name.text) + " is not closed ('}')");
      statement(body, {});
    }
    lex_.next();
    scopes_.pop_back();
  }

  void parseExternProto(xmlNode* parent) {
    const Token kw = lex_.next();
    const Token name = word("a prototype name after EXTERNPROTO");
    xmlNode* d = element(parent, "ExternProtoDeclare", kw);
    attribute(d, "name", name.text);
    ProtoInfo info;
    interfaceList(d, false, info);
    scopes_.back().protos[std::string(name.text)] = info;
    const Token& t = lex_.peek();
    Token single{};
    if (t.kind == TokenKind::OpenBracket) {
      lex_.next();
      values(true, "MFString", "url", &single);
      expect(TokenKind::CloseBracket, "']' closing the EXTERNPROTO urls");
    } else if (t.kind == TokenKind::String) {
      values(false, "MFString", "url", &single);
    } else {
      fail(t, "expected the url (a string or [ strings ]) of EXTERNPROTO " + std::string(name.text));
    }
    attribute(d, "url", value_);
  }

  void parseRoute(xmlNode* parent) {
    const Token kw = lex_.next();
    const Token fromNode = word("the source node of ROUTE (node.field)");
    expect(TokenKind::Period, "'.' between node and field");
    const Token fromField = word("the source field of ROUTE");
    const Token to = word("TO");
    if (to.text != "TO") fail(to, "expected TO in ROUTE, found " + quoted(to));
    const Token toNode = word("the destination node of ROUTE (node.field)");
    expect(TokenKind::Period, "'.' between node and field");
    const Token toField = word("the destination field of ROUTE");
    xmlNode* r = element(parent, "ROUTE", kw);
    markValue(attribute(r, "fromNode", fromNode.text), fromNode, fromNode);
    attribute(r, "fromField", fromField.text);
    markValue(attribute(r, "toNode", toNode.text), toNode, toNode);
    attribute(r, "toField", toField.text);
  }

  void parseImport(xmlNode* parent) {
    const Token kw = lex_.next();
    const Token inlineDef = word("the Inline's DEF name after IMPORT");
    expect(TokenKind::Period, "'.' between the Inline and the exported name");
    const Token exported = word("the exported name");
    xmlNode* i = element(parent, "IMPORT", kw);
    attribute(i, "inlineDEF", inlineDef.text);
    attribute(i, "importedDEF", exported.text);
    if (lex_.peek().kind == TokenKind::Word && lex_.peek().text == "AS") {
      lex_.next();
      attribute(i, "AS", word("a name after AS").text);
    }
  }

  void parseExport(xmlNode* parent) {
    const Token kw = lex_.next();
    const Token local = word("a DEF name after EXPORT");
    xmlNode* e = element(parent, "EXPORT", kw);
    attribute(e, "localDEF", local.text);
    if (lex_.peek().kind == TokenKind::Word && lex_.peek().text == "AS") {
      lex_.next();
      attribute(e, "AS", word("a name after AS").text);
    }
  }
};

/// The first byte that is not UTF-8, or npos.
size_t invalidUtf8(std::string_view s) {
  size_t i = 0;
  while (i < s.size()) {
    // ASCII eight bytes at a time
    if (i + 8 <= s.size()) {
      uint64_t w;
      std::memcpy(&w, s.data() + i, 8);
      if (!(w & 0x8080808080808080ull)) {
        i += 8;
        continue;
      }
    }
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    int n = (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xe ? 2 : (c >> 3) == 0x1e ? 3 : -1;
    if (n < 0 || i + size_t(n) >= s.size() + 0 || (c == 0xc0 || c == 0xc1) || c > 0xf4) return i;
    for (int k = 1; k <= n; ++k)
      if (i + size_t(k) >= s.size() || (static_cast<unsigned char>(s[i + size_t(k)]) & 0xc0) != 0x80) return i;
    i += size_t(n) + 1;
  }
  return std::string_view::npos;
}

}  // namespace

XmlDocument readVrml(std::string text, const std::string& name, const XmlLimits& limits) {
  if (text.size() > limits.maxFileBytes)
    throw InputError(name, 0, 0, "file is larger than the limit of " + std::to_string(limits.maxFileBytes) + " bytes",
                     "limit");
  std::string_view body = text;
  if (body.rfind("\xef\xbb\xbf", 0) == 0) body.remove_prefix(3);  // a UTF-8 byte order mark
  if (const size_t bad = invalidUtf8(body); bad != std::string_view::npos) {
    const size_t at = bad + (text.size() - body.size());
    int line = 1;
    size_t lineStart = 0;
    for (size_t i = 0; i < at; ++i)
      if (text[i] == '\n') ++line, lineStart = i + 1;
    throw InputError(name, line, int(at - lineStart) + 1, "VRML: the text is not UTF-8 here", "vrml");
  }
  std::vector<SourceMark> marks;
  xmlDoc* doc = nullptr;
  {
    VrmlReader reader(body, name, limits);
    doc = reader.read(marks);
  }
  // Marks hold offsets in `body`; make them offsets in `text` (a BOM moves them by 3).
  const size_t shift = text.size() - body.size();
  if (shift)
    for (SourceMark& m : marks) m.offset += shift;
  return XmlDocument::adopt(doc, name, std::move(text), std::move(marks));
}

}  // namespace hanim::x3d
