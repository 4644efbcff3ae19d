#include "tests/converters/support/bvh_evaluator.h"

#include <glm/gtc/matrix_transform.hpp>

#include <sstream>
#include <stdexcept>

namespace hanim::test {

BvhEvaluator::BvhEvaluator(const std::string& text) {
  std::string spaced;
  for (char c : text) {
    if (c == '{' || c == '}') {
      spaced += ' ';
      spaced += c;
      spaced += ' ';
    } else {
      spaced += c;
    }
  }
  std::istringstream in(spaced);
  std::string w;
  auto next = [&] {
    if (!(in >> w)) throw std::runtime_error("BvhEvaluator: unexpected end");
    return w;
  };
  auto number = [&] { return std::stod(next()); };
  std::vector<int> stack;  // open joints; -2 marks an End Site
  if (next() != "HIERARCHY") throw std::runtime_error("BvhEvaluator: no HIERARCHY");
  while (next() != "MOTION") {
    if (w == "ROOT" || w == "JOINT") {
      Joint j;
      j.name = next();
      j.parent = stack.empty() ? -1 : stack.back();
      if (next() != "{") throw std::runtime_error("BvhEvaluator: no { after " + j.name);
      if (next() != "OFFSET") throw std::runtime_error("BvhEvaluator: no OFFSET in " + j.name);
      for (int a = 0; a < 3; ++a) j.offset[a] = number();
      stack.push_back(int(joints_.size()));
      joints_.push_back(j);
    } else if (w == "CHANNELS") {
      Joint& j = joints_.back();
      const int n = int(number());
      j.first = channels_;
      for (int k = 0; k < n; ++k) j.channels.push_back(next());
      channels_ += n;
    } else if (w == "End") {
      next();  // Site
      next();  // {
      next();  // OFFSET
      Site s;
      s.joint = stack.back();
      for (int a = 0; a < 3; ++a) s.offset[a] = number();
      sites_.push_back(s);
      stack.push_back(-2);
    } else if (w == "}") {
      stack.pop_back();
    } else {
      throw std::runtime_error("BvhEvaluator: unexpected '" + w + "'");
    }
  }
  next();  // Frames:
  frames_ = int(number());
  next();  // Frame
  next();  // Time:
  frameTime_ = number();
  double v;
  while (in >> v) values_.push_back(v);
  if (values_.size() != size_t(frames_) * size_t(channels_)) throw std::runtime_error("BvhEvaluator: value count");
}

int BvhEvaluator::find(const std::string& name) const {
  for (size_t j = 0; j < joints_.size(); ++j)
    if (joints_[j].name == name) return int(j);
  return -1;
}

std::vector<glm::dmat4> BvhEvaluator::matrices(int frame) const {
  std::vector<glm::dmat4> m(joints_.size());
  for (size_t j = 0; j < joints_.size(); ++j) {
    const Joint& jt = joints_[j];
    glm::dvec3 t = jt.offset;
    glm::dmat4 r(1.0);
    for (size_t k = 0; k < jt.channels.size(); ++k) {
      const double v = values_[size_t(frame) * size_t(channels_) + size_t(jt.first) + k];
      const std::string& c = jt.channels[k];
      const int axis = c[0] == 'X' ? 0 : c[0] == 'Y' ? 1 : 2;
      if (c.substr(1) == "position") {
        t[axis] = v;
      } else {
        glm::dvec3 a(0.0);
        a[axis] = 1.0;
        r = glm::rotate(r, glm::radians(v), a);
      }
    }
    const glm::dmat4 local = glm::translate(glm::dmat4(1.0), t) * r;
    m[j] = jt.parent >= 0 ? m[size_t(jt.parent)] * local : local;
  }
  return m;
}

std::vector<glm::dvec3> BvhEvaluator::jointPositions(int frame) const {
  std::vector<glm::dvec3> p;
  for (const glm::dmat4& m : matrices(frame)) p.push_back(glm::dvec3(m[3]));
  return p;
}

std::vector<glm::dvec3> BvhEvaluator::sitePositions(int frame) const {
  const std::vector<glm::dmat4> m = matrices(frame);
  std::vector<glm::dvec3> p;
  for (const Site& s : sites_) p.push_back(glm::dvec3(m[size_t(s.joint)] * glm::dvec4(s.offset, 1.0)));
  return p;
}

}  // namespace hanim::test
