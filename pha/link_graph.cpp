#include "pha/link_graph.h"

#include <algorithm>

namespace hanim::pha {

LinkGraph::LinkGraph(const Program& p) : program(p) {
  for (uint32_t m = 0; m < p.modules.size(); ++m) {
    base.push_back(uint32_t(procOf.size()));
    for (uint32_t i = 0; i < p.modules[m].procedures.size(); ++i) procOf.emplace_back(m, i);
  }
  bodies.resize(procOf.size());
  for (uint32_t id = 0; id < procOf.size(); ++id) bodies[id].proc = id;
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

uint32_t LinkGraph::newLinked() {
  linked.emplace_back();
  return uint32_t(linked.size() - 1);
}

void LinkGraph::finishLinked(uint32_t index) {
  LinkedBody& b = linked[index];
  double s = 0;
  for (uint32_t o : b.order) {
    if (!(o & LinkedBody::kParallelStep)) {
      const LinkedCall& c = b.calls[o];
      s += c.duration * double(c.repeat);
      continue;
    }
    const LinkedParallel& p = b.parallels[o & ~LinkedBody::kParallelStep];
    if (p.duration) {
      s += *p.duration;
    } else {
      double longest = 0;
      for (const LinkedBranch& br : p.branches)
        longest = std::max(longest, br.duration ? *br.duration : linked[br.steps].ticks);
      s += longest;
    }
  }
  b.ticks = s;
}

uint32_t LinkGraph::linkAsWritten(const std::vector<Step>& steps) {
  const uint32_t index = newLinked();
  for (const Step& st : steps) {
    if (const Call* c = std::get_if<Call>(&st.item)) {
      LinkedCall lc;
      lc.duration = c->duration;
      lc.transition = c->transition ? *c->transition : -1.0;
      lc.repeat = c->repeat;
      lc.origin = c;
      lc.weightFunction = c->weightFunction;
      if (auto it = resolved.find(c); it != resolved.end()) {
        lc.callee = it->second;
        if (lc.callee.kind == Callee::Procedure) lc.body = procId(lc.callee);
      }
      LinkedBody& b = linked[index];
      b.order.push_back(uint32_t(b.calls.size()));
      b.calls.push_back(lc);
    } else if (const ParallelStep* p = std::get_if<ParallelStep>(&st.item)) {
      LinkedParallel lp;
      lp.origin = p;
      lp.duration = p->duration;
      for (const Sequence& s : p->branches) {
        LinkedBranch br;
        br.joints = s.joints;
        br.weight = s.weight ? *s.weight : -1.0;
        br.duration = s.duration;
        br.steps = linkAsWritten(s.steps);
        lp.branches.push_back(std::move(br));
      }
      LinkedBody& b = linked[index];
      b.order.push_back(LinkedBody::kParallelStep | uint32_t(b.parallels.size()));
      b.parallels.push_back(std::move(lp));
    }
  }
  finishLinked(index);
  return index;
}

namespace {

void collectCalls(const LinkGraph& g, const LinkedBody& b, std::vector<const LinkedCall*>& out) {
  for (uint32_t o : b.order) {
    if (!(o & LinkedBody::kParallelStep)) {
      out.push_back(&b.calls[o]);
    } else {
      for (const LinkedBranch& br : b.parallels[o & ~LinkedBody::kParallelStep].branches)
        collectCalls(g, g.linked[br.steps], out);
    }
  }
}

}  // namespace

std::vector<const LinkedCall*> LinkGraph::callsOf(uint32_t body) const {
  std::vector<const LinkedCall*> r;
  if (bodies[body].steps != kNone) collectCalls(*this, linked[bodies[body].steps], r);
  return r;
}

}  // namespace hanim::pha
