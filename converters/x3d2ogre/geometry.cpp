// The X3D polygon nodes' index conventions (ISO/IEC 19775-1, 13.3 Rendering and 11.4 Geometry3D)
// turned into corner lists for the shared back end (geometry_builder.h). Each front end checks its
// indices here, so the back end only sees valid ones: a face with a bad coordinate index is
// skipped, a bad attribute index costs only that corner its attribute (a fallback value), an
// attribute whose index list has the wrong length is dropped — with a warning, never a throw.
#include "converters/x3d2ogre/geometry_builder.h"

#include <algorithm>

namespace hanim::x3d {

using detail::BuildInput;
using detail::Corner;
using detail::FaceList;
using detail::GeometryReporter;
using detail::NormalGeneration;

namespace {

std::string str(size_t v) { return std::to_string(v); }

// How one attribute (normal, texCoord, color) of an IndexedFaceSet is indexed.
class FaceSetAttribute {
 public:
  enum class Mode { None, VertexExplicit, VertexImplicit, FaceExplicit, FaceImplicit };

  /// `field` names the attribute's node ("normal"), `indexField` its index ("normalIndex").
  /// `usedCoordinates` is 1 + the largest valid coordIndex entry, `lastCorner` 1 + the position
  /// of the last coordIndex entry that is not -1, `faces` the number of faces.
  FaceSetAttribute(const char* field, const char* indexField, size_t arraySize, const std::vector<int32_t>& index,
                   bool perVertex, const std::vector<int32_t>& coordIndex, size_t usedCoordinates, size_t lastCorner,
                   size_t faces, GeometryReporter& report)
      : field_(field), indexField_(indexField), size_(arraySize), index_(index) {
    if (arraySize == 0) return;  // no such node: mode None
    const std::string dropped = std::string("; the ") + field + " is ignored";
    if (perVertex && !index.empty()) {
      if (index.size() < lastCorner) {
        report.warn("x3d.geometry.count", std::string(indexField) + " has " + str(index.size()) +
                                              " entries but coordIndex needs " + str(lastCorner) + dropped);
        return;
      }
      for (size_t p = 0; p < lastCorner; ++p)
        if ((coordIndex[p] == -1) != (index[p] == -1)) {
          report.warn("x3d.geometry.count", std::string(indexField) + " has its -1 face ends at other places than " +
                                                "coordIndex (first at position " + str(p) + ")" + dropped);
          return;
        }
      mode_ = Mode::VertexExplicit;
    } else if (perVertex) {
      if (arraySize < usedCoordinates) {
        report.warn("x3d.geometry.count", std::string(field) + " has " + str(arraySize) +
                                              " values but coordIndex uses " + str(usedCoordinates) +
                                              " coordinates and there is no " + indexField + dropped);
        return;
      }
      mode_ = Mode::VertexImplicit;
    } else if (!index.empty()) {
      if (index.size() < faces) {
        report.warn("x3d.geometry.count", std::string(indexField) + " has " + str(index.size()) + " entries for " +
                                              str(faces) + " faces (one per face, " +
                                              (std::string(field) == "color" ? "colorPerVertex" : "normalPerVertex") +
                                              " false)" + dropped);
        return;
      }
      mode_ = Mode::FaceExplicit;
    } else {
      if (arraySize < faces) {
        report.warn("x3d.geometry.count", std::string(field) + " has " + str(arraySize) + " values for " + str(faces) +
                                              " faces (one per face) and there is no " + indexField + dropped);
        return;
      }
      mode_ = Mode::FaceImplicit;
    }
  }

  bool present() const { return mode_ != Mode::None; }

  /// What a corner with a bad index gets (geometry_builder.cpp: Corner index -1).
  std::string fallback() const {
    const std::string f = field_;
    return f == "normal" ? "the face normal" : f == "texCoord" ? "texture coordinate (0, 0)" : "opaque white";
  }

  /// The attribute index of the corner at coordIndex position `p` of face number `face`, or -1
  /// after a warning when an explicit index is out of range.
  /// `first`: the face's first corner (a per-face index is warned about once per face).
  int32_t at(size_t p, int32_t coord, size_t face, bool first, GeometryReporter& report) const {
    int32_t i = -1;
    size_t pos = 0;
    switch (mode_) {
      case Mode::None:
        return -1;
      case Mode::VertexImplicit:
        return coord;
      case Mode::FaceImplicit:
        return static_cast<int32_t>(face);
      case Mode::VertexExplicit:
        i = index_[p], pos = p;
        break;
      case Mode::FaceExplicit:
        i = index_[face], pos = face;
        break;
    }
    if (i >= 0 && static_cast<size_t>(i) < size_) return i;
    if (mode_ == Mode::FaceExplicit && !first) return -1;
    // A bad attribute index costs the corner its attribute, not the face its place in the skin.
    report.warn("x3d.geometry.index", std::string(indexField_) + "[" + str(pos) + "] = " + std::to_string(i) +
                                          (i < 0 ? " is negative" : " is out of range (" + str(size_) + " values)") +
                                          "; face " + str(face) + " uses " + fallback() + " there");
    return -1;
  }

 private:
  const char* field_;
  const char* indexField_;
  size_t size_;
  const std::vector<int32_t>& index_;
  Mode mode_ = Mode::None;
};

// The attributes of a triangle-set node: always indexed like the coordinates (per vertex) or by
// triangle number (per face), no index fields of their own.
struct TriangleAttributes {
  const std::vector<glm::dvec3>* normals = nullptr;
  const std::vector<glm::dvec2>* uvs = nullptr;
  const std::vector<glm::dvec4>* colours = nullptr;
  bool normalPerVertex = true, colourPerVertex = true;
};

// A triangle of a triangle-set node: coordinate indices (already checked), its number among all
// the node's triangles (for per-face attributes) and the index position it came from.
struct SourceTriangle {
  int32_t v[3];
  uint32_t number;
  uint32_t source;
};

template <class T>
const std::vector<T>* checkedArray(const std::vector<T>& array, size_t needed, const char* field, const char* per,
                                   GeometryReporter& report) {
  if (array.empty()) return nullptr;
  if (array.size() >= needed) return &array;
  report.warn("x3d.geometry.count", std::string(field) + " has " + str(array.size()) + " values but " + str(needed) +
                                        " are needed (one per " + per + "); the " + field + " is ignored");
  return nullptr;
}

TriangleMesh buildTriangles(const std::vector<SourceTriangle>& tris, size_t triangleCount, size_t usedCoordinates,
                            const PolygonInput& in, GeometryReporter& report, const char* indexField) {
  std::vector<glm::dvec2> generatedUv;
  TriangleAttributes a;
  a.normalPerVertex = in.normalPerVertex;
  a.colourPerVertex = in.colorPerVertex;
  a.normals = in.normalPerVertex ? checkedArray(in.normals, usedCoordinates, "normal", "vertex", report)
                                 : checkedArray(in.normals, triangleCount, "normal", "triangle", report);
  a.uvs = checkedArray(in.texCoords, usedCoordinates, "texCoord", "vertex", report);
  if (!a.uvs && in.texCoords.empty() && in.generateTexCoords) {
    generatedUv = detail::defaultTexCoords(in.coords);
    a.uvs = &generatedUv;
  }
  a.colours = in.colorPerVertex ? checkedArray(in.colors, usedCoordinates, "color", "vertex", report)
                                : checkedArray(in.colors, triangleCount, "color", "triangle", report);
  FaceList faces;
  faces.corners.reserve(tris.size() * 3);
  for (const SourceTriangle& t : tris) {
    for (int k = 0; k < 3; ++k) {
      Corner c;
      c.coord = t.v[k];
      if (a.normals) c.normal = a.normalPerVertex ? t.v[k] : static_cast<int32_t>(t.number);
      if (a.uvs) c.uv = t.v[k];
      if (a.colours) c.colour = a.colourPerVertex ? t.v[k] : static_cast<int32_t>(t.number);
      faces.corners.push_back(c);
    }
    faces.endFace(t.source);
  }
  BuildInput b;
  b.coords = &in.coords;
  b.normals = a.normals;
  b.uvs = a.uvs;
  b.colours = a.colours;
  b.generation = in.normalPerVertex ? NormalGeneration::Smooth : NormalGeneration::Flat;
  b.ccw = in.ccw;
  b.faceWord = "triangle";
  b.indexField = indexField;
  return buildTriangleMesh(faces, b, report);
}

enum class Connectivity { Strip, Fan };

struct Run {
  uint32_t begin, end;  ///< positions in an index list
};

// The triangles of strips or fans given as runs of `index`; `ok[p]` says whether index[p] is a
// valid coordinate index. Per-face attributes count every triangle of every run in order.
TriangleMesh stripsOrFans(const PolygonInput& in, const std::vector<int32_t>& index, const std::vector<char>& ok,
                          const std::vector<Run>& runs, size_t usedCoordinates, Connectivity kind,
                          GeometryReporter& report, const char* indexField) {
  std::vector<SourceTriangle> tris;
  uint32_t number = 0;
  for (const Run& r : runs) {
    const size_t begin = r.begin, m = r.end - r.begin;
    for (size_t j = 0; j + 2 < m; ++j, ++number) {
      size_t q[3];
      if (kind == Connectivity::Fan) {
        q[0] = begin, q[1] = begin + j + 1, q[2] = begin + j + 2;
      } else if (j % 2 == 0) {
        q[0] = begin + j, q[1] = begin + j + 1, q[2] = begin + j + 2;
      } else {  // every other strip triangle is wound the other way round
        q[0] = begin + j + 1, q[1] = begin + j, q[2] = begin + j + 2;
      }
      if (!ok[q[0]] || !ok[q[1]] || !ok[q[2]]) continue;
      const int32_t a = index[q[0]], b = index[q[1]], c = index[q[2]];
      // repeated indices join strips on purpose ("degenerate stitching"): drop silently
      if (a == b || b == c || a == c) continue;
      tris.push_back({{a, b, c}, number, static_cast<uint32_t>(begin + j)});
    }
  }
  return buildTriangles(tris, number, usedCoordinates, in, report, indexField);
}

// IndexedTriangleStripSet / IndexedTriangleFanSet: runs of `index` between -1s.
TriangleMesh indexedStripsOrFans(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags,
                                 Connectivity kind) {
  GeometryReporter report(where, diags,
                          kind == Connectivity::Strip ? "IndexedTriangleStripSet" : "IndexedTriangleFanSet");
  const std::vector<int32_t>& index = in.coordIndex;
  std::vector<char> ok(index.size(), 0);
  std::vector<Run> runs;
  size_t used = 0, begin = 0;
  for (size_t p = 0; p <= index.size(); ++p) {
    if (p < index.size() && index[p] != -1) {
      const int32_t i = index[p];
      if (i >= 0 && static_cast<size_t>(i) < in.coords.size()) {
        ok[p] = 1;
        used = std::max(used, static_cast<size_t>(i) + 1);
      } else {
        report.warn("x3d.geometry.index",
                    "index[" + str(p) + "] = " + std::to_string(i) +
                        (i < 0 ? " is negative" : " is out of range (" + str(in.coords.size()) + " coordinates)") +
                        "; the triangles using it are skipped");
      }
      continue;
    }
    const size_t m = p - begin;
    if (m >= 3) runs.push_back({static_cast<uint32_t>(begin), static_cast<uint32_t>(p)});
    if (m > 0 && m < 3)
      report.warn("x3d.geometry.face", std::string(kind == Connectivity::Strip ? "strip" : "fan") +
                                           " at index position " + str(begin) + " has " + str(m) +
                                           " vertices (3 needed); skipped");
    begin = p + 1;
  }
  return stripsOrFans(in, index, ok, runs, used, kind, report, "index");
}

// TriangleStripSet / TriangleFanSet: consecutive runs of the coordinates, vertexCount long.
TriangleMesh countedStripsOrFans(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags,
                                 Connectivity kind) {
  const bool strip = kind == Connectivity::Strip;
  GeometryReporter report(where, diags, strip ? "TriangleStripSet" : "TriangleFanSet");
  const char* countField = strip ? "stripCount" : "fanCount";
  std::vector<int32_t> index(in.coords.size());
  for (size_t i = 0; i < index.size(); ++i) index[i] = static_cast<int32_t>(i);
  const std::vector<char> ok(index.size(), 1);
  std::vector<Run> runs;
  size_t begin = 0;
  for (size_t k = 0; k < in.vertexCount.size(); ++k) {
    const int32_t m = in.vertexCount[k];
    if (m < 3) {
      report.warn("x3d.geometry.face", std::string(countField) + "[" + str(k) + "] = " + std::to_string(m) +
                                           " (3 needed); " + (m > 0 ? "its coordinates are skipped" : "ignored"));
      if (m > 0) begin += static_cast<size_t>(m);
      continue;
    }
    if (begin + static_cast<size_t>(m) > index.size()) {
      report.warn("x3d.geometry.count", std::string(countField) + " adds up to more than the " + str(index.size()) +
                                            " coordinates (from " + countField + "[" + str(k) +
                                            "] on); the rest is ignored");
      break;
    }
    runs.push_back({static_cast<uint32_t>(begin), static_cast<uint32_t>(begin + m)});
    begin += static_cast<size_t>(m);
  }
  return stripsOrFans(in, index, ok, runs, runs.empty() ? 0 : runs.back().end, kind, report, "coord");
}

}  // namespace

TriangleMesh indexedFaceSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags) {
  GeometryReporter report(where, diags, "IndexedFaceSet");
  const std::vector<int32_t>& ci = in.coordIndex;

  // Faces are the non-empty runs between -1s (so "-1 -1" and a trailing -1 add none).
  std::vector<Run> runs;
  size_t usedCoordinates = 0, lastCorner = 0;
  {
    size_t begin = 0;
    for (size_t p = 0; p <= ci.size(); ++p) {
      if (p < ci.size() && ci[p] != -1) {
        lastCorner = p + 1;
        if (ci[p] >= 0 && static_cast<size_t>(ci[p]) < in.coords.size())
          usedCoordinates = std::max(usedCoordinates, static_cast<size_t>(ci[p]) + 1);
        continue;
      }
      if (p > begin) runs.push_back({static_cast<uint32_t>(begin), static_cast<uint32_t>(p)});
      begin = p + 1;
    }
  }
  const FaceSetAttribute normal("normal", "normalIndex", in.normals.size(), in.normalIndex, in.normalPerVertex, ci,
                                usedCoordinates, lastCorner, runs.size(), report);
  std::vector<glm::dvec2> generatedUv;
  const bool generateUv = in.texCoords.empty() && in.generateTexCoords && !in.coords.empty();
  if (generateUv) generatedUv = detail::defaultTexCoords(in.coords);
  static const std::vector<int32_t> kNoIndex;  // an lvalue: FaceSetAttribute keeps a reference
  const FaceSetAttribute texCoord("texCoord", "texCoordIndex", generateUv ? generatedUv.size() : in.texCoords.size(),
                                  generateUv ? kNoIndex : in.texCoordIndex, true, ci, usedCoordinates, lastCorner,
                                  runs.size(), report);
  const FaceSetAttribute colour("color", "colorIndex", in.colors.size(), in.colorIndex, in.colorPerVertex, ci,
                                usedCoordinates, lastCorner, runs.size(), report);

  FaceList faces;
  faces.corners.reserve(ci.size());
  for (size_t f = 0; f < runs.size(); ++f) {
    const Run r = runs[f];
    bool bad = false;
    for (uint32_t p = r.begin; p < r.end && !bad; ++p) {
      const int32_t c = ci[p];
      if (c >= 0 && static_cast<size_t>(c) < in.coords.size()) continue;
      report.warn("x3d.geometry.index", "coordIndex[" + str(p) + "] = " + std::to_string(c) +
                                            (c < 0 ? " is negative (only -1 ends a face)"
                                                   : " is out of range (" + str(in.coords.size()) + " coordinates)") +
                                            "; face " + str(f) + " skipped");
      bad = true;
    }
    if (bad) continue;
    if (r.end - r.begin < 3) {
      report.warn("x3d.geometry.face", "face " + str(f) + " (coordIndex position " + str(r.begin) + ") has " +
                                           str(r.end - r.begin) + " vertices (3 needed); skipped");
      continue;
    }
    for (uint32_t p = r.begin; p < r.end; ++p) {
      Corner k;
      k.coord = ci[p];
      k.normal = normal.at(p, k.coord, f, p == r.begin, report);
      k.uv = texCoord.at(p, k.coord, f, p == r.begin, report);
      k.colour = colour.at(p, k.coord, f, p == r.begin, report);
      faces.corners.push_back(k);
    }
    faces.endFace(r.begin);
  }
  BuildInput b;
  b.coords = &in.coords;
  b.normals = normal.present() ? &in.normals : nullptr;
  b.uvs = texCoord.present() ? (generateUv ? &generatedUv : &in.texCoords) : nullptr;
  b.colours = colour.present() ? &in.colors : nullptr;
  b.generation = in.normalPerVertex ? NormalGeneration::Crease : NormalGeneration::Flat;
  b.creaseAngle = in.creaseAngle;
  b.ccw = in.ccw;
  return buildTriangleMesh(faces, b, report);
}

TriangleMesh indexedTriangleSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags) {
  GeometryReporter report(where, diags, "IndexedTriangleSet");
  const std::vector<int32_t>& index = in.coordIndex;
  if (index.size() % 3)
    report.warn("x3d.geometry.count", "index has " + str(index.size()) + " entries, not a multiple of 3; the last " +
                                          str(index.size() % 3) + " are ignored");
  const size_t count = index.size() / 3;
  std::vector<SourceTriangle> tris;
  tris.reserve(count);
  size_t used = 0;
  for (size_t t = 0; t < count; ++t) {
    bool ok = true;
    for (size_t k = 0; k < 3; ++k) {
      const size_t p = 3 * t + k;
      const int32_t i = index[p];
      if (i >= 0 && static_cast<size_t>(i) < in.coords.size()) {
        used = std::max(used, static_cast<size_t>(i) + 1);
        continue;
      }
      report.warn("x3d.geometry.index", "index[" + str(p) + "] = " + std::to_string(i) +
                                            (i < 0 ? " is negative (IndexedTriangleSet has no -1 separators)"
                                                   : " is out of range (" + str(in.coords.size()) + " coordinates)") +
                                            "; triangle " + str(t) + " skipped");
      ok = false;
    }
    if (ok)
      tris.push_back(
          {{index[3 * t], index[3 * t + 1], index[3 * t + 2]}, static_cast<uint32_t>(t), static_cast<uint32_t>(3 * t)});
  }
  return buildTriangles(tris, count, used, in, report, "index");
}

TriangleMesh triangleSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags) {
  GeometryReporter report(where, diags, "TriangleSet");
  if (in.coords.size() % 3)
    report.warn("x3d.geometry.count", "coord has " + str(in.coords.size()) + " points, not a multiple of 3; the last " +
                                          str(in.coords.size() % 3) + " are ignored");
  const size_t count = in.coords.size() / 3;
  std::vector<SourceTriangle> tris(count);
  for (size_t t = 0; t < count; ++t) {
    const int32_t b = static_cast<int32_t>(3 * t);
    tris[t] = {{b, b + 1, b + 2}, static_cast<uint32_t>(t), static_cast<uint32_t>(3 * t)};
  }
  return buildTriangles(tris, count, 3 * count, in, report, "coord");
}

TriangleMesh indexedTriangleStripSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags) {
  return indexedStripsOrFans(in, where, diags, Connectivity::Strip);
}

TriangleMesh indexedTriangleFanSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags) {
  return indexedStripsOrFans(in, where, diags, Connectivity::Fan);
}

TriangleMesh triangleStripSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags) {
  return countedStripsOrFans(in, where, diags, Connectivity::Strip);
}

TriangleMesh triangleFanSet(const PolygonInput& in, const GeometryPlace& where, Diagnostics& diags) {
  return countedStripsOrFans(in, where, diags, Connectivity::Fan);
}

}  // namespace hanim::x3d
