#include "converters/x3d2ogre/mesh_output.h"

#include "core/xml_document.h"

#include <cstring>
#include <set>

namespace hanim::x3d {

namespace {

/// `n` must hold exactly one placeholder <h:KIND submesh="S"/> and nothing else (its attributes
/// are checked by the caller).
void holds(const ResultTree& t, const xmlNode* n, const char* kind, size_t submesh) {
  size_t found = 0;
  for (const xmlNode* c = n->children; c; c = c->next) {
    if (c->type == XML_TEXT_NODE) {
      for (const xmlChar* x = c->content; x && *x; ++x)
        if (!std::strchr(" \t\r\n", *x)) t.fail(n, ResultTree::tag(n) + " holds text beside its list");
    } else if (c->type == XML_ELEMENT_NODE) {
      if (!ResultTree::isHanim(c) || xmlStrcmp(c->name, reinterpret_cast<const xmlChar*>(kind)) != 0)
        t.fail(c, ResultTree::tag(c) + " inside " + ResultTree::tag(n) + ": it holds only <h:" + kind + "/>");
      t.allowOnly(c, {"submesh"}, {}, {}, {});
      if (t.index(c, "submesh", size_t(-1), "submesh") != submesh)
        t.fail(c, "<h:" + std::string(kind) + "> names another submesh than its <submesh h:submesh=\"" +
                      std::to_string(submesh) + "\">");
      ++found;
    }
  }
  if (found != 1)
    t.fail(n, ResultTree::tag(n) + " holds exactly one <h:" + kind + " submesh=\"" + std::to_string(submesh) +
                  "\"/> (the converter writes the list)");
}

bool reservedMaterial(const std::string& n) {
  return n == "BaseWhite" || n == "BaseWhiteNoLighting" || n == "DefaultSettings";
}

}  // namespace

MeshMapping readMeshOutput(const ResultTree& t, const Mesh& model, const std::string& skeletonLink) {
  const xmlNode* root = t.root();
  if (ResultTree::isHanim(root) || nodeName(root) != "mesh")
    t.fail(root, "not an OGRE mesh: the root element is " + ResultTree::tag(root));
  t.allowOnly(root, {}, {}, {"submeshes", "skeletonlink"}, {});
  const xmlNode* subs = t.one(root, "submeshes");
  t.allowOnly(subs, {}, {}, {"submesh"}, {});
  MeshMapping m;
  m.materials.assign(model.submeshes.size(), {});
  std::set<std::string> names;
  for (const xmlNode* s : t.all(subs, "submesh")) {
    t.allowOnly(s, {"material", "usesharedvertices", "use32bitindexes", "operationtype"}, {"submesh"},
                {"faces", "geometry", "boneassignments"}, {});
    const size_t i = t.index(s, "submesh", model.submeshes.size(), "submesh in the normalised document", true);
    if (!m.materials[i].empty()) t.fail(s, "submesh " + std::to_string(i) + " is written twice");
    const SubMesh& src = model.submeshes[i];
    const Geometry& g = src.geometry;
    const std::string where = "submesh " + std::to_string(i);
    if (t.boolean(s, "usesharedvertices", false)) t.fail(s, where + ": shared vertices are not written");
    const std::string op = t.attrOr(s, "operationtype", "triangle_list");
    if (op != "triangle_list") t.fail(s, where + ": operationtype '" + op + "' is not written (only triangle_list)");
    if (t.boolean(s, "use32bitindexes", false) != (g.vertexCount() > 65535))
      t.fail(s, where + ": use32bitindexes must be " + (g.vertexCount() > 65535 ? "true" : "false") + " for " +
                    std::to_string(g.vertexCount()) + " vertices");

    const std::string name = t.attr(s, "material");
    if (name.empty() || name.find_first_of(" \t\r\n\"'{}") != std::string::npos)
      t.fail(s, where + ": material name '" + name +
                    "' cannot stand in an OGRE .material script (empty, or white space, quotes or braces)");
    if (reservedMaterial(name)) t.fail(s, where + ": '" + name + "' is one of OGRE's own materials");
    if (!names.insert(name).second) t.fail(s, where + ": a second submesh uses the material '" + name + "'");
    m.materials[i] = name;
    m.order.push_back(i);

    const xmlNode* faces = t.one(s, "faces");
    t.allowOnly(faces, {"count"}, {}, {}, {"faces"});
    if (t.attr(faces, "count") != std::to_string(src.indices.size() / 3))
      t.fail(faces,
             where + ": <faces count> is not the number of triangles (" + std::to_string(src.indices.size() / 3) + ")");
    holds(t, faces, "faces", i);
    const xmlNode* geom = t.one(s, "geometry");
    t.allowOnly(geom, {"vertexcount"}, {}, {"vertexbuffer"}, {});
    if (t.attr(geom, "vertexcount") != std::to_string(g.vertexCount()))
      t.fail(geom, where + ": <geometry vertexcount> is not the number of vertices (" +
                       std::to_string(g.vertexCount()) + ")");
    const xmlNode* vb = t.one(geom, "vertexbuffer");
    t.allowOnly(vb, {"positions", "normals", "colours_diffuse", "texture_coords", "texture_coord_dimensions_0"}, {}, {},
                {"vertices"});
    if (!t.boolean(vb, "positions", false)) t.fail(vb, where + ": <vertexbuffer> without positions=\"true\"");
    if (t.boolean(vb, "normals", false) != !g.normals.empty())
      t.fail(vb, where + ": <vertexbuffer normals> must be " + (g.normals.empty() ? "false" : "true"));
    if (t.boolean(vb, "colours_diffuse", false) != !g.colours.empty())
      t.fail(vb, where + ": <vertexbuffer colours_diffuse> must be " + (g.colours.empty() ? "false" : "true"));
    const std::string uvsets = std::to_string(g.uvs.size());
    if (t.attrOr(vb, "texture_coords", "0") != uvsets)
      t.fail(vb, where + ": <vertexbuffer texture_coords> must be " + uvsets);
    if (!g.uvs.empty() && t.attrOr(vb, "texture_coord_dimensions_0", "float2") != "float2")
      t.fail(vb, where + ": texture coordinates are float2");
    holds(t, vb, "vertices", i);
    const std::vector<xmlNode*> bas = t.all(s, "boneassignments");
    if (bas.size() > 1) t.fail(bas[1], where + " has more than one <boneassignments>");
    if (src.assignments.empty() != bas.empty())
      t.fail(s, where + (bas.empty() ? " needs <boneassignments>" : " has no bone assignments to write"));
    if (!bas.empty()) {
      t.allowOnly(bas[0], {}, {}, {}, {"bone-assignments"});
      holds(t, bas[0], "bone-assignments", i);
    }
  }
  for (size_t i = 0; i < m.materials.size(); ++i)
    if (m.materials[i].empty()) t.fail(subs, "submesh " + std::to_string(i) + " of the model is not written");
  const xmlNode* link = t.one(root, "skeletonlink");
  t.allowOnly(link, {"name"}, {}, {}, {});
  if (t.attr(link, "name") != skeletonLink)
    t.fail(link,
           "<skeletonlink name='" + t.attr(link, "name") + "'>: the skeleton is written as '" + skeletonLink + "'");
  return m;
}

}  // namespace hanim::x3d
