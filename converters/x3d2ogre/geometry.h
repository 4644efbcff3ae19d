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
  /// Ignored on purpose: every polygon with more than 3 vertices is ear-clipped, because real
  /// files set convex=true on concave faces too, and ear clipping a convex polygon costs O(n)
  /// (docs/x3d-geometry.md §2).
  bool convex = true;
  /// Radians, >= 0; IndexedFaceSet only, used only when normals must be generated: faces sharing
  /// a coordinate are smoothed when the angle between their normals is <= creaseAngle (0 =
  /// faceted, >= pi = fully smooth). The triangle-set nodes have no creaseAngle in X3D: they
  /// generate smooth normals when normalPerVertex, flat ones otherwise.
  double creaseAngle = 0.0;
  /// X3D's default texture mapping for a textured shape without texCoord: when true and
  /// `texCoords` is empty, s runs 0..1 along the longest side of the coordinates' bounding box and
  /// t along the second longest (0..ratio of the two sides); ties prefer X, then Y, then Z.
  /// The caller sets it when the Shape has a texture. Default false: no uvs.
  bool generateTexCoords = false;
  /// TriangleStripSet stripCount / TriangleFanSet fanCount: vertices per strip or fan, taken from
  /// `coords` in order. Counts below 3 are skipped (with their vertices) with a warning; counts
  /// adding up to more than coords.size() are cut there. Unused by the other nodes.
  std::vector<int32_t> vertexCount;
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
  std::vector<glm::dvec3> normals;   ///< always filled (given, or generated with creaseAngle)
  std::vector<glm::dvec2> uvs;       ///< X3D (s, t), t pointing UP; OGRE wants v = 1 - t. Empty when
                                     ///< the node has no (usable) texture coordinates
  std::vector<glm::dvec4> colours;   ///< empty when the node has no colours
  std::vector<uint32_t> indices;     ///< 3 per triangle
  std::vector<int32_t> sourceCoord;  ///< per output vertex: index into the input coords (-1 for
                                     ///< primitives); skin weights follow it
};

/// IndexedFaceSet. Out-of-range or negative (other than -1) coordIndex entries, degenerate faces,
/// faces with fewer than 3 vertices: skipped with a warning in `diags`; a bad entry in
/// normalIndex/texCoordIndex/colorIndex: warning, the face stays and that corner gets the face
/// normal, uv (0, 0) or opaque white; attribute index lists of the wrong length: warning,
/// attribute dropped (normals are then generated). Never throws on bad indices. Warnings carry `where` and a
/// rule: x3d.geometry.index, .face, .degenerate, .count, .normal, .triangulation (the first 10 of
/// each, then one note with the number left out); see docs/x3d-geometry.md §7.
TriangleMesh indexedFaceSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags);
/// IndexedTriangleSet (coordIndex = index, 3 per triangle, no -1), TriangleSet (no index: 3
/// coords per triangle), IndexedTriangleStripSet (index with -1 between strips).
TriangleMesh indexedTriangleSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags);
TriangleMesh triangleSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags);
TriangleMesh indexedTriangleStripSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags);

/// Primitives, tessellated, centred at the origin, X3D defaults and axes (Cylinder/Cone along Y).
/// `segments` is the number of divisions around (and, for the sphere, half of it along); values
/// below 3 are taken as 3. Normals are per vertex (hard edges split), uvs follow X3D's primitive
/// texture mapping, sourceCoord is -1, colours are empty. A size, radius or height that is not
/// finite and > 0 gives an empty mesh (X3D requires > 0; the caller warns). Vertex/triangle
/// counts for S segments (docs/x3d-geometry.md §5): box 24/12; sphere (S/2-1)(S+1)+2S / S(S-2);
/// cylinder 4S+4 / 4S; cone 3S+2 / 2S (minus the parts switched off).
TriangleMesh box(glm::dvec3 size = {2, 2, 2});
TriangleMesh sphere(double radius = 1.0, int segments = 32);
TriangleMesh cylinder(double radius = 1.0, double height = 2.0, bool top = true, bool bottom = true, bool side = true,
                      int segments = 32);
TriangleMesh cone(double bottomRadius = 1.0, double height = 2.0, bool bottom = true, bool side = true,
                  int segments = 32);

/// Ear clipping of one simple polygon (possibly concave) given in 3-D: projects onto its best-fit
/// plane (Newell normal), returns triangles as indices into `polygon`, counter-clockwise about the
/// Newell normal. Returns fewer triangles than n-2 only for degenerate input (zero area: none;
/// a self-intersecting polygon whose forced ears had zero area: those are left out).
std::vector<uint32_t> earClip(const std::vector<glm::dvec3>& polygon);

/// earClip() with a report of how it went (for diagnostics).
struct PolygonTriangulation {
  std::vector<uint32_t> indices;  ///< 3 per triangle, into the polygon, CCW about `normal`
  glm::dvec3 normal{0.0};         ///< Newell normal (length = 2 * area for a planar polygon)
  bool degenerate = false;        ///< zero area: no triangles at all
  /// The work budget ran out (huge, badly concave polygon): the rest was fanned, which may
  /// overlap. Never happens below a few thousand vertices.
  bool fanFallback = false;
};
PolygonTriangulation triangulatePolygon(const std::vector<glm::dvec3>& polygon);

/// IndexedTriangleFanSet (index with -1 between fans), same conventions as the strip set.
TriangleMesh indexedTriangleFanSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags);
/// TriangleStripSet and TriangleFanSet: `coords` in order, cut by `vertexCount` (stripCount,
/// fanCount); per-vertex attributes are indexed like the coordinates, per-face ones by triangle.
TriangleMesh triangleStripSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags);
TriangleMesh triangleFanSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags);

}  // namespace hanim::x3d
