// Internal to the geometry conversion (x3d_geometry.h): the part shared by every X3D polygon
// node. The node front-ends (x3d_geometry.cpp) turn their index fields into a FaceList of
// corners that reference the input arrays; buildTriangleMesh() drops degenerate faces,
// triangulates polygons, resolves or generates normals and splits vertices where attributes
// differ. Not a public API.
#pragma once

#include "converters/x3d2ogre/geometry.h"

#include <map>
#include <string>

namespace hanim::x3d::detail {

/// Collects the warnings of one geometry node. The first kPerRule warnings of each rule are
/// written out; the rest are counted and summarised in one note by finish(), so a broken
/// 100k-face file gives a readable report rather than 100k lines.
class GeometryReporter {
 public:
  static constexpr size_t kPerRule = 10;
  GeometryReporter(const GeometryPlace& where, Diagnostics& diags, std::string node)
      : where_(where), diags_(diags), node_(std::move(node)) {}
  GeometryReporter(const GeometryReporter&) = delete;
  ~GeometryReporter() { finish(); }
  /// `message` is prefixed with the node type ("IndexedFaceSet: ").
  void warn(const std::string& rule, const std::string& message);
  /// Writes the "... more" notes (idempotent; the destructor calls it).
  void finish();

 private:
  const GeometryPlace& where_;
  Diagnostics& diags_;
  std::string node_;
  std::map<std::string, size_t> counts_;  // rule -> warnings seen (ordered: deterministic notes)
  bool finished_ = false;
};

/// One polygon corner: indices into the input arrays. -1 where the node has the attribute means
/// "bad index, use the fallback": the face normal, uv (0, 0), opaque white.
struct Corner {
  int32_t coord = -1;
  int32_t normal = -1;
  int32_t uv = -1;
  int32_t colour = -1;
};

/// Faces as runs of corners, in the node's order.
struct FaceList {
  std::vector<Corner> corners;
  std::vector<uint32_t> faceStart{0};  ///< face f is corners[faceStart[f], faceStart[f + 1])
  std::vector<uint32_t> faceSource;    ///< per face: position of its first index in the index field
  size_t faceCount() const { return faceStart.size() - 1; }
  void endFace(uint32_t source) {
    faceStart.push_back(static_cast<uint32_t>(corners.size()));
    faceSource.push_back(source);
  }
};

/// How normals are obtained when no normals are given.
enum class NormalGeneration {
  Crease,  ///< smooth across faces whose normals differ by <= creaseAngle (IndexedFaceSet)
  Smooth,  ///< one normal per coordinate (triangle sets with normalPerVertex)
  Flat,    ///< the face normal (normalPerVertex false)
};

struct BuildInput {
  const std::vector<glm::dvec3>* coords = nullptr;
  const std::vector<glm::dvec3>* normals = nullptr;  ///< nullptr: generate (Corner::normal unused)
  const std::vector<glm::dvec2>* uvs = nullptr;      ///< nullptr: no uvs
  const std::vector<glm::dvec4>* colours = nullptr;  ///< nullptr: no colours
  NormalGeneration generation = NormalGeneration::Crease;
  double creaseAngle = 0.0;
  bool ccw = true;
  const char* faceWord = "face";          ///< for messages: "face", "triangle"
  const char* indexField = "coordIndex";  ///< for messages: the field faceSource points into
};

/// The shared back end; every corner index must be in range or -1 (the front-ends check).
TriangleMesh buildTriangleMesh(const FaceList& faces, const BuildInput& in, GeometryReporter& report);

/// X3D's default IndexedFaceSet texture mapping from the coordinates' bounding box (one uv per
/// coordinate), see PolygonInput::generateTexCoords.
std::vector<glm::dvec2> defaultTexCoords(const std::vector<glm::dvec3>& coords);

}  // namespace hanim::x3d::detail
