// One humanoid on screen: its model, the animation source that poses it, and the VTK objects
// that draw it (one vtkPolyData per submesh; submeshes on shared vertices share the skinned
// point and normal arrays, viewers.md §2: in-place updates + the arrays' Modified()).
#pragma once

#include "core/diagnostics.h"
#include "viewer/animation_source.h"
#include "viewer/cpu_skinning.h"
#include "viewer/model_loader.h"
#include "viewer/skinning_mode.h"

#include <vtkSmartPointer.h>

#include <memory>
#include <string>
#include <vector>

class vtkActor;
class vtkFloatArray;
class vtkPoints;
class vtkPolyData;
class vtkRenderer;

namespace hanim::viewer {

class SkinnedMapper;

class Figure {
 public:
  /// Builds the drawing of `model` in its bind pose. `materialOverride` (R11.4 `material`; "" =
  /// none) replaces every submesh's material. Missing materials and textures are warnings in
  /// `report` (the submesh is drawn light grey / untextured); texture images are read with VTK's
  /// image readers (PNG, JPEG, BMP, TIFF, PNM, ... by content).
  Figure(ViewerModel model, const std::string& materialOverride, Diagnostics& report);
  ~Figure();
  Figure(const Figure&) = delete;
  Figure& operator=(const Figure&) = delete;

  const ViewerModel& model() const { return model_; }
  const Skeleton& skeleton() const { return model_.skeleton.skeleton; }

  /// The animation it plays (may be null: the figure stands in its bind pose).
  void setSource(std::unique_ptr<AnimationSource> source) { source_ = std::move(source); }
  AnimationSource* source() const { return source_.get(); }

  /// Samples and blends the pose at t (seconds) and turns it into skinning matrices.
  void pose(double t);
  /// Applies the matrices of the last pose(): CPU skinning into the drawn arrays, or (GPU
  /// skinning) the shader's bone matrices and the mappers' bounds.
  void skin();

  /// Switches to skinning in the vertex shader (gpu_skinning.h) when the model fits: at most
  /// gpuBoneLimit(maxVertexUniformComponents) bones. Returns "" when switched, else why not (the
  /// figure keeps CPU skinning). Call before the first render; there is no way back.
  std::string useGpuSkinning(int maxVertexUniformComponents);
  SkinningMode skinning() const { return mode_; }
  /// Lights the submeshes per vertex (vertex_lighting.h) for a renderer with `lights` directional
  /// lights; submeshes that cannot be (two-sided, unlit) keep VTK's per-fragment lighting. Call
  /// before the first render. Returns how many submeshes are lit per vertex.
  size_t useVertexLighting(int lights);
  /// Vertices that had more than 4 bone influences in the file; their 4 largest were kept and
  /// renormalised (as OGRE does when it loads a mesh) for both skinning paths.
  size_t verticesOverFourInfluences() const { return overFour_; }
  /// The mappers (one per submesh), for tests that check what VTK rebuilds.
  std::vector<SkinnedMapper*> mappers() const;

  /// Places the figure: `offsetX` metres along X (side by side), then turned by `yawDeg` about
  /// the vertical axis through its bind-pose centre and `pitchDeg` about the horizontal X axis
  /// through that centre (keys J/L, K/O).
  void setPlacement(double offsetX, double yawDeg, double pitchDeg);

  void addTo(vtkRenderer* renderer);
  /// Shows or hides the figure (tests render the scene without it to find its pixels).
  void setVisible(bool visible);
  /// Axis-aligned bounds of the bind-pose mesh in model space (before placement): min, max.
  glm::vec3 bindMin() const { return bindMin_; }
  glm::vec3 bindMax() const { return bindMax_; }
  /// The model-to-world matrix of setPlacement().
  const glm::mat4& placement() const { return placement_; }
  /// Skinned vertex positions in world space (after placement), for tests and camera checks
  /// (skinned on the CPU from the last pose() in GPU mode).
  std::vector<glm::vec3> worldVertices() const;
  /// The box the renderer is told the figure fills in model space (before placement): in GPU mode
  /// SkinningRig::skinnedBounds of the last pose, in CPU mode the skinned points' box.
  void drawnBounds(glm::vec3& lo, glm::vec3& hi) const;
  /// World position of the root bone (the first bone without parent) in the last pose; the
  /// camera follows it (root motion, pha-spec §8). The placement's origin when there are no bones.
  glm::vec3 rootWorld() const;
  size_t vertexCount() const;

 private:
  struct Skinned {
    SkinningRig rig;
    vtkSmartPointer<vtkPoints> points;
    vtkSmartPointer<vtkFloatArray> normals;
  };
  // The passes of the constructor, in order.
  /// Pose, model-space pose and skinning matrices of the bind pose.
  void startInBindPose();
  /// One Skinned per geometry (the shared one first, when a submesh uses it, then each submesh's
  /// own), with at most 4 influences per vertex; returns each submesh's index into geometries_.
  std::vector<int> buildSkinnedGeometries();
  Skinned skinnedGeometry(const Geometry& geometry, const std::vector<BoneAssignment>& assignments);
  /// bindMin_/bindMax_ over every submesh's vertices (0, 0 when there are none).
  void measureBindBounds();
  /// The actor of one submesh: its triangles, material, texture and mapper.
  void addSubmesh(const SubMesh& submesh, int geometry, const std::string& materialOverride, Diagnostics& report);
  /// The material a submesh is drawn with (the override, else its own; null = none found, with a
  /// warning); `name` gets the name looked up last.
  const ScriptMaterial* materialOf(const SubMesh& submesh, const std::string& materialOverride, std::string& name,
                                   Diagnostics& report);
  /// The note about vertices whose influences were cut to 4.
  void reportInfluenceLimit(Diagnostics& report) const;

  ViewerModel model_;
  std::unique_ptr<AnimationSource> source_;
  std::vector<Transform> bindModel_, local_, poseModel_;
  std::vector<glm::mat4> palette_;   // the uniform buffer: one skinning matrix per bone, then the identity
  std::vector<Skinned> geometries_;  // [0] = shared geometry when used
  std::vector<vtkSmartPointer<vtkActor>> actors_;
  std::vector<vtkSmartPointer<vtkPolyData>> polyData_;  // per actor
  std::vector<int> actorGeometry_;                      // per actor: index into geometries_
  SkinningMode mode_ = SkinningMode::Cpu;
  size_t overFour_ = 0;
  glm::vec3 bindMin_{0.0f}, bindMax_{0.0f};
  glm::mat4 placement_{1.0f};
  bool overrideWarned_ = false;
};

}  // namespace hanim::viewer
