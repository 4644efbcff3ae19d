#include "pha/loader.h"

#include "core/atomic_file.h"
#include "core/model_input.h"

#include "pha/name_syntax.h"
#include "pha/parser.h"

#include <cerrno>
#include <cstring>

namespace hanim::pha {

namespace {

constexpr uint32_t kMissing = UINT32_MAX;

bool isUnder(const std::string& real, const std::string& realRoot) {
  if (realRoot == "/") return !real.empty() && real[0] == '/';
  return real.size() > realRoot.size() && real.compare(0, realRoot.size(), realRoot) == 0 &&
         real[realRoot.size()] == '/';
}

std::string joinPath(const std::string& dir, const std::string& rel) {
  if (dir.empty() || dir == ".") return rel;
  return dir.back() == '/' ? dir + rel : dir + "/" + rel;
}

std::string relativeOf(const std::string& dotted) {
  std::string rel = dotted;
  for (char& c : rel)
    if (c == '.') c = '/';
  return rel;
}

// One candidate file of a dotted name.
struct Candidate {
  std::string source;  // relative to ROOT
  std::string path;    // ROOT joined with source
  std::string real;    // realpath
};

class Loader {
 public:
  Loader(const LoadOptions& options, Diagnostics& diags)
      : options_(options), diags_(diags), files_(options.files ? *options.files : diskFiles()) {}

  Program run(const std::string& entryFile) {
    Program p;
    p.entryFile = entryFile;
    const RootChoice root = chooseRoot(options_.root, options_.config, entryFile);
    p.root = root.root;
    p.rootOrigin = root.origin;
    while (p.root.size() > 1 && p.root.back() == '/') p.root.pop_back();
    realRoot_ = files_.canonical(p.root);
    if (realRoot_.empty() || files_.kind(realRoot_) != RootFiles::Kind::Folder)
      throw UnreadableInput("ROOT '" + p.root + "' (" + p.rootOrigin +
                            ") is not a readable folder; give --root DIR or set rootDir in pha.config.xml");
    if (!files_.readable(entryFile))
      throw UnreadableInput(
          "cannot read '" + entryFile +
          "': " + (files_.kind(entryFile) != RootFiles::Kind::Missing ? "not a readable file" : std::strerror(ENOENT)));
    const std::string entryReal = files_.canonical(entryFile);
    const std::string entryName = dottedNameOf(entryFile, p.root, files_);
    addModule(p, entryFile, entryReal, entryName);
    p.moduleByName[entryName] = 0;
    p.entry = 0;

    // Breadth-first over the modules vector itself: no recursion, whatever the include depth.
    for (size_t i = 0; i < p.modules.size(); ++i) {
      const size_t includes = p.modules[i].includes.size(), loads = p.modules[i].loads.size();
      p.includeTargets[i].assign(includes, kMissing);
      p.loadTargets[i].assign(loads, kMissing);
      for (size_t k = 0; k < includes; ++k) {
        const Include inc = p.modules[i].includes[k];  // copy: modules may grow below
        if (inc.src.empty()) continue;                 // its syntax error was reported
        p.includeTargets[i][k] = include(p, inc);
      }
      for (size_t k = 0; k < loads; ++k) {
        const Load ld = p.modules[i].loads[k];
        if (ld.src.empty()) continue;
        p.loadTargets[i][k] = load(p, ld);
      }
      if (!p.modules[i].extends.empty()) {
        // R10.12: the base is read as an included module is, and reported at `extends`.
        const Include base{p.modules[i].extendsWhere, p.modules[i].extends};
        p.bases[i] = include(p, base, "R10.12");
      }
    }
    return p;
  }

 private:
  void error(const Location& at, const std::string& message, const std::string& rule) {
    diags_.error(at.fileName(), at.line, at.column, message, rule);
  }

  uint32_t addModule(Program& p, const std::string& path, const std::string& real, const std::string& dotted) {
    std::optional<Module> m;
    try {
      const XmlDocument doc = XmlDocument::parseMemory(files_.read(path, XmlLimits{}.maxFileBytes), path);
      m = parseModule(doc, dotted, diags_);
    } catch (const InputError& e) {
      diags_.items.push_back(e.diagnostic);
    }
    if (!m) {
      m.emplace();
      m->path = path;
      m->dottedName = dotted;
    }
    const uint32_t index = uint32_t(p.modules.size());
    p.modules.push_back(std::move(*m));
    p.includeTargets.emplace_back();
    p.loadTargets.emplace_back();
    p.bases.push_back(kMissing);
    moduleByReal_[real] = index;
    return index;
  }

  // The file `dotted` + `ext` under ROOT, checked not to leave ROOT (D4.5). nullopt when it does
  // not exist; an error (and nullopt, with *refused set) when it resolves outside ROOT.
  std::optional<Candidate> find(const Program& p, const Location& at, const std::string& dotted, const char* ext,
                                bool* refused) {
    Candidate c;
    c.source = relativeOf(dotted) + ext;
    c.path = joinPath(p.root, c.source);
    if (files_.kind(c.path) == RootFiles::Kind::Missing) return std::nullopt;
    c.real = files_.canonical(c.path);
    if (c.real.empty() || !isUnder(c.real, realRoot_)) {
      error(at,
            "'" + c.path + "' resolves to '" + c.real + "', outside ROOT '" + p.root +
                "'; links that leave ROOT are refused",
            "D4.5");
      *refused = true;
      return std::nullopt;
    }
    return c;
  }

  uint32_t include(Program& p, const Include& inc, const char* rule = "R4.5") {
    bool refused = false;
    std::optional<Candidate> c = find(p, inc.where, inc.src, ".pha", &refused);
    if (refused) return kMissing;
    if (!c) {
      error(inc.where,
            "module '" + inc.src + "' not found: there is no file '" + joinPath(p.root, relativeOf(inc.src) + ".pha") +
                "'; " + rootHint(p.root, p.rootOrigin),
            rule);
      return kMissing;
    }
    if (!files_.readable(c->path)) {
      error(inc.where, "module '" + inc.src + "': '" + c->path + "' is not a readable file", "D4.11");
      return kMissing;
    }
    uint32_t index;
    if (auto it = moduleByReal_.find(c->real); it != moduleByReal_.end()) {
      index = it->second;  // R5.1: read once; cycles end here
    } else {
      const size_t errorsBefore = diags_.count(Severity::Error);
      index = addModule(p, c->path, c->real, inc.src);
      if (diags_.count(Severity::Error) > errorsBefore && p.modules[index].procedures.empty() &&
          p.modules[index].tickLength == 0)
        diags_.note(inc.where.fileName(), inc.where.line, inc.where.column,
                    "'" + c->path + "' (included here) is not a valid PHA module", "D4.11");
    }
    p.moduleByName.emplace(inc.src, index);
    return index;
  }

  uint32_t load(Program& p, const Load& ld) {
    std::vector<Candidate> found;
    for (const std::string& ext : clipFileExtensions()) {
      bool refused = false;
      auto c = find(p, ld.where, ld.src, ext.c_str(), &refused);
      if (refused) return kMissing;
      if (c) found.push_back(*c);
    }
    if (found.empty()) {
      const std::string base = joinPath(p.root, relativeOf(ld.src));
      const auto& exts = clipFileExtensions();
      std::string tried;
      for (size_t i = 0; i < exts.size(); ++i)
        tried += std::string(i == 0 ? "" : i + 1 == exts.size() ? " and " : ", ") + "'" + base + exts[i] + "'";
      error(ld.where, "clip file '" + ld.src + "' not found: tried " + tried + "; " + rootHint(p.root, p.rootOrigin),
            "R4.4");
      return kMissing;
    }
    const Candidate& c = found.front();  // R4.4 decision: the first that exists, in that order, wins
    if (found.size() > 1) {
      std::string others;
      for (size_t i = 1; i < found.size(); ++i) others += (i > 1 ? ", '" : "'") + found[i].source + "'";
      diags_.note(ld.where.fileName(), ld.where.line, ld.where.column,
                  "clip file '" + ld.src + "' is read from '" + c.source + "' (also present: " + others + ")", "R4.4");
    }
    if (auto it = clipByReal_.find(c.real); it != clipByReal_.end()) {
      p.clipFileByName.emplace(ld.src, it->second);
      return it->second;  // R5.2
    }
    LoadedClipFile f;
    f.dottedName = ld.src;
    f.source = c.source;
    f.path = c.path;
    // X3D, BVH and binary OGRE clip files are read from disk whatever `files` is. A BVH capture is
    // not kept: what it becomes depends on the model it is retargeted onto (the converter's).
    const bool capture = c.source.size() > 4 && c.source.compare(c.source.size() - 4, 4, ".bvh") == 0;
    const std::string version = options_.clipCache && !capture
                                    ? (binaryOrConverted(c.source) ? diskFiles() : files_).version(c.path)
                                    : std::string();
    if (options_.clipCache) f.data = options_.clipCache->find(c.real, version);
    if (!f.data) {
      f.data = readClipFileAt(ld, c);
      if (options_.clipCache) options_.clipCache->keep(c.real, version, f.data);
    }
    const uint32_t index = uint32_t(p.clipFiles.size());
    p.clipFiles.push_back(std::move(f));
    clipByReal_[c.real] = index;
    p.clipFileByName.emplace(ld.src, index);
    return index;
  }

  static bool isBinarySkeleton(const std::string& source) {
    return source.size() > 9 && source.compare(source.size() - 9, 9, ".skeleton") == 0;
  }
  static bool binaryOrConverted(const std::string& source) { return isX3dClipFile(source) || isBinarySkeleton(source); }

  // The clip file `c` that `ld` names, read or converted (readClipFile); null (with the errors
  // reported at `ld`) when it cannot be used.
  std::shared_ptr<const SkeletonFile> readClipFileAt(const Load& ld, const Candidate& c) {
    try {
      if (isX3dClipFile(c.source) && !options_.x3dClips) {
        error(ld.where,
              "clip file '" + c.path +
                  "' is X3D, and this build of pha has no X3D converter; convert it with x3d2ogre --clips-only",
              "R4.4");
        return nullptr;
      }
      return std::make_shared<const SkeletonFile>(readClipFile(c.path, options_));
    } catch (const InputError& e) {
      error(ld.where, "clip file '" + c.path + "' cannot be used: " + e.what(), "D4.11");
      diags_.items.push_back(e.diagnostic);
      diags_.items.back().severity = Severity::Note;
    } catch (const std::exception& e) {
      error(ld.where, "clip file '" + c.path + "' cannot be used: " + e.what(), "D4.11");
    }
    return nullptr;
  }

  const LoadOptions& options_;
  Diagnostics& diags_;
  const RootFiles& files_;
  std::string realRoot_;
  std::map<std::string, uint32_t> moduleByReal_, clipByReal_;
};

}  // namespace

const std::vector<std::string>& clipFileExtensions() {
  static const std::vector<std::string> kinds = {".skeleton.xml", ".skeleton", ".x3d",    ".x3dv",
                                                 ".wrl",          ".x3dz",     ".x3dvz",  ".wrz",
                                                 ".x3d.gz",       ".x3dv.gz",  ".wrl.gz", ".bvh"};
  return kinds;
}

bool isX3dClipFile(const std::string& source) {
  const auto& kinds = clipFileExtensions();
  for (size_t i = 2; i < kinds.size(); ++i)
    if (source.size() > kinds[i].size() &&
        source.compare(source.size() - kinds[i].size(), kinds[i].size(), kinds[i]) == 0)
      return true;
  return false;
}

std::string dottedNameOf(const std::string& file, const std::string& root) {
  return dottedNameOf(file, root, diskFiles());
}

std::string dottedNameOf(const std::string& file, const std::string& root, const RootFiles& files) {
  const std::string realFile = files.canonical(file), realRoot = files.canonical(root);
  std::string rel;
  if (!realFile.empty() && !realRoot.empty() && isUnder(realFile, realRoot))
    rel = realFile.substr(realRoot == "/" ? 1 : realRoot.size() + 1);
  else
    rel = file.substr(file.find_last_of('/') == std::string::npos ? 0 : file.find_last_of('/') + 1);
  const size_t slash = rel.find_last_of('/');
  const size_t dot = rel.find('.', slash == std::string::npos ? 0 : slash + 1);
  if (dot != std::string::npos && dot > (slash == std::string::npos ? 0 : slash + 1)) rel.erase(dot);
  for (char& c : rel)
    if (c == '/') c = '.';
  return rel;
}

SkeletonFile readClipFile(const std::string& path, const LoadOptions& options) {
  if (isX3dClipFile(path)) {
    if (!options.x3dClips)
      throw InputError(path, 0, 0, "this build has no X3D converter; convert it with x3d2ogre --clips-only", "R4.4");
    return options.x3dClips(path);
  }
  if (path.size() > 9 && path.compare(path.size() - 9, 9, ".skeleton") == 0) {
    // a binary OGRE skeleton: read as the XML OgreXMLConverter makes of it (core/model_input.h)
    const std::string xml = ogreBinaryAsXml(path);
    return readSkeletonXml(XmlDocument::parseMemory(readFile(xml), path));
  }
  const RootFiles& files = options.files ? *options.files : diskFiles();
  return readSkeletonXml(XmlDocument::parseMemory(files.read(path, XmlLimits{}.maxFileBytes), path));
}

Program loadProgram(const std::string& entryFile, const LoadOptions& options, Diagnostics& diags) {
  return Loader(options, diags).run(entryFile);
}

}  // namespace hanim::pha
