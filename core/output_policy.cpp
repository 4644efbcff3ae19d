#include "core/output_policy.h"

#include <sys/stat.h>
#include <cerrno>
#include <cstring>

#ifndef HANIM_VERSION
#define HANIM_VERSION "unknown"
#endif

namespace hanim {

namespace {

bool endsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

std::string folderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return "";
  return slash == 0 ? "/" : path.substr(0, slash);
}

void makeFolders(const std::string& dir) {
  if (dir.empty()) return;
  struct stat st;
  if (::stat(dir.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw OutputError(dir, 0, 0, "not a folder, so nothing can be written into it", "io");
    return;
  }
  makeFolders(folderOf(dir));
  if (::mkdir(dir.c_str(), 0777) != 0 && errno != EEXIST)
    throw OutputError(dir, 0, 0, std::string("cannot make the output folder: ") + std::strerror(errno), "io");
}

std::string list(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? (i + 1 == v.size() ? " or " : ", ") : "") + v[i];
  return s;
}

}  // namespace

void prepareOutputFile(const std::string& path, bool force) {
  struct stat st;
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw OutputError(path, 0, 0, "is a folder; give a file name", "io");
    if (!force) throw OutputError(path, 0, 0, kOutputExists, "io.exists");
  }
  makeFolders(folderOf(path));
}

void prepareOutputFolder(const std::string& dir) { makeFolders(dir); }

const OutputFormat& outputFormatOf(const std::string& path, const std::string& requested,
                                   const std::vector<OutputFormat>& formats, const std::string& option) {
  // The longest matching extension decides (".skeleton.xml" before ".xml").
  const OutputFormat* byExtension = nullptr;
  size_t longest = 0;
  for (const OutputFormat& f : formats)
    for (const std::string& e : f.extensions)
      if (endsWith(path, e) && e.size() > longest) byExtension = &f, longest = e.size();
  std::vector<std::string> all;
  for (const OutputFormat& f : formats)
    for (const std::string& e : f.extensions) all.push_back(e + " (" + f.name + ")");
  if (requested.empty()) {
    if (!byExtension)
      throw OutputError(
          path, 0, 0, option + " '" + path + "' names no output format; end it in " + list(all) + ", or give --format",
          "io.extension");
    return *byExtension;
  }
  for (const OutputFormat& f : formats) {
    if (f.name != requested) continue;
    if (byExtension != &f)
      throw OutputError(path, 0, 0,
                        option + " '" + path + "' does not end in " + list(f.extensions) +
                            ", the extension of --format " + f.name +
                            (byExtension ? " (it ends in the extension of " + byExtension->name + ")" : ""),
                        "io.extension");
    return f;
  }
  throw OutputError(path, 0, 0, "unknown output format '" + requested + "'", "io.extension");
}

const char* suiteVersion() { return HANIM_VERSION; }

std::string versionLine(const std::string& tool) { return tool + " " + suiteVersion() + " (H-Anim/OGRE suite)"; }

}  // namespace hanim
