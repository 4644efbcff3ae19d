#include "pha/timeline_format.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>

namespace hanim::pha {

double roundForOutput(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  const double r = std::strtod(buf, nullptr);
  return r == 0 ? 0.0 : r;  // no "-0"
}

namespace {

nlohmann::ordered_json valueJson(const Value& v) {
  switch (v.kind) {
    case Value::Number:
      return roundForOutput(v.number);
    case Value::String:
      return v.text;
    case Value::Boolean:
      return v.flag;
  }
  return nullptr;
}

nlohmann::ordered_json argumentsJson(const Arguments& args) {
  nlohmann::ordered_json a = nlohmann::ordered_json::object();
  for (const auto& [name, value] : args) a[name] = valueJson(value);
  return a;
}

// D6.4, R10.14: each entry the procedure's fully qualified name; an expansion with arguments is
// {"procedure": NAME, "args": {...}}.
nlohmann::ordered_json pathJson(const Timeline& tl, const ClipInstance& in) {
  nlohmann::ordered_json path = nlohmann::ordered_json::array();
  for (uint32_t n : tl.pathNodesOf(in)) {
    const PathNode& node = tl.paths[n];
    if (node.args == kNone) {
      path.push_back(tl.procedures[node.procedure]);
    } else {
      nlohmann::ordered_json e;
      e["procedure"] = tl.procedures[node.procedure];
      e["args"] = argumentsJson(tl.arguments[node.args]);
      path.push_back(e);
    }
  }
  return path;
}

nlohmann::ordered_json clipJson(const Timeline& tl, const ClipInstance& in) {
  using J = nlohmann::ordered_json;
  const ClipRef& ref = tl.clips[in.clip];
  J c;
  c["clip"] = ref.name;
  c["source"] = tl.files[ref.file].source;
  c["path"] = pathJson(tl, in);
  c["start"] = roundForOutput(in.start);
  c["seconds"] = roundForOutput(in.seconds);
  c["ticks"] = roundForOutput(in.ticks);
  c["rate"] = roundForOutput(in.rate);
  if (in.lane != 0) {
    const Lane& lane = tl.lanes[in.lane];
    c["branch"] = lane.branch;
    c["joints"] = lane.joints;
  }
  if (in.hasTransition) {
    const Transition& t = in.transition;
    J tr;
    tr["seconds"] = t.known ? J(roundForOutput(t.seconds)) : J(nullptr);
    tr["ticks"] = t.known ? J(roundForOutput(t.ticks)) : J(nullptr);
    tr["origin"] = originName(t.origin);
    c["transition"] = tr;
  }
  return c;
}

}  // namespace

std::string timelineJson(const Timeline& tl) {
  using J = nlohmann::ordered_json;
  J head;
  head["program"] = tl.program;
  head["procedure"] = tl.procedure;
  head["tickLength"] = roundForOutput(tl.tickLength);
  head["ticks"] = roundForOutput(tl.ticks);
  head["seconds"] = roundForOutput(tl.seconds);
  head["mode"] = tl.mode;
  if (!tl.entryArguments.empty()) head["arguments"] = argumentsJson(tl.entryArguments);
  // Written by hand around the clips so that each clip is one line (diffable, greppable) while
  // the whole stays one valid JSON document.
  std::string s = head.dump();
  s.pop_back();  // the closing brace
  s += ",\n\"clips\": [";
  for (size_t i = 0; i < tl.instances.size(); ++i) {
    s += i ? ",\n  " : "\n  ";
    s += clipJson(tl, tl.instances[i]).dump();
  }
  s += tl.instances.empty() ? "]}\n" : "\n]}\n";
  return s;
}

std::string timelineTable(const Timeline& tl) {
  std::string s;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s.%s: %.6g ticks x %.6g s = %.6g s, %zu clips, mode %d\n", tl.module.c_str(),
                tl.procedure.c_str(), roundForOutput(tl.ticks), tl.tickLength, roundForOutput(tl.seconds),
                tl.instances.size(), tl.mode);
  s += buf;
  std::snprintf(buf, sizeof buf, "%6s %10s %9s %9s %8s  %-16s %s\n", "#", "start", "seconds", "ticks", "rate",
                "transition", "clip  [procedure]");
  s += buf;
  for (size_t i = 0; i < tl.instances.size(); ++i) {
    const ClipInstance& in = tl.instances[i];
    std::string tr = "-";
    if (in.hasTransition) {
      const Transition& t = in.transition;
      if (!t.known) {
        tr = "auto";
      } else {
        char tb[64];
        std::snprintf(tb, sizeof tb, "%.4g s %s", roundForOutput(t.seconds), originName(t.origin));
        tr = tb;
      }
    }
    const std::string proc = tl.procedures[tl.paths[in.path].procedure];
    std::string clip = tl.clips[in.clip].name + "  [" + proc + "]";
    // R10.14: the arguments of the procedures on the row's path.
    std::string args;
    for (uint32_t n : tl.pathNodesOf(in)) {
      const std::string a = tl.argumentsText(n);
      if (!a.empty()) args += (args.empty() ? "" : "; ") + tl.procedures[tl.paths[n].procedure] + ": " + a;
    }
    if (!args.empty()) clip += "  {" + args + "}";
    if (in.lane != 0) clip += "  (branch " + std::to_string(tl.lanes[in.lane].branch) + ")";
    std::snprintf(buf, sizeof buf, "%6zu %10.4f %9.4f %9.4f %8.4f  %-16s %s\n", i + 1, roundForOutput(in.start),
                  roundForOutput(in.seconds), roundForOutput(in.ticks), roundForOutput(in.rate), tr.c_str(),
                  clip.c_str());
    s += buf;
  }
  return s;
}

}  // namespace hanim::pha
