// Reading back the mesh stylesheet's output without re-parsing megabytes of vertices (issue 3,
// speed). The stylesheet maps the structure and places the vertex, face and bone assignment lists
// that C++ wrote (h:vertices, h:faces, h:bone-assignments; converters/xslt_bulk.h). This reads the
// structure from the result tree — what core's readMeshXml would read: submesh materials,
// triangle_list, the skeleton link — and checks that each list sits where OGRE expects it and
// agrees with the attributes the stylesheet wrote (faces count, vertexcount, attribute flags), so an
// edited stylesheet that misplaces, drops or duplicates them is still an error, not a bad file.
#pragma once

#include "converters/xslt_bulk.h"
#include "core/mesh.h"

#include <libxml/tree.h>

#include <string>

namespace hanim::x3d {

/// The mesh the result tree `result` describes: submesh i's geometry, indices and assignments are
/// `model`'s (the tree holds exactly the texts in `produced` for them); materials and the skeleton
/// link are the tree's. Throws InputError(`name`, 0, 0, why, "xslt") when the tree is not an OGRE
/// mesh that holds each submesh's lists once, in submesh order, inside <faces>, <vertexbuffer>
/// and <boneassignments>.
Mesh readMeshOutput(const xmlDoc* result, const Mesh& model, const BulkProduced& produced, const std::string& name);

}  // namespace hanim::x3d
