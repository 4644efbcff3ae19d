// X3D geometry nodes -> indexed triangle lists with split vertices (one output vertex per distinct
// combination of coordinate, normal, texture coordinate and colour). Pure C++, no XML: the
// caller (x3d2ogre) reads the fields and passes them in. Units as in X3D (metres, radians).
#pragma once

#include "core/diagnostics.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hanim::x3d {

/// A geometry node's attributes after DEF/USE resolution (IndexedFaceSet naming; the other node
/// types use the subset they have).
struct PolygonInput {
  std::vector<glm::dvec3> coords;
  std::vector<int32_t> coordIndex;  ///< faces separated by -1 (a missing final -1 is accepted)
  std::vector<glm::dvec3> normals;
  std::vector<int32_t> normalIndex;  ///< empty: use coordIndex (per vertex) or face order (per face)
  bool normalPerVertex = true;
  std::vector<glm::dvec2> texCoords;
  std::vector<int32_t> texCoordIndex;  ///< empty: use coordIndex
  std::vector<glm::dvec4> colors;      ///< RGBA
  std::vector<int32_t> colorIndex;
  bool colorPerVertex = true;
  bool ccw = true;
  bool convex = true;        ///< false: polygons are ear-clipped
  double creaseAngle = 0.0;  ///< radians; used only when normals must be generated
};

/// Where a call came from, for diagnostics (file, line, column of the geometry node).
struct GeometryPlace {
  std::string file;
  int line = 0;
  int column = 0;
};

/// Triangles with per-vertex attributes. Winding is counter-clockwise seen from the front (the
/// side the normals point to), whatever `ccw` said.
struct TriangleMesh {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> normals;  ///< always filled (given, or generated with creaseAngle)
  std::vector<glm::dvec2> uvs;      ///< empty when the node has no texture coordinates
  std::vector<glm::dvec4> colours;  ///< empty when the node has no colours
  std::vector<uint32_t> indices;    ///< 3 per triangle
  std::vector<int32_t> sourceCoord; ///< per output vertex: index into the input coords (-1 for
                                    ///< primitives); skin weights follow it
};

/// IndexedFaceSet. Out-of-range or negative (other than -1) indices, degenerate faces, faces with
/// fewer than 3 vertices: skipped with a warning in `diags`; attribute index lists of the wrong
/// length: warning, attribute dropped. Never throws on bad indices.
TriangleMesh indexedFaceSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags);
/// IndexedTriangleSet (coordIndex = index, 3 per triangle, no -1), TriangleSet (no index: 3
/// coords per triangle), IndexedTriangleStripSet (index with -1 between strips).
TriangleMesh indexedTriangleSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags);
TriangleMesh triangleSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags);
TriangleMesh indexedTriangleStripSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags);

/// Primitives, tessellated, centred at the origin, X3D defaults and axes (Cylinder/Cone along Y).
/// `segments` is the number of divisions around (and, for the sphere, half of it along).
TriangleMesh box(glm::dvec3 size = {2, 2, 2});
TriangleMesh sphere(double radius = 1.0, int segments = 32);
TriangleMesh cylinder(double radius = 1.0, double height = 2.0, bool top = true, bool bottom = true, bool side = true, int segments = 32);
TriangleMesh cone(double bottomRadius = 1.0, double height = 2.0, bool bottom = true, bool side = true, int segments = 32);

/// Ear clipping of one simple polygon (possibly concave) given in 3-D: projects onto its best-fit
/// plane (Newell normal), returns triangles as indices into `polygon`, counter-clockwise about the
/// Newell normal. Returns fewer triangles than n-2 only for degenerate input.
std::vector<uint32_t> earClip(const std::vector<glm::dvec3>& polygon);

}  // namespace hanim::x3d
