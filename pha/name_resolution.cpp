#include "pha/name_resolution.h"

#include "pha/name_syntax.h"

#include <sys/stat.h>
#include <algorithm>

namespace hanim::pha {

namespace {

constexpr uint32_t kMissing = UINT32_MAX;  // a load/include whose target could not be read

class NameResolver {
 public:
  NameResolver(const Program& p, Diagnostics& d) : p_(p), d_(d) {}

  Callee resolve(uint32_t m, const Call& call) const {
    const Module& mod = p_.modules[m];
    const std::string& name = call.name;
    if (name.empty()) return {};  // reported by the parser
    std::vector<Candidate> found;
    bool incomplete = false;     // a target this lookup depends on failed to load (already reported)
    bool namesMain = false;      // the name would be a visible module's `main`
    bool prefixVisible = false;  // a qualified name's module part named a visible module/file
    std::vector<std::string> parts = splitDotted(name);
    if (parts.size() == 1) {
      addProc(found, m, name);
      namesMain = name == "main";
      for (uint32_t t : p_.includeTargets[m]) incomplete |= t == kMissing, addProc(found, t, name);
      for (uint32_t f : p_.loadTargets[m]) {
        incomplete |= f == kMissing || !p_.clipFiles[f].data;
        addClip(found, f, name);
      }
    } else {
      // D4.10: the module part is matched longest first; the first length that finds something wins.
      for (size_t k = parts.size() - 1; k >= 1 && found.empty(); --k) {
        std::string prefix = parts[0], rest = parts[k];
        for (size_t i = 1; i < k; ++i) prefix += "." + parts[i];
        for (size_t i = k + 1; i < parts.size(); ++i) rest += "." + parts[i];
        bool visible = false;
        if (mod.dottedName == prefix) visible = true, addProc(found, m, rest);
        for (size_t i = 0; i < mod.includes.size(); ++i) {
          if (mod.includes[i].src != prefix) continue;
          visible = true;
          incomplete |= p_.includeTargets[m][i] == kMissing;
          addProc(found, p_.includeTargets[m][i], rest);
        }
        for (size_t i = 0; i < mod.loads.size(); ++i) {
          if (mod.loads[i].src != prefix) continue;
          visible = true;
          const uint32_t f = p_.loadTargets[m][i];
          incomplete |= f == kMissing || !p_.clipFiles[f].data;
          addClip(found, f, rest);
        }
        if (visible && rest == "main") namesMain = true;
        prefixVisible |= visible;
        if (k == 1) break;
      }
    }
    if (found.size() == 1) return found.front().callee;
    if (found.size() > 1) {
      std::string list;
      for (size_t i = 0; i < found.size(); ++i) list += (i ? ", " : "") + found[i].qualified;
      error(call.where,
            "'" + name + "' is ambiguous in module '" + mod.dottedName + "': it names " + list +
                "; write the qualified name, e.g. '" + found.front().qualified + "'",
            "R4.11");
      for (const Candidate& c : found) {
        if (c.callee.kind == Callee::Procedure) {
          const Procedure& pr = p_.modules[c.callee.a].procedures[c.callee.b];
          note(pr.where, "candidate: procedure '" + c.qualified + "' is defined here");
        } else {
          const LoadedClipFile& f = p_.clipFiles[c.callee.a];
          d_.note(f.path, 0, 0, "candidate: clip '" + c.qualified + "' is an animation of this clip file");
        }
      }
      return {};
    }
    if (namesMain) {
      error(call.where,
            "'" + name + "' cannot be called: 'main' runs when its module is opened and is not visible to calls",
            "R4.7");
      return {};
    }
    if (incomplete) return {};  // the load/include error already explains it
    if (parts.size() > 1 && !prefixVisible) {
      // D4.1: is the module part a module or clip file that exists but is not the caller's?
      for (size_t k = parts.size() - 1; k >= 1; --k) {
        std::string prefix = parts[0];
        for (size_t i = 1; i < k; ++i) prefix += "." + parts[i];
        bool known = p_.clipFileByName.count(prefix) > 0 || p_.moduleByName.count(prefix) > 0;
        for (const Module& other : p_.modules) known |= other.dottedName == prefix;
        if (!known && dottedNameProblem(prefix).empty()) {
          // A module or clip file that exists under ROOT but that no module reads.
          std::string rel = prefix;
          std::replace(rel.begin(), rel.end(), '.', '/');
          struct stat st;
          known |= ::stat((p_.root + "/" + rel + ".pha").c_str(), &st) == 0;
          for (const std::string& ext : clipFileExtensions())
            known |= ::stat((p_.root + "/" + rel + ext).c_str(), &st) == 0;
        }
        if (known) {
          error(call.where,
                "'" + name + "': module '" + prefix + "' is not loaded or included by '" + mod.dottedName +
                    "'; a qualified name must name a module the caller loads or includes (or the caller itself)",
                "D4.1");
          return {};
        }
        if (k == 1) break;
      }
    }
    // Unknown (D4.6): say what was searched and what is near.
    std::string searched = "its own procedures";
    for (const Include& inc : mod.includes) searched += ", " + inc.src;
    for (const Load& ld : mod.loads) searched += ", " + ld.src;
    const auto near = nearestNames(name, visibleNames(m), 3);
    error(call.where,
          "unknown name '" + name + "' in module '" + mod.dottedName + "' (searched " + searched + ")" +
              (near.empty() ? std::string() : "; did you mean " + quotedList(near) + "?"),
          "R4.11");
    if (parts.size() == 1) {
      for (uint32_t t = 0; t < p_.modules.size(); ++t) {
        if (t == m) continue;
        const Procedure* pr = p_.modules[t].find(name);
        if (pr && name != "main")
          note(pr->where,
               "'" + name + "' is a procedure of '" + p_.modules[t].dottedName + "', which '" + mod.dottedName +
                   "' does not include itself (only direct includes are searched)",
               "D4.1");
      }
    }
    return {};
  }

 private:
  struct Candidate {
    Callee callee;
    std::string qualified;
  };

  void addProc(std::vector<Candidate>& out, uint32_t m, const std::string& name) const {
    if (m == kMissing || name == "main") return;  // R4.7: main is never a callee
    Callee c = findProcedure(p_, m, name);        // its own, or inherited (R10.12)
    if (c.kind != Callee::Procedure) return;
    c.via = m;
    for (const Candidate& x : out)
      if (x.callee == c && x.callee.via == c.via) return;
    out.push_back({c, p_.modules[m].dottedName + "." + name});
  }

  void addClip(std::vector<Candidate>& out, uint32_t f, const std::string& name) const {
    if (f == kMissing || !p_.clipFiles[f].data) return;
    const auto& clips = p_.clipFiles[f].data->clips;
    for (uint32_t i = 0; i < clips.size(); ++i) {
      if (clips[i].name != name) continue;
      Callee c{Callee::Clip, f, i};
      for (const Candidate& x : out)
        if (x.callee == c) return;
      out.push_back({c, p_.clipFiles[f].dottedName + "." + name});
      return;  // the OGRE reader keeps the first of two same-named animations
    }
  }

  // Names visible from module m, for "did you mean" (D4.6).
  std::vector<std::string> visibleNames(uint32_t m) const {
    std::vector<std::string> r;
    const Module& mod = p_.modules[m];
    for (uint32_t b : baseChain(p_, m))
      for (const Procedure& pr : p_.modules[b].procedures)
        if (pr.name != "main") r.push_back(pr.name), r.push_back(mod.dottedName + "." + pr.name);
    for (size_t k = 0; k < mod.includes.size(); ++k) {
      const uint32_t t = p_.includeTargets[m][k];
      if (t == kMissing) continue;
      for (uint32_t b : baseChain(p_, t))
        for (const Procedure& pr : p_.modules[b].procedures)
          if (pr.name != "main") r.push_back(pr.name), r.push_back(mod.includes[k].src + "." + pr.name);
    }
    for (size_t k = 0; k < mod.loads.size(); ++k) {
      const uint32_t f = p_.loadTargets[m][k];
      if (f == kMissing || !p_.clipFiles[f].data) continue;
      for (const Clip& c : p_.clipFiles[f].data->clips)
        r.push_back(c.name), r.push_back(mod.loads[k].src + "." + c.name);
    }
    return r;
  }

  void error(const Location& at, const std::string& message, const std::string& rule) const {
    d_.error(at.fileName(), at.line, at.column, message, rule);
  }
  void note(const Location& at, const std::string& message, const std::string& rule = {}) const {
    d_.note(at.fileName(), at.line, at.column, message, rule);
  }

  const Program& p_;
  Diagnostics& d_;
};

}  // namespace

Callee resolveCall(const Program& program, uint32_t module, const Call& call, Diagnostics& diags) {
  return NameResolver(program, diags).resolve(module, call);
}

std::vector<uint32_t> baseChain(const Program& program, uint32_t m) {
  std::vector<uint32_t> chain;
  while (m != kMissing && m < program.modules.size()) {
    if (std::find(chain.begin(), chain.end(), m) != chain.end()) break;
    chain.push_back(m);
    m = m < program.bases.size() ? program.bases[m] : kMissing;
  }
  return chain;
}

Callee findProcedure(const Program& program, uint32_t m, const std::string& name) {
  for (uint32_t b : baseChain(program, m)) {
    const Module& mod = program.modules[b];
    if (const Procedure* pr = mod.find(name))
      return Callee{Callee::Procedure, b, uint32_t(pr - mod.procedures.data()), m};
  }
  return {};
}

std::string qualifiedProcedureName(const Program& program, uint32_t module, uint32_t procedure) {
  return program.modules[module].dottedName + "." + program.modules[module].procedures[procedure].name;
}

}  // namespace hanim::pha
