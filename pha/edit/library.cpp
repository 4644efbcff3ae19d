#include "pha/edit/library.h"

#include "pha/parser.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <sstream>

namespace hanim::pha::edit {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string_view s) {
  std::string o(s);
  for (char& c : o) c = char(std::tolower(static_cast<unsigned char>(c)));
  return o;
}

bool matches(const std::string& name, std::string_view query) {
  const std::string n = lower(name);
  std::istringstream in{lower(query)};
  for (std::string w; in >> w;)
    if (n.find(w) == std::string::npos) return false;
  return true;
}

bool endsWith(const std::string& s, const std::string& e) {
  return s.size() > e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

}  // namespace

std::vector<const LibraryClip*> Library::findClips(std::string_view query) const {
  std::vector<const LibraryClip*> r;
  for (const LibraryClip& c : clips)
    if (matches(c.qualified(), query)) r.push_back(&c);
  return r;
}

std::vector<const LibraryProcedure*> Library::findProcedures(std::string_view query) const {
  std::vector<const LibraryProcedure*> r;
  for (const LibraryProcedure& p : procedures)
    if (matches(p.qualified(), query)) r.push_back(&p);
  return r;
}

Library scanLibrary(const std::string& root, const LoadOptions& options) {
  Library lib;
  lib.root = root;
  std::vector<std::string> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    if (!name.empty() && name[0] == '.') {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file()) files.push_back(it->path().string());
  }
  std::sort(files.begin(), files.end());
  // clip files: per dotted name, the extension R4.4 takes first
  const std::vector<std::string>& exts = clipFileExtensions();
  std::map<std::string, std::pair<size_t, std::string>> clipFiles;  // dotted -> (rank, path)
  for (const std::string& f : files) {
    if (endsWith(f, ".pha")) {
      Diagnostics d;
      const std::string dotted = dottedNameOf(f, root);
      if (auto m = parseModuleFile(f, dotted, d)) {
        for (const Procedure& p : m->procedures) {
          LibraryProcedure e;
          e.module = dotted;
          e.name = p.name;
          e.path = f;
          e.line = p.where.line;
          for (const Param& x : p.params) e.params.push_back(x.name);
          lib.procedures.push_back(std::move(e));
        }
      }
      for (const Diagnostic& x : d.items)
        if (x.severity == Severity::Error) {
          lib.problems.items.push_back(x);
          break;
        }
      continue;
    }
    for (size_t r = 0; r < exts.size(); ++r) {
      if (!endsWith(f, exts[r])) continue;
      const std::string dotted = dottedNameOf(f, root);
      auto [it, fresh] = clipFiles.emplace(dotted, std::make_pair(r, f));
      if (!fresh && r < it->second.first) it->second = {r, f};
      break;
    }
  }
  for (const auto& [dotted, rankPath] : clipFiles) {
    try {
      const SkeletonFile sf = readClipFile(rankPath.second, options);
      for (const Clip& c : sf.clips) {
        LibraryClip e;
        e.file = dotted;
        e.name = c.name;
        e.path = rankPath.second;
        e.seconds = c.length;
        for (const Track& t : c.tracks) e.joints.push_back(t.bone);
        lib.clips.push_back(std::move(e));
      }
    } catch (const InputError& e) {
      lib.problems.items.push_back(e.diagnostic);
    } catch (const std::exception& e) {
      lib.problems.error(rankPath.second, 0, 0, e.what(), "io");
    }
  }
  return lib;
}

}  // namespace hanim::pha::edit
