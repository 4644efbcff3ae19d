// An independent BVH evaluator for the bvh2hanim tests: its own tokeniser (whitespace separated
// words, braces) and its own maths (4x4 matrices, glm::rotate per channel in the order written),
// sharing no code with converters/bvh. World positions of every joint and End Site per frame, in
// the file's units and axes: M(joint) = M(parent) * T(offset, or the position channels in its
// place) * R(first rotation channel) * R(second) * R(third).
#pragma once

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace hanim::test {

class BvhEvaluator {
 public:
  struct Joint {
    std::string name;
    int parent = -1;
    glm::dvec3 offset{0.0};
    std::vector<std::string> channels;  ///< "Xposition", "Zrotation", ...
    int first = 0;                      ///< its first value in a frame
  };
  struct Site {
    int joint = 0;
    glm::dvec3 offset{0.0};
  };

  /// Throws std::runtime_error on anything it does not understand.
  explicit BvhEvaluator(const std::string& text);

  const std::vector<Joint>& joints() const { return joints_; }
  const std::vector<Site>& sites() const { return sites_; }
  int frames() const { return frames_; }
  double frameTime() const { return frameTime_; }
  int find(const std::string& name) const;

  /// World positions of the joints (in file order) in `frame`.
  std::vector<glm::dvec3> jointPositions(int frame) const;
  /// World positions of the End Sites (in file order) in `frame`.
  std::vector<glm::dvec3> sitePositions(int frame) const;

 private:
  std::vector<glm::dmat4> matrices(int frame) const;
  std::vector<Joint> joints_;
  std::vector<Site> sites_;
  int frames_ = 0, channels_ = 0;
  double frameTime_ = 0.0;
  std::vector<double> values_;
};

}  // namespace hanim::test
