// What the mesh stylesheet decided, read from its result tree (result_tree.h). The tree has the
// shape of an OGRE .mesh.xml:
//
//   <mesh>
//     <submeshes>
//       <submesh material="NAME" usesharedvertices="false" use32bitindexes="false|true"
//                operationtype="triangle_list" h:submesh="S">
//         <faces count="T"><h:faces submesh="S"/></faces>
//         <geometry vertexcount="V">
//           <vertexbuffer positions="true" normals="..." colours_diffuse="..." texture_coords="0|1"
//                         [texture_coord_dimensions_0="float2"]><h:vertices submesh="S"/></vertexbuffer>
//         </geometry>
//         <boneassignments><h:bone-assignments submesh="S"/></boneassignments>
//       </submesh>
//     </submeshes>
//     <skeletonlink name="BASE.skeleton"/>
//   </mesh>
//
// The stylesheet decides the material names and the submesh order. The lists and every number are
// the converter's: the attributes must match the model (S is the h:submesh of the normalised
// document), each list placeholder sits once where OGRE reads the list, and the skeleton link
// names the skeleton file written with the mesh. Material names must be usable in an OGRE
// .material script (non-empty, unique, no white space, quotes or braces, not one of OGRE's own
// BaseWhite, BaseWhiteNoLighting, DefaultSettings). Anything else is an error [xslt] at the
// stylesheet line.
#pragma once

#include "converters/x3d2ogre/result_tree.h"
#include "core/mesh.h"

#include <string>
#include <vector>

namespace hanim::x3d {

struct MeshMapping {
  std::vector<size_t> order;           ///< model submesh indices in the order the tree holds them
  std::vector<std::string> materials;  ///< per model submesh: the material name
};

/// Reads and checks the tree (its h:diagnostic elements already taken out) against `model`, whose
/// skeleton is written as `skeletonLink`. Throws InputError [xslt] at the stylesheet line.
MeshMapping readMeshOutput(const ResultTree& tree, const Mesh& model, const std::string& skeletonLink);

}  // namespace hanim::x3d
