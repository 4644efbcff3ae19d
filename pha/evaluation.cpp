#include "pha/evaluation.h"

#include "pha/name_syntax.h"
#include "pha/parser.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace hanim::pha {

Value argumentValue(const std::string& text) { return Value::ofLiteral(text); }

namespace {

/// Thrown to end the evaluation of a body after its first error (already reported).
struct Abandon {};

struct BodyKey {
  uint32_t impl, receiver;
  std::vector<Value> args;
  bool operator<(const BodyKey& o) const {
    if (impl != o.impl) return impl < o.impl;
    if (receiver != o.receiver) return receiver < o.receiver;
    return args < o.args;
  }
};

class Evaluation {
 public:
  Evaluation(LinkGraph& g, const LinkLimits& limits, Diagnostics& d) : g_(g), limits_(limits), d_(d) {}

  std::optional<uint32_t> run(uint32_t entry, uint32_t receiver,
                              const std::vector<std::pair<std::string, std::string>>& given, Arguments& entryArgs) {
    const Procedure& pr = g_.proc(entry);
    const Module& mod = g_.program.modules[g_.program.entry];
    // R10.2: the entry's params take --arg values or their defaults.
    Arguments args;
    bool ok = true;
    for (const auto& [name, text] : given) {
      if (!pr.findParam(name)) {
        std::vector<std::string> names;
        for (const Param& p : pr.params) names.push_back(p.name);
        const auto near = nearestNames(name, names, 1);
        d_.error(
            mod.path, mod.where.line, mod.where.column,
            "--arg " + name + "=" + text + ": procedure '" + g_.qualifiedName(entry) + "' has no param '" + name + "'" +
                (near.empty()
                     ? (names.empty() ? std::string("; it takes no params") : "; its params are " + quotedList(names))
                     : "; did you mean '" + near.front() + "'?"),
            "R10.2");
        ok = false;
      }
    }
    for (const Param& p : pr.params) {
      const std::string* text = nullptr;
      for (const auto& [name, t] : given)
        if (name == p.name) text = &t;
      if (text) {
        args.emplace_back(p.name, argumentValue(*text));
      } else if (p.defaultValue) {
        args.emplace_back(p.name, *p.defaultValue);
      } else {
        d_.error(p.where.fileName(), p.where.line, p.where.column,
                 "param '" + p.name + "' of the entry procedure '" + g_.qualifiedName(entry) +
                     "' has no default; give it with --arg " + p.name + "=VALUE",
                 "R10.2");
        ok = false;
      }
    }
    if (!ok) return std::nullopt;
    entryArgs = args;
    const uint32_t body = request(BodyKey{entry, receiver, valuesOf(args)}, std::move(args), kNone, nullptr);
    // Breadth-first: each body is evaluated whole; the bodies it calls are queued.
    for (size_t i = 0; i < queue_.size(); ++i) {
      try {
        evaluateBody(queue_[i]);
      } catch (const Abandon&) {
        failed_ = true;
      }
      if (stop_) break;
    }
    if (failed_) return std::nullopt;
    return body;
  }

 private:
  // ---- environment (R10.6: lexical scopes, immutable names) ----

  struct Context {
    uint32_t body = 0;
    uint32_t impl = 0;
    uint32_t module = 0;  // the implementation's own module (D4.2)
    uint32_t receiver = 0;
    std::vector<std::pair<std::string, Value>> names;
  };

  static std::vector<Value> valuesOf(const Arguments& args) {
    std::vector<Value> v;
    for (const auto& [n, val] : args) v.push_back(val);
    return v;
  }

  // ---- errors with the expansion chain ----

  void chain(uint32_t body) {
    for (uint32_t b = body; b != kNone && g_.bodies[b].via; b = g_.bodies[b].parent) {
      const Location& at = g_.bodies[b].via->where;
      const uint32_t parent = g_.bodies[b].parent;
      d_.note(at.fileName(), at.line, at.column,
              "in the expansion of " + g_.shownName(b) + ", called here" +
                  (parent != kNone ? " by " + g_.shownName(parent) : std::string()),
              "R10.11");
    }
  }

  [[noreturn]] void fail(const Context& cx, const Location& at, const std::string& message, const std::string& rule) {
    d_.error(at.fileName(), at.line, at.column, message, rule);
    chain(cx.body);
    throw Abandon{};
  }

  static Location shifted(const Location& at, uint32_t offset) {
    Location r = at;
    if (r.column > 0) r.column += int(offset);
    return r;
  }

  // ---- values ----

  const Value* lookup(const Context& cx, const std::string& name) const {
    for (auto it = cx.names.rbegin(); it != cx.names.rend(); ++it)
      if (it->first == name) return &it->second;
    return nullptr;
  }

  /// R10.4: a template's value. Exactly one `{EXPR}` keeps its type; otherwise the pieces are
  /// written out as text.
  Value value(const Context& cx, const Template& t) {
    if (t.pieces.empty()) throw Abandon{};  // its syntax error was reported when the module was read
    const NameLookup names = [&](const std::string& n) { return lookup(cx, n); };
    auto one = [&](const Template::Piece& p) {
      ExpressionError err;
      auto v = evaluate(*p.expr, names, err);
      if (!v)
        fail(cx, shifted(t.where, p.offset + err.offset), t.attribute + "=\"" + t.text + "\": " + err.message, "R10.5");
      return *v;
    };
    if (t.single()) return one(t.pieces[0]);
    if (t.pieces.size() == 1 && !t.pieces[0].expr) return Value::ofLiteral(t.pieces[0].literal);  // R10.3
    std::string text;
    for (const Template::Piece& p : t.pieces) text += p.expr ? one(p).toText() : p.literal;
    return Value::ofString(std::move(text));
  }

  // The D4.x checks of an attribute after substitution (R10.4), at the attribute.
  double number(const Context& cx, const Template& t, const Value& v) {
    if (v.kind == Value::Number) return v.number;
    if (v.kind == Value::String)
      if (auto d = parseDouble(v.text)) return *d;
    fail(cx, t.where,
         t.attribute + "=\"" + t.text + "\" gives the " + v.kindName() + " " + v.shown() + ", which is not a number",
         v.kind == Value::String ? "D4.8" : "R10.3");
  }
  double positive(const Context& cx, const Template& t) {
    const Value v = value(cx, t);
    const double d = number(cx, t, v);
    if (!(d > 0))
      fail(cx, t.where, t.attribute + "=\"" + t.text + "\" gives " + v.shown() + "; it must be > 0", "D4.4");
    return d;
  }
  double nonNegative(const Context& cx, const Template& t, const Value& v) {
    const double d = number(cx, t, v);
    if (d < 0) fail(cx, t.where, t.attribute + "=\"" + t.text + "\" gives " + v.shown() + "; it must be >= 0", "D4.4");
    return d == 0 ? 0.0 : d;
  }
  uint64_t count(const Context& cx, const Template& t, uint64_t least, const char* rule) {
    const Value v = value(cx, t);
    std::optional<uint64_t> n;
    if (v.kind == Value::Number && v.number >= 0 && v.number == std::floor(v.number))
      n = v.number >= 1.8446744073709552e19 ? UINT64_MAX : uint64_t(v.number);
    else if (v.kind == Value::String)
      n = parseCount(v.text);
    if (!n)
      fail(cx, t.where,
           t.attribute + "=\"" + t.text + "\" gives " + v.shown() + "; it must be a whole number" +
               (least == 0 ? " >= 0" : " >= 1"),
           rule);
    if (*n < least)
      fail(cx, t.where, t.attribute + "=\"" + t.text + "\" gives " + v.shown() + "; it must be >= 1", "D4.4");
    return *n;
  }
  std::vector<std::string> joints(const Context& cx, const Template& t) {
    const Value v = value(cx, t);
    std::vector<std::string> r;
    std::string cur;
    for (char c : v.toText() + " ") {
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        if (!cur.empty()) r.push_back(cur), cur.clear();
      } else {
        cur += c;
      }
    }
    if (r.empty()) fail(cx, t.where, t.attribute + "=\"" + t.text + "\" names no joint", "R9");
    return r;
  }

  // ---- bodies ----

  uint32_t request(BodyKey key, Arguments args, uint32_t parent, const Call* via) {
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    if (g_.bodies.size() - g_.procOf.size() >= limits_.maxClipInstances) {
      d_.error(via ? via->where.fileName() : std::string(), via ? via->where.line : 0, via ? via->where.column : 0,
               "the program evaluates more than " + std::to_string(limits_.maxClipInstances) +
                   " distinct procedure bodies (--max-clips)",
               "limit");
      stop_ = true;
      throw Abandon{};
    }
    Body b;
    b.proc = key.impl;
    b.receiver = key.receiver;
    b.parent = parent;
    b.via = via;
    if (!args.empty()) {
      b.args = uint32_t(g_.arguments.size());
      g_.arguments.push_back(std::move(args));
    }
    b.steps = g_.newLinked();
    const uint32_t id = uint32_t(g_.bodies.size());
    g_.bodies.push_back(b);
    memo_.emplace(std::move(key), id);
    queue_.push_back(id);
    return id;
  }

  void evaluateBody(uint32_t id) {
    Context cx;
    cx.body = id;
    cx.impl = g_.bodies[id].proc;
    cx.module = g_.moduleOf(cx.impl);
    cx.receiver = g_.bodies[id].receiver;
    if (g_.bodies[id].args != kNone)
      for (const auto& a : g_.arguments[g_.bodies[id].args]) cx.names.push_back(a);
    const uint32_t out = g_.bodies[id].steps;
    const Procedure& pr = g_.proc(cx.impl);
    steps(cx, pr.steps, out);
    if (entries_ > limits_.maxClipInstances) {
      stop_ = true;
      fail(cx, g_.bodies[id].via ? g_.bodies[id].via->where : pr.where,
           "the program evaluates to more than " + std::to_string(limits_.maxClipInstances) + " calls (--max-clips)",
           "limit");
    }

    if (g_.linked[out].order.empty()) {
      const Body& b = g_.bodies[id];
      const Location at = b.via ? b.via->where : pr.where;
      d_.error(at.fileName(), at.line, at.column,
               "no calls for these arguments: " + g_.shownName(id) +
                   " evaluates to an empty body (every if is false or every repeat has count 0)",
               "R10.9");
      chain(b.parent);
      throw Abandon{};
    }
    g_.finishLinked(out);
    if (!(g_.linked[out].ticks > 0) || !std::isfinite(g_.linked[out].ticks)) {
      const Location at = g_.bodies[id].via ? g_.bodies[id].via->where : pr.where;
      fail(cx, at, g_.shownName(id) + " lasts no usable number of ticks", "D4.4");
    }
  }

  // Appends the evaluated steps of `in` to the linked body `out` (g_.linked; a deque, so the
  // reference stays valid while branches add bodies).
  void steps(Context& cx, const std::vector<Step>& in, uint32_t out) {
    const size_t scope = cx.names.size();
    LinkedBody& body = g_.linked[out];
    for (const Step& st : in) {
      if (const Call* c = std::get_if<Call>(&st.item)) {
        LinkedCall e = call(cx, *c);
        body.order.push_back(uint32_t(body.calls.size()));
        body.calls.push_back(e);
        entries_ += 1;
      } else if (const ParallelStep* p = std::get_if<ParallelStep>(&st.item)) {
        LinkedParallel e = parallel(cx, *p);
        body.order.push_back(LinkedBody::kParallelStep | uint32_t(body.parallels.size()));
        body.parallels.push_back(std::move(e));
      } else if (const Let* l = std::get_if<Let>(&st.item)) {
        cx.names.emplace_back(l->name, value(cx, l->value));
      } else if (const IfStep* i = std::get_if<IfStep>(&st.item)) {
        const Value v = value(cx, i->test);
        if (v.kind != Value::Boolean)
          fail(cx, i->test.where,
               "test=\"" + i->test.text + "\" gives the " + v.kindName() + " " + v.shown() +
                   "; a test needs a comparison such as {steps > 4} (numbers and strings are not true or false)",
               "R10.3");
        steps(cx, v.flag ? i->then : i->otherwise, out);
      } else if (const RepeatStep* r = std::get_if<RepeatStep>(&st.item)) {
        const uint64_t n = count(cx, r->count, 0, "R10.8");
        if (n <= limits_.maxClipInstances) {
          body.calls.reserve(body.calls.size() + size_t(n) * r->body.size());
          body.order.reserve(body.order.size() + size_t(n) * r->body.size());
        }
        for (uint64_t k = 1; k <= n; ++k) {
          if (!r->var.empty()) cx.names.emplace_back(r->var, Value::ofNumber(double(k)));
          steps(cx, r->body, out);
          if (!r->var.empty()) cx.names.pop_back();
          if (entries_ > limits_.maxClipInstances) {
            fail(cx, r->where,
                 "this repeat (count " + std::to_string(n) + ") makes more than " +
                     std::to_string(limits_.maxClipInstances) + " calls (--max-clips); nothing was expanded",
                 "limit");
          }
        }
      }
    }
    cx.names.resize(scope);
  }

  LinkedParallel parallel(Context& cx, const ParallelStep& p) {
    LinkedParallel r;
    r.origin = &p;
    r.duration = p.durationT ? std::optional<double>(positive(cx, *p.durationT)) : p.duration;
    for (const Sequence& b : p.branches) {
      LinkedBranch e;
      e.joints = b.joints;
      e.weight = b.weight ? *b.weight : -1.0;
      e.duration = b.duration;
      if (const Template* t = b.templateOf("joints")) e.joints = joints(cx, *t);
      if (const Template* t = b.templateOf("duration")) e.duration = positive(cx, *t);
      // A call that is itself a branch may give the branch's weight with {EXPR} (R9, R10.4).
      if (b.steps.size() == 1)
        if (const Call* only = std::get_if<Call>(&b.steps[0].item))
          if (const Template* t = only->templateOf("weight")) {
            const Value v = value(cx, *t);
            if (v.kind == Value::Number || parseDouble(v.toText())) e.weight = nonNegative(cx, *t, v);
          }
      e.steps = g_.newLinked();
      steps(cx, b.steps, e.steps);
      if (g_.linked[e.steps].order.empty())
        fail(cx, b.where, "no calls for these arguments: this branch evaluates to no call", "R10.9");
      g_.finishLinked(e.steps);
      r.branches.push_back(std::move(e));
    }
    return r;
  }

  LinkedCall call(Context& cx, const Call& c) {
    // An evaluated call keeps only what the flattening reads: its numbers and its target; its
    // place and name are those of the call as written (LinkedCall::origin).
    LinkedCall e;
    e.duration = c.duration;
    e.transition = c.transition ? *c.transition : -1.0;
    e.repeat = c.repeat;
    e.weightFunction = c.weightFunction;
    std::string dynamicName;  // a name written with {} (R10.11)
    for (const Template& t : c.templates) {
      if (t.attribute == "name") {
        const Value v = value(cx, t);
        std::string name = v.toText();
        while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.pop_back();
        while (!name.empty() && (name.front() == ' ' || name.front() == '\t')) name.erase(0, 1);
        if (name.empty()) fail(cx, t.where, "name=\"" + t.text + "\" gives an empty name", "R4.8");
        dynamicName = std::move(name);
      } else if (t.attribute == "duration") {
        e.duration = positive(cx, t);
      } else if (t.attribute == "transition") {
        e.transition = nonNegative(cx, t, value(cx, t));
      } else if (t.attribute == "repeat") {
        e.repeat = count(cx, t, 1, "D4.8");
      } else if (t.attribute == "weight") {
        const Value v = value(cx, t);
        static const char* const functions[] = {"linear", "cosine", "circular", "cubic"};
        int f = -1;
        for (int i = 0; i < 4; ++i)
          if (v.kind == Value::String && v.text == functions[i]) f = i;
        if (f >= 0)
          e.weightFunction = int8_t(f);
        else
          (void)nonNegative(cx, t, v);  // a branch weight: checked; the branch's own is kept (R9)
      }
    }
    // What the name plays (R10.11): resolved when the module was read, or now.
    Callee ce;
    const bool isSuper = g_.superCalls.count(&c) > 0;
    if (c.templateOf("name")) {
      Call probe;
      probe.where = c.templateOf("name")->where;
      probe.name = dynamicName;
      const size_t before = d_.count(Severity::Error);
      if (dynamicName.compare(0, 6, "super.") == 0)
        fail(cx, probe.where, "name=\"" + c.templateOf("name")->text + "\": super. cannot be written with {}",
             "R10.13");
      // A name made with {} resolves as written names do (R10.11); each (module, name) once.
      auto [it, fresh] = dynamicNames_.try_emplace({cx.module, dynamicName});
      if (fresh) it->second = resolveCall(g_.program, cx.module, probe, d_);
      ce = it->second;
      if (ce.kind == Callee::Unresolved) {
        dynamicNames_.erase(it);  // reported here; reported again wherever else it is made
        if (d_.count(Severity::Error) == before)
          d_.error(probe.where.fileName(), probe.where.line, probe.where.column, "'" + dynamicName + "' names nothing",
                   "R4.11");
        chain(cx.body);
        throw Abandon{};
      }
    } else {
      auto it = g_.resolved.find(&c);
      if (it == g_.resolved.end() || it->second.kind == Callee::Unresolved) throw Abandon{};  // reported
      ce = it->second;
    }
    e.callee = ce;
    e.origin = &c;
    if (ce.kind == Callee::Clip) {
      if (!c.args.empty())
        fail(cx, c.args.front().where, "'" + dynamicName + "' is a clip; only procedures take args", "R10.2");
    } else {
      e.body = procedureBody(cx, c, ce, isSuper);
    }
    return e;
  }

  // R10.13: the implementation and receiver of a procedure call, the arguments (R10.2), and the
  // body: as written when nothing in it depends on values, else evaluated for them.
  uint32_t procedureBody(Context& cx, const Call& c, const Callee& ce, bool isSuper) {
    const Procedure& target = g_.proc(g_.procId(ce));
    const bool sameModule = ce.via == cx.module;
    const uint32_t receiver = sameModule || isSuper ? cx.receiver : ce.via;
    uint32_t impl = g_.procId(ce);
    if (!isSuper && (target.isVirtual || target.isOverride)) {
      const Callee d = findProcedure(g_.program, receiver, target.name);
      if (d.kind == Callee::Procedure) impl = g_.procId(d);
    }
    const Procedure& pr = g_.proc(impl);
    Arguments args;
    for (const Arg& a : c.args) {
      if (pr.findParam(a.name)) continue;
      std::vector<std::string> names;
      for (const Param& p : pr.params) names.push_back(p.name);
      const auto near = nearestNames(a.name, names, 1);
      fail(cx, a.where,
           "procedure '" + g_.qualifiedName(impl) + "' has no param '" + a.name + "'" +
               (near.empty()
                    ? (names.empty() ? std::string("; it takes no params") : "; its params are " + quotedList(names))
                    : "; did you mean '" + near.front() + "'?"),
           "R10.2");
    }
    for (const Param& p : pr.params) {
      const Arg* given = nullptr;
      for (const Arg& a : c.args)
        if (a.name == p.name) given = &a;
      if (given)
        args.emplace_back(p.name, value(cx, given->value));
      else if (p.defaultValue)
        args.emplace_back(p.name, *p.defaultValue);
      else
        fail(cx, c.where,
             "procedure '" + g_.qualifiedName(impl) + "' needs param '" + p.name +
                 "' (it has no default): pass <arg name=\"" + p.name + "\" value=\"...\"/>",
             "R10.1");
    }
    // R5.3/R10.10: never inside its own expansion, whatever the arguments.
    for (uint32_t b = cx.body; b != kNone; b = g_.bodies[b].parent) {
      if (g_.bodies[b].proc != impl) continue;
      std::vector<uint32_t> up;
      for (uint32_t x = cx.body; x != kNone; x = g_.bodies[x].parent) up.push_back(x);
      std::string text;
      for (auto it = up.rbegin(); it != up.rend(); ++it) text += g_.qualifiedName(g_.bodies[*it].proc) + " -> ";
      text += g_.qualifiedName(impl);
      fail(cx, c.where, "recursion: " + text + "; a procedure cannot be called from inside its own expansion", "R5.3");
    }
    uint32_t depth = 1;
    for (uint32_t b = cx.body; b != kNone; b = g_.bodies[b].parent) ++depth;
    if (depth > limits_.maxDepth)
      fail(cx, c.where,
           "this call nests procedures " + std::to_string(depth) + " deep, over the limit of " +
               std::to_string(limits_.maxDepth) + " (--max-depth)",
           "limit");
    if (!g_.dynamic[impl] && args.empty()) return impl;  // the body as written
    BodyKey key{impl, g_.dynamic[impl] ? receiver : kNone, valuesOf(args)};
    return request(std::move(key), std::move(args), cx.body, &c);
  }

  LinkGraph& g_;
  const LinkLimits& limits_;
  Diagnostics& d_;
  std::map<BodyKey, uint32_t> memo_;
  std::map<std::pair<uint32_t, std::string>, Callee> dynamicNames_;
  std::vector<uint32_t> queue_;
  uint64_t entries_ = 0;
  bool failed_ = false, stop_ = false;
};

}  // namespace

std::optional<uint32_t> evaluateEntry(LinkGraph& graph, uint32_t entry, uint32_t receiver,
                                      const std::vector<std::pair<std::string, std::string>>& given,
                                      const LinkLimits& limits, Diagnostics& diags, Arguments& entryArguments) {
  return Evaluation(graph, limits, diags).run(entry, receiver, given, entryArguments);
}

}  // namespace hanim::pha
