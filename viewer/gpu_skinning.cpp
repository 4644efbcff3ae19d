#include "viewer/gpu_skinning.h"

#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkShaderProperty.h>
#include <vtkUniforms.h>
#include <vtk_glew.h>  // glFlush

#include <algorithm>

namespace hanim::viewer {

vtkStandardNewMacro(SkinnedMapper);

void SkinnedMapper::RenderPiece(vtkRenderer* ren, vtkActor* act) {
  Superclass::RenderPiece(ren, act);
  // Hand this submesh to the rasteriser now: Mesa llvmpipe then rasterises it on its worker
  // threads while this thread shades and bins the next one, instead of everything after the last
  // (about 1 ms of a three-figure frame on 2 cores, bench/README.md). A hardware driver just
  // submits its command buffer a little earlier.
  glFlush();
}

void SkinnedMapper::setBoundsOverride(const double bounds[6]) {
  std::copy(bounds, bounds + 6, bounds_);
  overrideBounds_ = true;
}

double* SkinnedMapper::GetBounds() {
  if (!overrideBounds_) return Superclass::GetBounds();
  std::copy(bounds_, bounds_ + 6, this->Bounds);
  return this->Bounds;
}

void SkinnedMapper::GetBounds(double bounds[6]) {
  const double* b = GetBounds();
  std::copy(b, b + 6, bounds);
}

int maxVertexUniformComponents(vtkRenderWindow* window) {
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!gl) return 0;
  window->Render();  // creates the context (the state object exists before it)
  if (!gl->GetState() || !gl->IsCurrent()) gl->MakeCurrent();
  int v = 0;
  constexpr unsigned kMaxVertexUniformComponents = 0x8B4A;  // GL_MAX_VERTEX_UNIFORM_COMPONENTS
  gl->GetState()->vtkglGetIntegerv(kMaxVertexUniformComponents, &v);
  return v;
}

int gpuBoneLimit(int maxComponents) { return std::max(0, (maxComponents - 1024) / 16 - 1); }

namespace {

// Declarations: the two influence attributes; VTK declares the uniform array itself at
// //VTK::CustomUniforms::Dec from the vtkUniforms list.
constexpr const char* kDeclarations =
    "//VTK::CustomUniforms::Dec\n"
    "in vec4 hanimBoneIndices;\n"
    "in vec4 hanimBoneWeights;\n";

// Runs first in main(): the blended matrix and the skinned position (and normal). The sum is
// written left to right, the order SkinningRig::skin() adds the weighted matrices in.
std::string skinCode(bool normals) {
  std::string s =
      "//VTK::CustomBegin::Impl\n"
      "  mat4 hanimSkin = hanimBoneWeights.x * hanimBones[int(hanimBoneIndices.x + 0.5)]\n"
      "    + hanimBoneWeights.y * hanimBones[int(hanimBoneIndices.y + 0.5)]\n"
      "    + hanimBoneWeights.z * hanimBones[int(hanimBoneIndices.z + 0.5)]\n"
      "    + hanimBoneWeights.w * hanimBones[int(hanimBoneIndices.w + 0.5)];\n"
      "  vec4 hanimVertexMC = hanimSkin * vertexMC;\n";
  // OGRE skins normals with the blended matrix's linear part, then normalises (cpu_skinning.h)
  if (normals) s += "  vec3 hanimNormalMC = normalize(mat3(hanimSkin) * normalMC);\n";
  return s;
}

}  // namespace

std::string configureGpuSkinning(const SkinningRig& rig, size_t bones, bool normals, vtkPolyData* polyData,
                                 SkinnedMapper* mapper, vtkActor* actor) {
  const size_t n = rig.vertexCount();
  vtkNew<vtkFloatArray> indices, weights;
  indices->SetName(kBoneIndicesArray);
  weights->SetName(kBoneWeightsArray);
  indices->SetNumberOfComponents(int(kGpuInfluences));
  weights->SetNumberOfComponents(int(kGpuInfluences));
  indices->SetNumberOfTuples(vtkIdType(n));
  weights->SetNumberOfTuples(vtkIdType(n));
  if (!rig.packInfluences(kGpuInfluences, uint16_t(bones), indices->GetPointer(0), weights->GetPointer(0)))
    return "a vertex has " + std::to_string(rig.maxInfluences()) + " bone influences; the shader blends at most " +
           std::to_string(kGpuInfluences);
  polyData->GetPointData()->AddArray(indices);
  polyData->GetPointData()->AddArray(weights);

  // the shader's vertexMC must be the model-space bind position the matrices apply to, not a
  // shifted/scaled copy
  mapper->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
  mapper->MapDataArrayToVertexAttribute("hanimBoneIndices", kBoneIndicesArray, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                        -1);
  mapper->MapDataArrayToVertexAttribute("hanimBoneWeights", kBoneWeightsArray, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                        -1);

  vtkShaderProperty* sp = actor->GetShaderProperty();
  // before VTK's own substitutions (tags kept, so VTK still fills them)
  sp->AddVertexShaderReplacement("//VTK::CustomUniforms::Dec", true, kDeclarations, false);
  sp->AddVertexShaderReplacement("//VTK::CustomBegin::Impl", true, skinCode(normals), false);
  // after them: VTK's position (and normal) code reads the skinned values
  sp->AddVertexShaderReplacement("MCVCMatrix * vertexMC", false, "MCVCMatrix * hanimVertexMC", true);
  sp->AddVertexShaderReplacement("MCDCMatrix * vertexMC", false, "MCDCMatrix * hanimVertexMC", true);
  if (normals) sp->AddVertexShaderReplacement("normalMatrix * normalMC", false, "normalMatrix * hanimNormalMC", true);
  // the uniform exists from the start (adding it later would change the uniform list and so
  // rebuild the shader once more)
  const std::vector<glm::mat4> identities(bones + 1, glm::mat4(1.0f));
  uploadPalette(actor, identities.data(), bones);
  return {};
}

void uploadPalette(vtkActor* actor, const glm::mat4* palette, size_t bones) {
  static_assert(sizeof(glm::mat4) == 16 * sizeof(float), "glm::mat4 is 16 contiguous floats, m[col][row]");
  // VTK copies the values (it does not write through the pointer)
  actor->GetShaderProperty()->GetVertexCustomUniforms()->SetUniformMatrix4x4v("hanimBones", int(bones + 1),
                                                                              const_cast<float*>(&palette[0][0][0]));
}

}  // namespace hanim::viewer
