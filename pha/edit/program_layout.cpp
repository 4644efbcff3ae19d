#include "pha/edit/program_layout.h"

#include "core/xml_document.h"
#include "pha/edit/body_parts.h"
#include "pha/parser.h"

#include <algorithm>
#include <cmath>

namespace hanim::pha::edit {

namespace {

class Layouter {
 public:
  Layouter(const ProgramDocument& d, ProcedureLayout& out) : d_(d), out_(out) {}

  /// Lays out the children of `parent` one after another from `start` on `row`; returns their
  /// length. `scale` stretches them (a parallel or sequence with a duration, R6.2).
  double steps(const ElementPath& parent, double start, int row, int depth, const std::string& lane, double scale,
               bool* known) {
    const OutlineElement* p = d_.element(parent);
    double t = 0.0;
    for (uint32_t i = 0; i < p->children.size(); ++i) {
      ElementPath path = parent;
      path.push_back(i);
      const std::string& kind = d_.element(path)->name;
      if (kind == "else") continue;  // laid out with its `if`
      t += step(path, start + t * scale, row, depth, lane, scale, known);
    }
    return t;
  }

 private:
  double number(const ElementPath& path, const char* attr, std::optional<double>* out, bool* known) {
    const auto v = d_.attribute(path, attr);
    if (!v) return NAN;
    if (v->find('{') != std::string::npos) {
      *known = false;
      return NAN;
    }
    const auto x = parseDouble(*v);
    if (out) *out = x;
    return x ? *x : NAN;
  }

  LayoutBlock& add(const ElementPath& path, const std::string& kind, double start, int row, int depth,
                   const std::string& lane) {
    LayoutBlock b;
    b.path = path;
    b.kind = kind;
    b.start = start;
    b.row = row;
    b.depth = depth;
    b.lane = lane;
    out_.rows = std::max(out_.rows, row + 1);
    out_.blocks.push_back(std::move(b));
    return out_.blocks.back();
  }

  double step(const ElementPath& path, double start, int row, int depth, const std::string& lane, double scale,
              bool* known) {
    const std::string kind = d_.element(path)->name;
    const size_t index = out_.blocks.size();
    add(path, kind, start, row, depth, lane);
    bool k = true;
    double len = 0.0;
    std::string label;
    if (kind == "call") {
      std::optional<double> dur, tr;
      double d = number(path, "duration", &dur, &k);
      number(path, "transition", &tr, &k);
      uint64_t rep = 1;
      if (const auto r = d_.attribute(path, "repeat")) {
        if (r->find('{') != std::string::npos)
          k = false;
        else if (const auto n = parseCount(*r))
          rep = std::max<uint64_t>(*n, 1);
      }
      if (!std::isfinite(d) || d <= 0) d = 1.0;
      len = d * double(rep);
      label = d_.attribute(path, "name").value_or("");
      LayoutBlock& b = out_.blocks[index];
      b.duration = dur;
      b.transition = tr;
      b.repeat = rep;
    } else if (kind == "parallel") {
      std::optional<double> dur;
      const double d = number(path, "duration", &dur, &k);
      const OutlineElement* e = d_.element(path);
      const int branches = int(e->children.size());
      const bool stretched = std::isfinite(d) && d > 0;
      auto branch = [&](int i, double s) {
        ElementPath b = path;
        b.push_back(uint32_t(i));
        const std::string bl = laneName(d_.attribute(b, "joints").value_or(""));
        const int r = row + 1 + i;
        if (out_.laneNames.size() < size_t(r + 1)) out_.laneNames.resize(size_t(r + 1));
        if (out_.laneNames[size_t(r)].empty()) out_.laneNames[size_t(r)] = bl;
        return step(b, start, r, depth + 1, bl, s, &k);
      };
      // the branches' own lengths first (a dry run), then laid out stretched to the parallel's
      // duration when it has one (R9: every branch rescaled to exactly that many ticks)
      std::vector<double> lengths(size_t(branches), 0.0);
      const size_t mark = out_.blocks.size();
      for (int i = 0; i < branches; ++i) lengths[size_t(i)] = branch(i, scale);
      out_.blocks.resize(mark);
      const double longest = lengths.empty() ? 0.0 : *std::max_element(lengths.begin(), lengths.end());
      len = stretched ? d : longest;
      for (int i = 0; i < branches; ++i)
        branch(i, stretched && lengths[size_t(i)] > 0 ? scale * d / lengths[size_t(i)] : scale);
      LayoutBlock& blk = out_.blocks[index];
      blk.duration = dur;
      blk.branches = branches;
      label = "parallel";
    } else if (kind == "sequence") {
      std::optional<double> dur;
      const double d = number(path, "duration", &dur, &k);
      const double own = steps(path, start, row, depth + 1, lane, scale, &k);
      if (std::isfinite(d) && d > 0 && own > 0) {  // R10.4: rescaled to its duration
        const size_t mark = index + 1;
        out_.blocks.resize(mark);
        steps(path, start, row, depth + 1, lane, scale * d / own, &k);
        len = d;
      } else {
        len = own;
      }
      out_.blocks[index].duration = dur;
      label = lane.empty() ? "sequence" : lane;
    } else if (kind == "repeat") {
      const auto c = d_.attribute(path, "count").value_or("");
      uint64_t n = 1;
      if (c.find('{') != std::string::npos)
        k = false;
      else if (const auto x = parseCount(c))
        n = std::max<uint64_t>(*x, 1);
      len = double(n) * steps(path, start, row, depth + 1, lane, scale, &k);
      out_.blocks[index].repeat = n;
      label = "repeat " + c;
    } else if (kind == "if") {
      len = steps(path, start, row, depth + 1, lane, scale, &k);
      label = "if " + d_.attribute(path, "test").value_or("");
      // its else: the alternative, laid out at the same time one row down
      ElementPath next = path;
      ++next.back();
      if (const OutlineElement* e = d_.element(next); e && e->name == "else") {
        const size_t ei = out_.blocks.size();
        add(next, "else", start, row + 1, depth, lane);
        const double el = steps(next, start, row + 1, depth + 1, lane, scale, &k);
        out_.blocks[ei].length = el * scale;
        out_.blocks[ei].label = "else";
        out_.blocks[ei].known = k;
        len = std::max(len, el);
      }
    } else if (kind == "let" || kind == "param") {
      label = d_.attribute(path, "name").value_or("") + " = " +
              d_.attribute(path, kind == "let" ? "value" : "default").value_or("(required)");
    } else {
      label = kind;
    }
    LayoutBlock& b = out_.blocks[index];
    b.length = len * scale;
    b.label = label;
    b.known = k;
    if (!k) *known = false;
    return len;
  }

  const ProgramDocument& d_;
  ProcedureLayout& out_;
};

}  // namespace

std::vector<ProcedureLayout> layoutProcedures(const ProgramDocument& doc) {
  std::vector<ProcedureLayout> out;
  const OutlineElement* root = doc.element({});
  if (!root) return out;
  for (uint32_t i = 0; i < root->children.size(); ++i) {
    const ElementPath path{i};
    if (doc.element(path)->name != "procedure") continue;
    ProcedureLayout p;
    p.path = path;
    p.name = doc.attribute(path, "name").value_or("");
    p.laneNames = {""};
    bool known = true;
    p.length = Layouter(doc, p).steps(path, 0.0, 0, 0, "", 1.0, &known);
    p.laneNames.resize(size_t(p.rows));
    out.push_back(std::move(p));
  }
  return out;
}

double snapTicks(double ticks) { return std::max(0.25, std::round(ticks * 4.0) / 4.0); }

std::string formatTicks(double ticks) { return formatDouble(ticks); }

}  // namespace hanim::pha::edit
