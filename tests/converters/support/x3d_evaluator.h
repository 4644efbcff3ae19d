// An independent X3D scene-graph evaluator for the converter tests: it reads the X3D file with
// libxml2 directly and evaluates the Transform/HAnimJoint stack, interpolators and ROUTEs (and
// HAnimMotion) with its own maths. It shares NO code with converters/ (only GLM), so a converter
// bug cannot hide behind the same bug here. Deliberately small: X3D-prefixed H-Anim nodes,
// DEF/USE, ROUTEs (through ScalarInterpolator time warps, in series), ExternProto/ProtoDeclare
// bodies that hold animation (BoxMan), HAnimMotion.
//
// Frame: positions are in the frame of the humanoid's parent (the HAnimHumanoid transform is
// applied, anything above it is not) — the frame of the converter's OGRE model space.
#pragma once

#include <glm/glm.hpp>

#include <string>
#include <utility>
#include <vector>

namespace hanim::test {

class X3dEvaluator {
 public:
  struct Joint {
    std::string name, def;
    int parent = -1;
  };
  struct ClipInfo {
    std::string name;   ///< the TimeSensor's DEF (or HAnimMotion name/DEF)
    double length = 0;  ///< seconds
  };

  /// Throws std::runtime_error when the file cannot be read or has no HAnimHumanoid.
  explicit X3dEvaluator(const std::string& path);
  ~X3dEvaluator();
  X3dEvaluator(const X3dEvaluator&) = delete;
  X3dEvaluator& operator=(const X3dEvaluator&) = delete;

  /// Joints in depth-first document order of the skeleton.
  const std::vector<Joint>& joints() const;
  const std::vector<ClipInfo>& clips() const;
  /// Pivot position (global matrix * center) of every joint at time t (seconds) of clip `clip`
  /// (-1 = the file's default pose).
  std::vector<glm::dvec3> jointPositions(int clip, double t) const;
  /// X3D skinning of the humanoid's skinCoord at time t: (1 - sum w) * H p + sum w_j G_j p.
  std::vector<glm::dvec3> skinPositions(int clip, double t) const;
  /// Per skinCoord point: (joint index, weight) as the file gives them (missing weight = 1).
  std::vector<std::vector<std::pair<int, double>>> skinWeights() const;
  /// Skin points in the default frame: H * p.
  std::vector<glm::dvec3> skinRest() const;
  /// Extent along Y of the default-pose joint pivots and skin points.
  double height() const;

  struct Impl;

 private:
  Impl* impl_;
};

}  // namespace hanim::test
