#include "converters/x3d2ogre/mesh_output.h"

#include "core/diagnostics.h"
#include "core/xml_document.h"

#include <cstring>
#include <vector>

namespace hanim::x3d {

namespace {

struct Checker {
  const std::string& name;
  mutable size_t placed = 0;  // placeholders checked where they belong
  [[noreturn]] void fail(const std::string& why) const { throw InputError(name, 0, 0, why, "xslt"); }

  std::vector<const xmlNode*> elements(const xmlNode* n, const char* tag) const {
    std::vector<const xmlNode*> out;
    for (const xmlNode* c = n->children; c; c = c->next)
      if (c->type == XML_ELEMENT_NODE && xmlStrEqual(c->name, reinterpret_cast<const xmlChar*>(tag))) out.push_back(c);
    return out;
  }
  const xmlNode* one(const xmlNode* n, const char* tag, const std::string& where) const {
    const auto v = elements(n, tag);
    if (v.size() != 1) fail(where + " needs exactly one <" + tag + "> (has " + std::to_string(v.size()) + ")");
    return v.front();
  }
  std::string attr(const xmlNode* n, const char* a, const std::string& fallback) const {
    return attribute(n, a).value_or(fallback);
  }
  /// The element must hold exactly one placeholder, of this kind and for submesh i, and nothing
  /// else (the list's elements replace it).
  void holds(const xmlNode* n, const Mesh& model, BulkPlaceholder::Kind kind, size_t i,
             const std::string& where) const {
    const BulkData data{nullptr, nullptr, &model};
    size_t found = 0;
    for (const xmlNode* c = n->children; c; c = c->next) {
      if (c->type == XML_TEXT_NODE && c->content) {
        for (const xmlChar* t = c->content; *t; ++t)
          if (!std::strchr(" \t\r\n", *t)) fail(where + " has text beside its list");
      } else if (isPlaceholder(c)) {
        const BulkPlaceholder p = readPlaceholder(c, data, name);
        if (p.kind != kind || p.a != i) fail(where + " holds the wrong list (<h:" + std::string(nodeName(c)) + ">)");
        ++found;
      } else if (c->type == XML_ELEMENT_NODE) {
        fail(where + " has an element <" + std::string(nodeName(c)) + "> beside its list");
      }
    }
    if (found != 1) fail(where + " needs its list placeholder exactly once (has " + std::to_string(found) + ")");
    ++placed;
  }
};

bool isTrue(const std::string& v) { return v == "true" || v == "1"; }

}  // namespace

Mesh readMeshOutput(const xmlDoc* result, const Mesh& model, const std::string& name) {
  Checker ck{name};
  const xmlNode* root = result ? xmlDocGetRootElement(const_cast<xmlDoc*>(result)) : nullptr;
  if (!root || nodeName(root) != "mesh")
    ck.fail("not an OGRE mesh: the root element is <" + std::string(root ? nodeName(root) : "") + ">");
  if (!ck.elements(root, "sharedgeometry").empty() || !ck.elements(root, "boneassignments").empty())
    ck.fail("shared geometry is not supported (each submesh has its own vertex buffer)");
  const auto subs = ck.elements(ck.one(root, "submeshes", "<mesh>"), "submesh");
  if (subs.size() != model.submeshes.size())
    ck.fail("<submeshes> has " + std::to_string(subs.size()) + " <submesh> elements; the model has " +
            std::to_string(model.submeshes.size()));
  Mesh m;
  for (size_t i = 0; i < subs.size(); ++i) {
    const xmlNode* s = subs[i];
    const SubMesh& src = model.submeshes[i];
    const Geometry& g = src.geometry;
    const std::string where = "submesh " + std::to_string(i);
    if (isTrue(ck.attr(s, "usesharedvertices", "false"))) ck.fail(where + ": shared vertices are not supported");
    const std::string op = ck.attr(s, "operationtype", "triangle_list");
    if (op != "triangle_list") ck.fail(where + ": operationtype '" + op + "' is not supported (only triangle_list)");
    if (g.vertexCount() > 65535 && !isTrue(ck.attr(s, "use32bitindexes", "false")))
      ck.fail(where + ": more than 65535 vertices need use32bitindexes=\"true\"");

    const auto faces = ck.elements(s, "faces");
    if (faces.size() > 1) ck.fail(where + " has more than one <faces>");
    if (!src.indices.empty() && faces.empty()) ck.fail(where + " has no <faces>");
    if (!faces.empty()) {
      if (ck.attr(faces[0], "count", std::to_string(src.indices.size() / 3)) != std::to_string(src.indices.size() / 3))
        ck.fail(where + ": <faces count> is not the number of triangles (" + std::to_string(src.indices.size() / 3) +
                ")");
      ck.holds(faces[0], model, BulkPlaceholder::Faces, i, where + " <faces>");
    }
    const xmlNode* geom = ck.one(s, "geometry", where);
    if (ck.attr(geom, "vertexcount", "") != std::to_string(g.vertexCount()))
      ck.fail(where + ": <geometry vertexcount> is not the number of vertices (" + std::to_string(g.vertexCount()) +
              ")");
    const xmlNode* vb = ck.one(geom, "vertexbuffer", where + " <geometry>");
    if (!isTrue(ck.attr(vb, "positions", "false"))) ck.fail(where + ": <vertexbuffer> without positions=\"true\"");
    if (isTrue(ck.attr(vb, "normals", "false")) != !g.normals.empty())
      ck.fail(where + ": <vertexbuffer normals> does not match the vertices");
    if (isTrue(ck.attr(vb, "colours_diffuse", "false")) != !g.colours.empty())
      ck.fail(where + ": <vertexbuffer colours_diffuse> does not match the vertices");
    const std::string uvsets = g.uvs.empty() ? "0" : "1";
    if (ck.attr(vb, "texture_coords", "0") != uvsets)
      ck.fail(where + ": <vertexbuffer texture_coords> is not " + uvsets);
    if (!g.uvs.empty() && ck.attr(vb, "texture_coord_dimensions_0", "float2") != "float2")
      ck.fail(where + ": texture coordinates are float2");
    ck.holds(vb, model, BulkPlaceholder::Vertices, i, where + " <vertexbuffer>");

    const auto bas = ck.elements(s, "boneassignments");
    if (bas.size() > 1) ck.fail(where + " has more than one <boneassignments>");
    if (!src.assignments.empty() && bas.empty()) ck.fail(where + " has no <boneassignments>");
    if (!bas.empty()) ck.holds(bas[0], model, BulkPlaceholder::BoneAssignments, i, where + " <boneassignments>");

    SubMesh sm;
    sm.material = ck.attr(s, "material", "");
    sm.geometry = g;
    sm.indices = src.indices;
    sm.assignments = src.assignments;
    m.submeshes.push_back(std::move(sm));
  }
  size_t all = 0;
  for (const xmlNode* n = root; n;) {
    if (isPlaceholder(n)) ++all;
    if (n->type == XML_ELEMENT_NODE && n->children && !isPlaceholder(n)) {
      n = n->children;
      continue;
    }
    while (n != root && !n->next) n = n->parent;
    if (n == root) break;
    n = n->next;
  }
  if (all != ck.placed)
    ck.fail("the output has a list placeholder outside <faces>, <vertexbuffer> or <boneassignments>");
  const auto links = ck.elements(root, "skeletonlink");
  if (links.size() > 1) ck.fail("<mesh> has more than one <skeletonlink>");
  if (!links.empty()) {
    const auto n = attribute(links[0], "name");
    if (!n) ck.fail("<skeletonlink> has no name");
    m.skeletonLink = *n;
  }
  return m;
}

}  // namespace hanim::x3d
