#include "core/material_library.h"

#include "core/atomic_file.h"

#include <algorithm>
#include <filesystem>
#include <vector>

namespace fs = std::filesystem;

namespace hanim {

void MaterialLibrary::loadScript(const std::string& path, Diagnostics& report) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  if (!ec && !scriptsRead_.insert(canonical.string()).second) return;
  std::string text;
  try {
    text = readFile(path);
  } catch (const std::exception& e) {
    report.warning(path, 0, 0, std::string("cannot read material script: ") + e.what(), "material.read");
    return;
  }
  addScript(text, path, fs::path(path).parent_path().string(), report);
}

void MaterialLibrary::addScript(std::string_view text, const std::string& file, const std::string& scriptDir,
                                Diagnostics& report) {
  for (Material& m : readMaterialScript(text, file, ogrePassDefaults(), report)) {
    if (materials_.count(m.name)) {
      report.warning(file, m.line, 0, "material '" + m.name + "' is defined again; the first definition is kept",
                     "material.duplicate");
      continue;
    }
    const std::string name = m.name;
    materials_.emplace(name, ScriptMaterial{std::move(m), file, scriptDir});
  }
}

void MaterialLibrary::loadFolder(const std::string& dir, Diagnostics& report) {
  std::error_code ec;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".material") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const std::string& f : files) loadScript(f, report);
}

const ScriptMaterial* MaterialLibrary::find(const std::string& name) const {
  auto it = materials_.find(name);
  return it == materials_.end() ? nullptr : &it->second;
}

}  // namespace hanim
