// Linear blend skinning in the vertex shader of VTK's polydata mapper (VTK 9.1 OpenGL2).
//
// The geometry is uploaded once and never modified: bind-pose points, normals and texture
// coordinates, plus two 4-component point arrays, the bone indices and weights of each vertex
// (SkinningRig::packInfluences, the order CPU skinning sums them in). Per frame only the uniform
// array `hanimBones` changes: one mat4 per bone, the same skinning matrices the CPU path uses
// (skinningPalette: model-space pose x inverse bind), plus a last identity entry for unused slots;
// the figure keeps them in one buffer of that layout, which a PHA program's player writes
// straight into (AnimationSource::skinningMatrices).
// The vertex shader computes
//   M = w.x B[i.x] + w.y B[i.y] + w.z B[i.z] + w.w B[i.w],  v' = M v,  n' = normalise(mat3(M) n)
// and feeds v' and n' to VTK's own position and normal code, so lighting, texturing, the actor's
// placement matrix and the camera stay VTK's.
//
// Why the buffers stay: vtkOpenGLPolyDataMapper rebuilds its VBO/IBO when the input's, the
// property's, the texture's or its own MTime changes; a uniform value change only touches the
// vtkOpenGLUniforms object, and the shader is rebuilt only when the uniform *list* changes
// (vtkShaderProperty::GetShaderMTime). SkinnedMapper::bufferBuildTime() lets tests check it.
#pragma once

#include "viewer/cpu_skinning.h"

#include <vtkOpenGLPolyDataMapper.h>

#include <glm/glm.hpp>

#include <string>
#include <vector>

class vtkActor;
class vtkPolyData;
class vtkRenderWindow;

namespace hanim::viewer {

/// The figure's mapper: vtkOpenGLPolyDataMapper whose bounds can be set from outside, because
/// with GPU skinning the input's points stay in the bind pose while the drawn mesh moves (the
/// renderer's clipping range and frustum culling use these bounds).
class SkinnedMapper : public vtkOpenGLPolyDataMapper {
 public:
  static SkinnedMapper* New();
  vtkTypeMacro(SkinnedMapper, vtkOpenGLPolyDataMapper);

  /// Bounds reported instead of the input's (xmin, xmax, ymin, ymax, zmin, zmax, model space).
  /// Does not modify the mapper (that would rebuild its buffers).
  void setBoundsOverride(const double bounds[6]);
  void clearBoundsOverride() { overrideBounds_ = false; }
  double* GetBounds() override;
  void GetBounds(double bounds[6]) override;

  /// When the vertex and index buffers were last built (VTK's VBOBuildTime), for tests.
  vtkMTimeType bufferBuildTime() const { return this->VBOBuildTime.GetMTime(); }
  /// When the triangle shader program was last rebuilt, for tests.
  vtkMTimeType shaderBuildTime() const { return this->Primitives[PrimitiveTris].ShaderSourceTime.GetMTime(); }

  /// Draws as VTK does, then flushes (the next submesh's vertex work overlaps this one's
  /// rasterisation on a software OpenGL).
  void RenderPiece(vtkRenderer* ren, vtkActor* act) override;

 protected:
  SkinnedMapper() = default;

 private:
  bool overrideBounds_ = false;
  double bounds_[6] = {0, 0, 0, 0, 0, 0};
};

/// The bone indices / weights point-array names and the shader's attribute names.
inline constexpr const char* kBoneIndicesArray = "HanimBoneIndices";
inline constexpr const char* kBoneWeightsArray = "HanimBoneWeights";
/// Influences per vertex the shader blends (OGRE's OGRE_MAX_BLEND_WEIGHTS).
inline constexpr size_t kGpuInfluences = 4;

/// GL_MAX_VERTEX_UNIFORM_COMPONENTS of the window's context (renders the window once, which
/// creates the context). 0 when it cannot be read.
int maxVertexUniformComponents(vtkRenderWindow* window);

/// Bones the palette may hold within `maxComponents` vertex uniform components: 16 per bone, one
/// identity entry, and 1024 components left for VTK's own uniforms (matrices, lights, clipping).
int gpuBoneLimit(int maxComponents);

/// Adds the influence arrays to `polyData` (which draws `rig`'s geometry) and sets up `mapper`
/// and `actor` to skin in the shader with a palette of `bones` + 1 matrices. `normals`: the
/// polydata has point normals. Returns "" or why it cannot (more than 4 influences per vertex).
std::string configureGpuSkinning(const SkinningRig& rig, size_t bones, bool normals, vtkPolyData* polyData,
                                 SkinnedMapper* mapper, vtkActor* actor);

/// Sets the actor's `hanimBones` uniform from the uniform buffer `palette`: `bones` + 1
/// matrices, the last the identity (glm::mat4 is column-major, as glUniformMatrix4fv(...,
/// GL_FALSE, ...) and GLSL expect), handed to VTK as they are.
void uploadPalette(vtkActor* actor, const glm::mat4* palette, size_t bones);

}  // namespace hanim::viewer
