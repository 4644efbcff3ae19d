#include "pha/config.h"

#include "core/atomic_file.h"
#include "core/xml_document.h"
#include "pha/name_syntax.h"

#include <sys/stat.h>
#include <unistd.h>
#include <sstream>

namespace hanim::pha {

namespace {

std::string parentDir(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string joinPath(const std::string& dir, const std::string& rel) {
  if (!rel.empty() && rel[0] == '/') return rel;
  if (dir.empty() || dir == ".") return rel;
  return dir.back() == '/' ? dir + rel : dir + "/" + rel;
}

bool isFile(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

/// The value of a setting: its `value` attribute, else its only attribute, else its text.
std::optional<std::string> settingValue(const xmlNode* n) {
  if (auto v = attribute(n, "value")) return v;
  int count = 0;
  for (const xmlAttr* a = n->properties; a; a = a->next) ++count;
  if (count == 1) return attribute(n, reinterpret_cast<const char*>(n->properties->name));
  if (count > 1) return std::nullopt;
  xmlChar* t = xmlNodeGetContent(n);
  std::string s = t ? reinterpret_cast<const char*>(t) : "";
  xmlFree(t);
  const size_t b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  if (b == std::string::npos) return std::nullopt;
  return s.substr(b, e - b + 1);
}

}  // namespace

Config readConfig(const std::string& path, Diagnostics& diags) {
  Config c;
  c.path = path;
  XmlDocument doc;
  try {
    doc = XmlDocument::parseFile(path);
  } catch (const InputError& e) {
    diags.items.push_back(e.diagnostic);
    return c;
  }
  const std::string dir = parentDir(path);
  static const std::vector<std::string> known = {"rootDir", "model", "material", "transition", "file", "arg"};
  for (const xmlNode* n = doc.root() ? doc.root()->children : nullptr; n; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    const std::string name(nodeName(n));
    bool isKnown = false;
    for (const std::string& k : known) isKnown = isKnown || k == name;
    if (!isKnown) {
      const auto near = nearestNames(name, known, 1);
      diags.warning(
          path, lineOf(n), doc.columnOf(n),
          "unknown setting '" + name + "' ignored" + (near.empty() ? "" : "; did you mean '" + near[0] + "'?"),
          "R11.4");
      continue;
    }
    if (name == "arg") {
      auto argName = attribute(n, "name");
      auto argValue = attribute(n, "value");
      if (!argName || argName->empty() || !argValue)
        diags.error(path, lineOf(n), doc.columnOf(n),
                    "'arg' must have a name and a value attribute: <arg name=\"steps\" value=\"6\"/> (R10.2)", "R11.4");
      else
        c.arguments.emplace_back(*argName, *argValue);
      continue;
    }
    const std::optional<std::string> value = settingValue(n);
    if (!value) {
      diags.error(path, lineOf(n), doc.columnOf(n), "'" + name + "' must carry its value in a value attribute",
                  "R11.4");
      continue;
    }
    if (name == "rootDir") {
      c.rootDir = joinPath(dir, *value);
    } else if (name == "model") {
      c.model = *value;
    } else if (name == "material") {
      c.material = *value;
    } else if (name == "transition") {
      if (*value == "1" || *value == "2" || *value == "3")
        c.transition = (*value)[0] - '0';
      else
        diags.error(path, lineOf(n), doc.columnOf(n),
                    "transition=\"" + *value + "\" must be 1, 2 or 3 (blend mode, R7.4)", "R11.4");
    } else {
      c.file = *value;
    }
  }
  if (!c.file.empty()) c.file = joinPath(c.rootDir.empty() ? dir : c.rootDir, c.file);
  const std::string resources = joinPath(dir, "resources.cfg");
  if (isFile(resources)) c.resourceDirs = readResourcesCfg(resources, diags);
  return c;
}

std::vector<std::string> readResourcesCfg(const std::string& path, Diagnostics& diags) {
  std::vector<std::string> dirs;
  std::string text;
  try {
    text = readFile(path);
  } catch (const std::exception& e) {
    diags.error(path, 0, 0, e.what(), "io");
    return dirs;
  }
  const std::string base = parentDir(path);
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
    const size_t s = line.find_first_not_of(" \t");
    if (s == std::string::npos || line[s] == '#' || line[s] == '[') continue;
    line = line.substr(s);
    const size_t eq = line.find('=');
    if (eq == std::string::npos) {
      diags.warning(path, n, 1, "expected TYPE=LOCATION (e.g. FileSystem=models)", "R11.4");
      continue;
    }
    const std::string kind = line.substr(0, eq), loc = line.substr(eq + 1);
    if (kind != "FileSystem") {
      diags.warning(path, n, 1, "resource kind '" + kind + "' is not supported (only FileSystem)", "R11.4");
      continue;
    }
    dirs.push_back(joinPath(base, loc));
  }
  return dirs;
}

std::string findConfig(const std::string& programFile) {
  char buf[4096];
  std::string dir = parentDir(programFile);
  if (dir.empty() || dir[0] != '/') {
    if (!::getcwd(buf, sizeof buf)) return {};
    dir = dir == "." ? std::string(buf) : std::string(buf) + "/" + dir;
  }
  for (int depth = 0; depth < 256; ++depth) {
    const std::string candidate = (dir == "/" ? "" : dir) + "/pha.config.xml";
    if (isFile(candidate)) return candidate;
    if (dir == "/" || dir.empty()) break;
    dir = parentDir(dir);
  }
  return {};
}

RootChoice chooseRoot(const std::string& cliRoot, const Config& config, const std::string& programFile) {
  if (!cliRoot.empty()) return {cliRoot, "--root"};
  if (!config.rootDir.empty()) return {config.rootDir, "rootDir of " + config.path};
  return {parentDir(programFile), "the program's folder"};
}

std::string rootHint(const std::string& root, const std::string& origin) {
  return "ROOT is '" + root + "' (" + origin + "); give --root DIR or set rootDir in pha.config.xml";
}

}  // namespace hanim::pha
