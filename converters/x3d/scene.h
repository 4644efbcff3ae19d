// The X3D scene as read from a file (XML, ClassicVRML or VRML97 encoding, gzipped or not: the
// encoding is told by the content, scene_input.h): a generic node tree with DEF/USE resolved,
// ProtoInstances expanded into nodes of the proto's name, Inlines of local files loaded, ROUTEs
// collected, and the source place (file, line, column) of every node and field kept for
// diagnostics. Shared by the converter (x3d2ogre) and the validator (hanim-validate); the
// H-Anim view (humanoids, joints, segments, sites, skin, clips) is built on top of it
// (x3d_humanoid.h).
//
// Parsing is safe (core/xml_document.h: no network, no DTD or external entities). A ClassicVRML or
// VRML97 file is read into the tree its XML encoding would give (vrml_reader.h), so every node and
// field below is the same whatever the encoding; places are then lines and columns in the VRML text.
#pragma once

#include "converters/x3d/scene_input.h"
#include "converters/x3d/scene_limits.h"
#include "core/diagnostics.h"
#include "core/xml_document.h"

#include <glm/glm.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hanim::x3d {

/// Where something came from in the source.
struct Place {
  std::string file;
  int line = 0;
  int column = 0;
};

/// One field as written: an XML attribute, or a ProtoInstance <fieldValue>, or a proto default.
struct Field {
  std::string name;   ///< as written (e.g. "rotation", "set_rotation" only appears in ROUTEs)
  std::string value;  ///< raw text
  Place place;
  bool fromDefault = false;  ///< a ProtoDeclare/ExternProtoDeclare default, not written at the node
};

struct Node;

/// An IS/connect inside an expanded ProtoBody: field `nodeField` of the body node is the
/// instance's field `protoField` (values were copied in at expansion; events flow both ways).
struct IsConnect {
  std::string nodeField;
  std::string protoField;
  Node* instance = nullptr;  ///< the expanded ProtoInstance node
};

struct Node {
  /// Element name, or for an expanded ProtoInstance the proto name (e.g. "Joint", "Humanoid").
  std::string type;
  std::string def;              ///< DEF name ("" if none)
  std::string containerField;   ///< as written, else the default for `type` in its parent
  std::vector<Field> fields;    ///< attributes other than DEF/USE/containerField, in document order
  std::vector<Node*> children;  ///< child nodes in document order (a USE is its own Node, see `use`)
  Node* parent = nullptr;       ///< the node this one was written under (nullptr for the scene root)
  Node* use = nullptr;          ///< for a USE: the DEF'd node it names; nullptr otherwise
  bool fromProto = false;       ///< created by expanding a ProtoInstance
  std::string protoName;        ///< the ProtoDeclare/ExternProtoDeclare name when fromProto
  Place place;
  const xmlNode* element = nullptr;  ///< the source element (for byte-preserving edits; for VRML, the built one)
  /// IS/connect statements of this node when it lies in an expanded ProtoBody (else empty).
  std::vector<IsConnect> connects;
  /// 0 for the main file's scene; each ProtoBody expansion and each Inline'd file gets its own
  /// scope number (DEF names are only unique within one scope).
  int scope = 0;

  /// The node itself, or the DEF'd node for a USE.
  const Node* resolved() const { return use ? use : this; }
  /// The field named `name`, or nullptr.
  const Field* field(std::string_view name) const;
  /// Children (resolved through USE) whose containerField is `cf`.
  std::vector<const Node*> childrenIn(std::string_view cf) const;
};

/// ProtoBody nodes are kept as children of the expanded instance with this containerField (not an
/// X3D field; the instance's own fieldValue nodes keep their field names).
inline constexpr const char* kProtoBodyField = "ProtoBody";

struct Route {
  std::string fromNode, fromField, toNode, toField;  ///< as written (DEF names, field names)
  Place place;
  /// The nodes the DEF names resolve to in the ROUTE's own scope (nullptr when unknown: a warning
  /// "x3d.route" was given and the route should be ignored).
  const Node* from = nullptr;
  const Node* to = nullptr;
  int scope = 0;  ///< Node::scope of the ROUTE (0 = the main file)
};

/// Options for loading.
struct LoadOptions {
  XmlLimits limits;
  bool loadInlines = true;          ///< load <Inline url> of local files (relative URLs)
  bool resolveExternProtos = true;  ///< read ExternProtoDeclare targets that are local files
  int maxInlineDepth = 8;
  /// Refuse scenes whose DEF/USE expansion is too large (scene_limits.h), before anything walks it.
  /// The node limit also bounds the nodes made while the scene is read, prototype bodies included.
  ExpansionLimits expansion;
  /// Inline and ExternProto files must lie inside this folder once symlinks are resolved
  /// (docs/reliability.md); others are a warning "x3d.path" and are not read. "" = the main file's folder.
  std::string confineTo;
};

/// The folder part of a path: "a/b.x3d" -> "a", "b.x3d" -> ".", "/b.x3d" -> "/".
std::string dirOf(const std::string& path);

/// True when `path` exists and, symlinks resolved, lies inside `folder` (also resolved).
bool insideFolder(const std::string& path, const std::string& folder);

/// A loaded scene. Owns every node (including those of Inline'd files).
class Scene {
 public:
  /// Loads an X3D file in any encoding (XML, ClassicVRML, VRML97; gzipped or not, told by the
  /// content). Throws InputError for files that cannot be read or are not X3D at all (rule "io",
  /// "xml", "vrml", "format", "x3d", "limit"); recoverable problems (unknown USE, missing Inline,
  /// bad ROUTE) go to `diagnostics` as warnings/errors with their place.
  static std::unique_ptr<Scene> load(const std::string& path, const LoadOptions& options = {});
  static std::unique_ptr<Scene> loadMemory(std::string_view text, const std::string& name,
                                           const LoadOptions& options = {});

  const std::string& file() const { return file_; }
  Encoding encoding = Encoding::Xml;                    ///< of the main file
  bool gzipped = false;                                 ///< the main file was gzip
  std::string version;                                  ///< <X3D version> ("" for VRML97)
  std::string profile;                                  ///< <X3D profile>
  std::vector<std::pair<std::string, int>> components;  ///< <component name level>
  Node* root = nullptr;                                 ///< the <Scene> element's node
  std::vector<Route> routes;
  std::map<std::string, Node*> defs;  ///< DEF name -> node (scope: the main file; Inline/proto scopes are separate)
  Diagnostics diagnostics;
  XmlDocument document;  ///< the main file's tree (XML encoding; built from the text for VRML, text() is the VRML)

  /// Every node in document order (depth first, USE nodes included, each expanded proto once).
  std::vector<const Node*> allNodes() const;
  /// A new node owned by the scene.
  Node* make();

 private:
  std::string file_;
  std::vector<std::unique_ptr<Node>> arena_;
  std::vector<std::unique_ptr<XmlDocument>> inlined_;  ///< Inline'd and ExternProto files
  friend class SceneLoader;
};

// Typed field parsing. Each throws InputError (rule "x3d.number") with the field's place on text
// that is not a list of finite numbers of the right arity; NaN/inf are errors.
double parseSFFloat(const Field& f);
int parseSFInt32(const Field& f);
bool parseSFBool(const Field& f);
glm::dvec3 parseSFVec3f(const Field& f);
glm::dvec2 parseSFVec2f(const Field& f);
glm::dvec4 parseSFRotation(const Field& f);  ///< x y z angle
std::vector<double> parseMFFloat(const Field& f);
std::vector<int32_t> parseMFInt32(const Field& f);
std::vector<glm::dvec3> parseMFVec3f(const Field& f);
std::vector<glm::dvec2> parseMFVec2f(const Field& f);
std::vector<glm::dvec4> parseMFRotation(const Field& f);
std::vector<glm::dvec4> parseMFColor(const Field& f, int components);  ///< 3 (Color) or 4 (ColorRGBA), alpha 1 for 3
std::vector<std::string> parseMFString(const Field& f);                ///< "a" "b" quoting; a bare word is one string

}  // namespace hanim::x3d
