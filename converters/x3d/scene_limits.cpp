#include "converters/x3d/scene_limits.h"

#include "converters/x3d/scene.h"
#include "core/diagnostics.h"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace hanim::x3d {

namespace {

uint64_t add(uint64_t a, uint64_t b) { return a > UINT64_MAX - b ? UINT64_MAX : a + b; }

/// Expanded totals of one node's subtree (the node included), saturating.
struct Totals {
  uint64_t nodes = 0, joints = 0, vertices = 0;
};

bool isJoint(const Node& n) {
  return n.type == "HAnimJoint" || n.type == "Joint" || (n.fromProto && n.protoName == "Joint");
}

/// Vertices a node contributes: a third of the numbers of a Coordinate's `point` field (counted
/// without parsing), or an upper bound of what a primitive tessellates to at 24 segments
/// (converters/primitives.cpp: Box 24, Sphere 325, Cylinder 100, Cone 75).
uint64_t verticesOf(const Node& n) {
  if (n.type == "Box") return 24;
  if (n.type == "Sphere") return 400;
  if (n.type == "Cylinder") return 120;
  if (n.type == "Cone") return 90;
  if (n.type != "Coordinate" && n.type != "CoordinateDouble") return 0;
  const Field* f = n.field("point");
  if (!f) return 0;
  uint64_t numbers = 0;
  bool inNumber = false;
  for (char c : f->value) {
    const bool sep = c == ' ' || c == ',' || c == '\t' || c == '\n' || c == '\r';
    numbers += !sep && !inNumber;
    inNumber = !sep;
  }
  return numbers / 3;
}

/// A USE in a humanoid's joints/segments/sites/skinBindingCoords... lists names a node that is
/// already in the skeleton: a reference, not another copy to walk (hanim.md §3).
bool isReferenceList(const Node& child) {
  if (!child.use) return false;
  const std::string& cf = child.containerField;
  return cf == "joints" || cf == "segments" || cf == "sites" || cf == "viewpoints" || cf == "motions";
}

/// The children whose subtrees count: every child but the reference lists' USEs.
template <class F>
void forCounted(const Node& n, F&& f) {
  for (const Node* c : n.children)
    if (!isReferenceList(*c)) f(c->resolved());
}

}  // namespace

void checkExpansion(const Scene& scene, const ExpansionLimits& limits) {
  if (!scene.root) return;
  // Post-order over the DAG with an explicit stack; a node's totals are computed once, whatever
  // the number of USEs that name it. A USE's totals are its target's.
  std::unordered_map<const Node*, Totals> totals;
  struct Frame {
    const Node* node;
    size_t next;
  };
  std::vector<Frame> stack{{scene.root, 0}};
  std::unordered_set<const Node*> open{scene.root};  // on the stack: their totals are not known yet
  totals.reserve(1024);
  while (!stack.empty()) {
    Frame& f = stack.back();
    const Node* n = f.node;
    if (f.next < n->children.size()) {
      const Node* written = n->children[f.next++];
      if (isReferenceList(*written)) continue;
      const Node* c = written->resolved();
      if (!totals.count(c) && !open.count(c)) {
        open.insert(c);
        stack.push_back({c, 0});
      }
      continue;
    }
    Totals t{1, isJoint(*n) ? 1u : 0u, verticesOf(*n)};
    forCounted(*n, [&](const Node* child) {
      // A USE of an ancestor (the loader warns about it; consumers stop there) adds nothing.
      if (open.count(child)) return;
      const Totals& c = totals[child];
      t.nodes = add(t.nodes, c.nodes), t.joints = add(t.joints, c.joints), t.vertices = add(t.vertices, c.vertices);
    });
    totals[n] = t;
    open.erase(n);
    stack.pop_back();
  }
  const Totals& all = totals[scene.root];
  const char* what = nullptr;
  uint64_t limit = 0;
  uint64_t Totals::*member = nullptr;
  if (all.nodes > limits.maxNodes)
    what = "nodes", limit = limits.maxNodes, member = &Totals::nodes;
  else if (all.joints > limits.maxJoints)
    what = "joints", limit = limits.maxJoints, member = &Totals::joints;
  else if (all.vertices > limits.maxVertices)
    what = "vertices", limit = limits.maxVertices, member = &Totals::vertices;
  if (!what) return;
  // Walk down the largest subtree; the first USE on the way that alone crosses the limit is the
  // place to show.
  const Node* n = scene.root;
  const Node* culprit = nullptr;
  for (;;) {
    const Node* next = nullptr;
    for (const Node* c : n->children)
      if (!isReferenceList(*c) && (!next || totals[c->resolved()].*member > totals[next->resolved()].*member)) next = c;
    if (!next || totals[next->resolved()].*member <= limit) break;
    if (next->use) {
      culprit = next;
      break;
    }
    n = next;
  }
  auto count = [](uint64_t v) {
    return v == UINT64_MAX ? std::string("more than 18446744073709551614") : std::to_string(v);
  };
  if (culprit) {
    throw InputError(culprit->place.file, culprit->place.line, culprit->place.column,
                     "USE='" + culprit->use->def + "' repeats " + count(totals[culprit->use].*member) + " " + what +
                         " (DEF/USE expansion), over the limit of " + std::to_string(limit) +
                         " for the whole scene; nothing was expanded",
                     "limit");
  }
  const Place& p = scene.root->place;
  throw InputError(p.file, p.line, p.column,
                   "the scene has " + count(all.*member) + " " + what +
                       " once DEF/USE are expanded, over the limit of " + std::to_string(limit),
                   "limit");
}

}  // namespace hanim::x3d
