// Reading back the mesh stylesheet's output without re-parsing megabytes of vertices (issue 3,
// speed). The stylesheet maps the structure and places the placeholders of the vertex, face and
// bone assignment lists C++ writes (h:vertices, h:faces, h:bone-assignments; xslt_bulk.h). This
// reads the structure from the result tree, before the lists are spliced in — what core's readMeshXml would read:
// submesh materials, triangle_list, the skeleton link — and checks that each list sits where OGRE expects it and agrees
// with the attributes the stylesheet wrote (faces count, vertexcount, attribute flags), so an edited stylesheet that
// misplaces, drops or duplicates them is still an error, not a bad file.
#pragma once

#include "converters/x3d2ogre/xslt_bulk.h"
#include "core/mesh.h"

#include <libxml/tree.h>

#include <string>

namespace hanim::x3d {

/// The mesh the result tree `result` describes: submesh i's geometry, indices and assignments are
/// `model`'s (the tree holds their placeholders); materials and the skeleton link are the tree's. Throws
/// InputError(`name`, 0, 0, why, "xslt") when the tree is not an OGRE mesh that holds each submesh's list placeholders
/// once, in submesh order, inside <faces>, <vertexbuffer> and <boneassignments>.
Mesh readMeshOutput(const xmlDoc* result, const Mesh& model, const std::string& name);

}  // namespace hanim::x3d
