#include "viewer/figure.h"
#include "viewer/triangle_order.h"
#include "viewer/vertex_lighting.h"

#include "viewer/gpu_skinning.h"

#include <glm/gtc/matrix_transform.hpp>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkImageReader2.h>
#include <vtkImageReader2Factory.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <limits>

namespace fs = std::filesystem;

namespace hanim::viewer {

namespace {

vtkSmartPointer<vtkTexture> loadTexture(const ScriptMaterial& m, const std::vector<std::string>& dirs,
                                        Diagnostics& report) {
  const Material& mat = m.material;
  std::string path = (fs::path(m.scriptDir) / mat.texture).string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    const std::string found = findInDirs(fs::path(mat.texture).filename().string(), dirs);
    if (found.empty()) {
      report.warning(m.file, mat.line, 0,
                     "texture '" + mat.texture + "' of material '" + mat.name + "' not found; drawing its colour only",
                     "material.texture");
      return nullptr;
    }
    path = found;
  }
  vtkNew<vtkImageReader2Factory> factory;
  vtkSmartPointer<vtkImageReader2> reader;
  reader.TakeReference(factory->CreateImageReader2(path.c_str()));
  if (!reader) {
    report.warning(m.file, mat.line, 0, "texture '" + path + "' is not an image VTK can read; drawing the colour only",
                   "material.texture");
    return nullptr;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfPoints() == 0) {
    report.warning(m.file, mat.line, 0, "texture '" + path + "' could not be decoded; drawing the colour only",
                   "material.texture");
    return nullptr;
  }
  auto tex = vtkSmartPointer<vtkTexture>::New();
  tex->SetInputData(reader->GetOutput());
  tex->InterpolateOn();
  tex->RepeatOn();
  tex->MipmapOn();
  return tex;
}

void applyMaterial(vtkActor* actor, const ScriptMaterial* sm) {
  vtkProperty* p = actor->GetProperty();
  p->SetInterpolationToPhong();
  // OGRE's default `cull_hardware clockwise`: back faces are not drawn. Besides matching OGRE this
  // halves what llvmpipe rasterises and shades for a closed skin (bench/README.md).
  const CullHardware cull = sm ? sm->material.cullHardware : CullHardware::Clockwise;
  p->SetBackfaceCulling(cull == CullHardware::Clockwise);
  p->SetFrontfaceCulling(cull == CullHardware::Anticlockwise);
  if (!sm) {
    p->SetColor(0.75, 0.75, 0.75);
    p->SetAmbient(0.15);
    p->SetDiffuse(0.85);
    return;
  }
  const Material& m = sm->material;
  p->SetDiffuseColor(m.diffuse.r, m.diffuse.g, m.diffuse.b);
  p->SetAmbientColor(m.ambient.r, m.ambient.g, m.ambient.b);
  p->SetAmbient(0.15);
  p->SetDiffuse(0.85);
  const double spec = std::max({m.specular.r, m.specular.g, m.specular.b});
  p->SetSpecular(spec);
  p->SetSpecularColor(m.specular.r, m.specular.g, m.specular.b);
  p->SetSpecularPower(m.shininess > 0.0f ? m.shininess : 1.0);
  p->SetOpacity(std::clamp(double(m.alpha), 0.0, 1.0));
}

/// The submesh's triangles on the skinned arrays of its geometry, as one offsets/connectivity
/// pair (no per-cell insertion), in vertex-cache order when that is better: fewer vertices
/// skinned and lit again (triangle_order.h).
vtkSmartPointer<vtkPolyData> trianglesOf(const SubMesh& sm, size_t vertexCount, vtkPoints* points,
                                         vtkFloatArray* normals) {
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  if (normals) pd->GetPointData()->SetNormals(normals);
  const vtkIdType nt = vtkIdType(sm.indices.size() / 3);
  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfTuples(nt + 1);
  conn->SetNumberOfTuples(nt * 3);
  for (vtkIdType t = 0; t <= nt; ++t) offsets->SetValue(t, 3 * t);
  const std::vector<uint32_t> drawn = cacheFriendlyIndices(sm.indices, vertexCount);
  for (vtkIdType k = 0; k < nt * 3; ++k) conn->SetValue(k, vtkIdType(drawn[size_t(k)]));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, conn);
  pd->SetPolys(cells);
  return pd;
}

/// The texture of `mat` for geometry `g` drawn as `pd`, with the texture coordinates put on `pd`;
/// null (with a warning) when the material has none, the geometry has no UVs, or the image is
/// missing or unreadable.
vtkSmartPointer<vtkTexture> textureOf(const ScriptMaterial* mat, const std::string& matName, const Geometry& g,
                                      vtkPolyData* pd, const std::vector<std::string>& dirs,
                                      const std::string& meshFile, Diagnostics& report) {
  if (!mat || mat->material.texture.empty()) return nullptr;
  if (g.uvs.empty() || g.uvs[0].size() != g.vertexCount()) {
    report.warning(meshFile, 0, 0,
                   "material '" + matName + "' has a texture but the submesh has no texture coordinates",
                   "material.texture");
    return nullptr;
  }
  vtkSmartPointer<vtkTexture> tex = loadTexture(*mat, dirs, report);
  if (!tex) return nullptr;
  vtkNew<vtkFloatArray> tc;
  tc->SetNumberOfComponents(2);
  tc->SetName("TCoords");
  tc->SetNumberOfTuples(vtkIdType(g.vertexCount()));
  for (size_t v = 0; v < g.vertexCount(); ++v) {
    // OGRE's v points down, OpenGL's up
    tc->SetTypedComponent(vtkIdType(v), 0, g.uvs[0][v].x);
    tc->SetTypedComponent(vtkIdType(v), 1, 1.0f - g.uvs[0][v].y);
  }
  pd->GetPointData()->SetTCoords(tc);
  return tex;
}

}  // namespace

Figure::Figure(ViewerModel model, const std::string& materialOverride, Diagnostics& report) : model_(std::move(model)) {
  startInBindPose();
  const std::vector<int> geometryOfSubmesh = buildSkinnedGeometries();
  measureBindBounds();
  for (size_t i = 0; i < model_.mesh.submeshes.size(); ++i)
    addSubmesh(model_.mesh.submeshes[i], geometryOfSubmesh[i], materialOverride, report);
  reportInfluenceLimit(report);
  skin();
}

void Figure::startInBindPose() {
  const Skeleton& sk = skeleton();
  bindModel_ = sk.bindModel();
  local_ = sk.bindLocal();
  poseModel_ = bindModel_;
  palette_.assign(sk.bones.size() + 1, glm::mat4(1.0f));  // the uniform buffer: a matrix per bone, then the identity
  skinningPalette(bindModel_, poseModel_, palette_.data());
}

Figure::Skinned Figure::skinnedGeometry(const Geometry& g, const std::vector<BoneAssignment>& given) {
  const size_t boneCount = skeleton().bones.size();
  Skinned s;
  // OGRE keeps the 4 largest influences of a vertex and renormalises when it loads a mesh
  // (Mesh::_rationaliseBoneAssignments, OGRE_MAX_BLEND_WEIGHTS = 4); both skinning paths
  // draw that
  std::vector<uint32_t> count(g.vertexCount(), 0);
  bool over = false;
  for (const BoneAssignment& a : given)
    if (a.vertex < count.size() && ++count[a.vertex] > kGpuInfluences) over = true;
  if (over) {
    std::vector<BoneAssignment> limited = given;
    const WeightReport w = limitWeights(limited, g.vertexCount(), kGpuInfluences);
    overFour_ += w.verticesOverLimit;
    s.rig = SkinningRig(g, limited, boneCount);
  } else {
    s.rig = SkinningRig(g, given, boneCount);
  }
  s.points = vtkSmartPointer<vtkPoints>::New();
  s.points->SetDataTypeToFloat();
  s.points->SetNumberOfPoints(vtkIdType(g.vertexCount()));
  if (s.rig.hasNormals()) {
    s.normals = vtkSmartPointer<vtkFloatArray>::New();
    s.normals->SetNumberOfComponents(3);
    s.normals->SetName("Normals");
    s.normals->SetNumberOfTuples(vtkIdType(g.vertexCount()));
  }
  return s;
}

std::vector<int> Figure::buildSkinnedGeometries() {
  const Mesh& mesh = model_.mesh;
  int shared = -1;
  if (std::any_of(mesh.submeshes.begin(), mesh.submeshes.end(), [](const SubMesh& s) { return s.useSharedVertices; })) {
    shared = int(geometries_.size());
    geometries_.push_back(skinnedGeometry(mesh.shared, mesh.sharedAssignments));
  }
  std::vector<int> of;
  for (const SubMesh& sm : mesh.submeshes) {
    if (sm.useSharedVertices) {
      of.push_back(shared);
      continue;
    }
    of.push_back(int(geometries_.size()));
    geometries_.push_back(skinnedGeometry(sm.geometry, sm.assignments));
  }
  return of;
}

void Figure::measureBindBounds() {
  bindMin_ = glm::vec3(std::numeric_limits<float>::max());
  bindMax_ = glm::vec3(-std::numeric_limits<float>::max());
  for (const SubMesh& sm : model_.mesh.submeshes)
    for (const glm::vec3& p : model_.mesh.geometryOf(sm).positions) {
      bindMin_ = glm::min(bindMin_, p);
      bindMax_ = glm::max(bindMax_, p);
    }
  if (bindMin_.x > bindMax_.x) bindMin_ = bindMax_ = glm::vec3(0.0f);
}

const ScriptMaterial* Figure::materialOf(const SubMesh& sm, const std::string& materialOverride, std::string& name,
                                         Diagnostics& report) {
  name = materialOverride.empty() ? sm.material : materialOverride;
  const ScriptMaterial* mat = model_.materials.find(name);
  if (!mat && !materialOverride.empty() && model_.materials.find(sm.material)) {
    // R11.4 `material` names one the model's scripts lack: keep the submesh's own, say so once
    if (!overrideWarned_)
      report.warning(model_.meshFile, 0, 0,
                     "material '" + materialOverride + "' not found; drawing each submesh's own material",
                     "material.missing");
    overrideWarned_ = true;
    name = sm.material;
    mat = model_.materials.find(name);
  }
  if (!mat)
    report.warning(model_.meshFile, 0, 0, "material '" + name + "' not found in any .material file; drawn grey",
                   "material.missing");
  return mat;
}

void Figure::addSubmesh(const SubMesh& sm, int geometry, const std::string& materialOverride, Diagnostics& report) {
  const Geometry& g = model_.mesh.geometryOf(sm);
  Skinned& s = geometries_[size_t(geometry)];
  vtkSmartPointer<vtkPolyData> pd = trianglesOf(sm, g.vertexCount(), s.points, s.normals);
  std::string matName;
  const ScriptMaterial* mat = materialOf(sm, materialOverride, matName, report);
  const std::vector<std::string> dirs{fs::path(model_.meshFile).parent_path().string()};
  vtkSmartPointer<vtkTexture> tex = textureOf(mat, matName, g, pd, dirs, model_.meshFile, report);
  vtkNew<SkinnedMapper> mapper;
  mapper->SetInputData(pd);
  mapper->StaticOn();  // the pipeline never changes; only the arrays do (viewers.md §2)
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  applyMaterial(actor, mat);
  if (tex) actor->SetTexture(tex);
  actors_.push_back(actor);
  polyData_.push_back(pd);
  actorGeometry_.push_back(geometry);
}

void Figure::reportInfluenceLimit(Diagnostics& report) const {
  if (overFour_ == 0) return;
  report.note(model_.meshFile, 0, 0,
              std::to_string(overFour_) +
                  " vertices have more than 4 bone influences; drawn with their 4 largest, renormalised (as OGRE "
                  "loads them)",
              "R11.1");
}

std::string Figure::useGpuSkinning(int maxVertexUniformComponents) {
  if (mode_ == SkinningMode::Gpu) return {};
  const size_t bones = skeleton().bones.size();
  const int limit = gpuBoneLimit(maxVertexUniformComponents);
  if (bones > size_t(std::max(0, limit)))
    return std::to_string(bones) + " bones need " + std::to_string((bones + 1) * 16) +
           " vertex uniform components; this OpenGL allows " + std::to_string(maxVertexUniformComponents) +
           " (room for " + std::to_string(std::max(0, limit)) + " bones)";
  for (const Skinned& s : geometries_)
    if (s.rig.maxInfluences() > kGpuInfluences)
      return "a vertex has more than " + std::to_string(kGpuInfluences) + " bone influences";
  // bind pose into the drawn arrays once; from now on they never change
  for (Skinned& s : geometries_) {
    float* p = static_cast<float*>(s.points->GetVoidPointer(0));
    float* n = s.normals ? s.normals->GetPointer(0) : nullptr;
    std::vector<glm::mat4> none;
    s.rig.skin(none, p, n);  // an empty palette is the identity for every bone
    s.points->Modified();
    if (s.normals) s.normals->Modified();
  }
  for (size_t a = 0; a < actors_.size(); ++a) {
    const Skinned& s = geometries_[size_t(actorGeometry_[a])];
    auto* mapper = static_cast<SkinnedMapper*>(actors_[a]->GetMapper());
    const std::string why = configureGpuSkinning(s.rig, bones, bool(s.normals), polyData_[a], mapper, actors_[a]);
    if (!why.empty()) return why;  // cannot happen after the checks above
  }
  mode_ = SkinningMode::Gpu;
  skin();
  return {};
}

size_t Figure::useVertexLighting(int lights) {
  size_t lit = 0;
  for (const auto& a : actors_) lit += hanim::viewer::useVertexLighting(a, lights);
  return lit;
}

std::vector<SkinnedMapper*> Figure::mappers() const {
  std::vector<SkinnedMapper*> out;
  for (const auto& a : actors_) out.push_back(static_cast<SkinnedMapper*>(a->GetMapper()));
  return out;
}

Figure::~Figure() = default;

void Figure::pose(double t) {
  const Skeleton& sk = skeleton();
  if (source_ && source_->skinningMatrices(t, palette_.data(), poseModel_)) return;
  if (source_) {
    source_->pose(t, local_);
    if (local_.size() != sk.bones.size()) local_.resize(sk.bones.size());
    poseModel_ = sk.toModel(local_);
  } else {
    poseModel_ = bindModel_;
  }
  skinningPalette(bindModel_, poseModel_, palette_.data());
}

void Figure::skin() {
  if (mode_ == SkinningMode::Gpu) {
    const size_t bones = skeleton().bones.size();
    for (size_t a = 0; a < actors_.size(); ++a) {
      uploadPalette(actors_[a], palette_.data(), bones);
      glm::vec3 lo, hi;
      geometries_[size_t(actorGeometry_[a])].rig.skinnedBounds(palette_, lo, hi);
      if (lo.x > hi.x) lo = hi = glm::vec3(0.0f);
      const double b[6] = {lo.x, hi.x, lo.y, hi.y, lo.z, hi.z};
      static_cast<SkinnedMapper*>(actors_[a]->GetMapper())->setBoundsOverride(b);
    }
    return;
  }
  for (Skinned& s : geometries_) {
    float* p = static_cast<float*>(s.points->GetVoidPointer(0));
    float* n = s.normals ? s.normals->GetPointer(0) : nullptr;
    s.rig.skin(palette_, p, n);
    s.points->Modified();  // the VBO rebuild keys on the arrays' MTime (viewers.md §2)
    if (s.normals) s.normals->Modified();
  }
}

void Figure::setPlacement(double offsetX, double yawDeg, double pitchDeg) {
  const glm::vec3 c = 0.5f * (bindMin_ + bindMax_);
  glm::mat4 m(1.0f);
  m = glm::translate(m, glm::vec3(float(offsetX), 0.0f, 0.0f) + c);
  m = glm::rotate(m, glm::radians(float(yawDeg)), glm::vec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(float(pitchDeg)), glm::vec3(1, 0, 0));
  m = glm::translate(m, -c);
  placement_ = m;
  vtkNew<vtkMatrix4x4> vm;
  for (int r = 0; r < 4; ++r)
    for (int col = 0; col < 4; ++col) vm->SetElement(r, col, m[col][r]);
  for (auto& a : actors_) {
    a->SetUserMatrix(vm);
    a->Modified();
  }
}

void Figure::addTo(vtkRenderer* renderer) {
  for (auto& a : actors_) renderer->AddActor(a);
}

void Figure::setVisible(bool visible) {
  for (auto& a : actors_) a->SetVisibility(visible ? 1 : 0);
}

std::vector<glm::vec3> Figure::worldVertices() const {
  std::vector<glm::vec3> out;
  std::vector<float> skinned;
  for (const Skinned& s : geometries_) {
    const float* p = static_cast<const float*>(s.points->GetVoidPointer(0));
    if (mode_ == SkinningMode::Gpu) {  // the arrays hold the bind pose
      skinned.resize(3 * s.rig.vertexCount());
      s.rig.skin(palette_, skinned.data(), nullptr);
      p = skinned.data();
    }
    for (vtkIdType v = 0; v < s.points->GetNumberOfPoints(); ++v)
      out.push_back(glm::vec3(placement_ * glm::vec4(p[3 * v], p[3 * v + 1], p[3 * v + 2], 1.0f)));
  }
  return out;
}

void Figure::drawnBounds(glm::vec3& lo, glm::vec3& hi) const {
  lo = glm::vec3(std::numeric_limits<float>::max());
  hi = glm::vec3(-std::numeric_limits<float>::max());
  for (const auto& a : actors_) {
    double b[6];
    a->GetMapper()->GetBounds(b);
    lo = glm::min(lo, glm::vec3(float(b[0]), float(b[2]), float(b[4])));
    hi = glm::max(hi, glm::vec3(float(b[1]), float(b[3]), float(b[5])));
  }
}

glm::vec3 Figure::rootWorld() const {
  const Skeleton& sk = skeleton();
  for (size_t i = 0; i < sk.bones.size() && i < poseModel_.size(); ++i)
    if (sk.bones[i].parent < 0) return glm::vec3(placement_ * glm::vec4(poseModel_[i].translation, 1.0f));
  return glm::vec3(placement_[3]);
}

size_t Figure::vertexCount() const {
  size_t n = 0;
  for (const Skinned& s : geometries_) n += s.rig.vertexCount();
  return n;
}

}  // namespace hanim::viewer
