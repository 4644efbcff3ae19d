#include "core/skeleton.h"

#include <unordered_set>

namespace hanim {

int Skeleton::find(std::string_view name) const {
  for (size_t i = 0; i < bones.size(); ++i)
    if (bones[i].name == name) return int(i);
  return -1;
}

std::string Skeleton::validate() const {
  std::unordered_set<std::string> names;
  for (size_t i = 0; i < bones.size(); ++i) {
    const Bone& b = bones[i];
    if (b.name.empty()) return "bone " + std::to_string(i) + " has no name";
    if (!names.insert(b.name).second) return "two bones are named '" + b.name + "'";
    if (b.parent < -1 || b.parent >= int(bones.size()))
      return "bone '" + b.name + "' has parent index " + std::to_string(b.parent) + " out of range";
  }
  for (size_t i = 0; i < bones.size(); ++i) {
    size_t steps = 0;
    for (int p = bones[i].parent; p >= 0; p = bones[size_t(p)].parent)
      if (++steps > bones.size()) return "bone '" + bones[i].name + "' is its own ancestor";
  }
  return {};
}

std::vector<int> Skeleton::order() const {
  std::vector<std::vector<int>> children(bones.size());
  std::vector<int> out;
  out.reserve(bones.size());
  for (size_t i = 0; i < bones.size(); ++i)
    if (bones[i].parent >= 0) children[size_t(bones[i].parent)].push_back(int(i));
  for (size_t i = 0; i < bones.size(); ++i)
    if (bones[i].parent < 0) out.push_back(int(i));
  for (size_t k = 0; k < out.size(); ++k)  // breadth first: parents always before children
    for (int c : children[size_t(out[k])]) out.push_back(c);
  return out;
}

std::vector<Transform> Skeleton::bindLocal() const {
  std::vector<Transform> r;
  r.reserve(bones.size());
  for (const Bone& b : bones) r.push_back(b.bind);
  return r;
}

std::vector<Transform> Skeleton::toModel(const std::vector<Transform>& local) const {
  std::vector<Transform> model(bones.size());
  for (int i : order()) {
    const Bone& b = bones[size_t(i)];
    model[size_t(i)] = b.parent < 0 ? local[size_t(i)] : compose(model[size_t(b.parent)], local[size_t(i)]);
  }
  return model;
}

std::vector<Transform> Skeleton::bindModel() const { return toModel(bindLocal()); }

}  // namespace hanim
