#include "pha/link_graph.h"

namespace hanim::pha {

LinkGraph::LinkGraph(const Program& p) : program(p) {
  for (uint32_t m = 0; m < p.modules.size(); ++m) {
    base.push_back(uint32_t(procOf.size()));
    for (uint32_t i = 0; i < p.modules[m].procedures.size(); ++i) procOf.emplace_back(m, i);
  }
  bodies.resize(procOf.size());
  for (uint32_t id = 0; id < procOf.size(); ++id) {
    bodies[id].steps = &proc(id).steps;
    bodies[id].proc = id;
  }
  dynamic.assign(procOf.size(), 0);
}

std::string LinkGraph::shownName(uint32_t body) const {
  const Body& b = bodies[body];
  std::string r = qualifiedName(b.proc);
  if (b.args == kNone) return r;
  r += "(";
  bool first = true;
  for (const auto& [name, value] : arguments[b.args]) {
    r += (first ? "" : ", ") + name + "=" + value.shown();
    first = false;
  }
  return r + ")";
}

Target LinkGraph::resolvedTarget(const Call& c) const {
  Target t;
  auto it = resolved.find(&c);
  if (it == resolved.end()) return t;
  t.callee = it->second;
  if (t.callee.kind == Callee::Procedure) t.body = procId(t.callee);
  return t;
}

namespace {

void collectCalls(const std::vector<Step>& steps, std::vector<const Call*>& out) {
  for (const Step& s : steps) {
    if (const Call* c = std::get_if<Call>(&s.item))
      out.push_back(c);
    else if (const ParallelStep* p = std::get_if<ParallelStep>(&s.item))
      for (const Sequence& b : p->branches) collectCalls(b.steps, out);
  }
}

}  // namespace

std::vector<const Call*> LinkGraph::callsOf(uint32_t body) const {
  std::vector<const Call*> r;
  collectCalls(*bodies[body].steps, r);
  return r;
}

}  // namespace hanim::pha
