// One humanoid on screen: its model, the animation source that poses it, and the VTK objects
// that draw it (one vtkPolyData per submesh; submeshes on shared vertices share the skinned
// point and normal arrays, viewers.md §2: in-place updates + the arrays' Modified()).
#pragma once

#include "core/diagnostics.h"
#include "viewer/animation_source.h"
#include "viewer/cpu_skinning.h"
#include "viewer/model_loader.h"

#include <vtkSmartPointer.h>

#include <memory>
#include <string>
#include <vector>

class vtkActor;
class vtkFloatArray;
class vtkPoints;
class vtkRenderer;

namespace hanim::viewer {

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
  /// Skins every geometry with the matrices of the last pose() into the drawn arrays.
  void skin();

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
  /// Skinned vertex positions in world space (after placement), for tests and camera checks.
  std::vector<glm::vec3> worldVertices() const;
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
  ViewerModel model_;
  std::unique_ptr<AnimationSource> source_;
  std::vector<Transform> bindModel_, local_, poseModel_;
  std::vector<glm::mat4> palette_;
  std::vector<Skinned> geometries_;  // [0] = shared geometry when used
  std::vector<vtkSmartPointer<vtkActor>> actors_;
  glm::vec3 bindMin_{0.0f}, bindMax_{0.0f};
  glm::mat4 placement_{1.0f};
  bool overrideWarned_ = false;
};

}  // namespace hanim::viewer
