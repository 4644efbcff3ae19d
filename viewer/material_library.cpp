#include "viewer/material_library.h"

#include "core/atomic_file.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>

namespace hanim::viewer {

namespace {

struct Token {
  std::string text;
  int line;
  bool endOfLine;  // last token on its line (attribute values end at the line's end)
};

std::vector<Token> tokenize(const std::string& s) {
  std::vector<Token> out;
  int line = 1;
  size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '\n') {
      if (!out.empty()) out.back().endOfLine = true;
      ++line;
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
    } else if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      i += 2;
      while (i + 1 < s.size() && !(s[i] == '*' && s[i + 1] == '/')) {
        if (s[i] == '\n') ++line;
        ++i;
      }
      i += 2;
    } else if (c == '{' || c == '}') {
      out.push_back({std::string(1, c), line, false});
      ++i;
    } else if (c == '"') {
      size_t j = s.find('"', i + 1);
      if (j == std::string::npos) j = s.size();
      out.push_back({s.substr(i + 1, j - i - 1), line, false});
      i = j + 1;
    } else {
      size_t j = i;
      while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\r' && s[j] != '\n' && s[j] != '{' && s[j] != '}')
        ++j;
      out.push_back({s.substr(i, j - i), line, false});
      i = j;
    }
  }
  if (!out.empty()) out.back().endOfLine = true;
  return out;
}

bool number(const std::string& s, float& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno != 0 || !std::isfinite(d)) return false;
  v = float(d);
  return true;
}

}  // namespace

void MaterialLibrary::loadScript(const std::string& path, Diagnostics& report) {
  std::string text;
  try {
    text = readFile(path);
  } catch (const std::exception& e) {
    report.warning(path, 0, 0, std::string("cannot read material script: ") + e.what(), "material.read");
    return;
  }
  const std::vector<Token> tok = tokenize(text);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  size_t i = 0;
  // skips a { ... } block starting at tok[i] == "{"; returns the index after its "}"
  auto skipBlock = [&](size_t k) {
    int depth = 0;
    for (; k < tok.size(); ++k) {
      if (tok[k].text == "{") ++depth;
      if (tok[k].text == "}" && --depth == 0) return k + 1;
    }
    return k;
  };
  while (i < tok.size()) {
    if (tok[i].text != "material") {
      // abstract/import/shader programs etc.: skip to the end of their block or line
      size_t k = i;
      while (k < tok.size() && tok[k].text != "{" && !tok[k].endOfLine) ++k;
      if (k < tok.size() && tok[k].text == "{") {
        i = skipBlock(k);
      } else if (k + 1 < tok.size() && tok[k + 1].text == "{") {
        i = skipBlock(k + 1);
      } else {
        i = k + 1;
      }
      continue;
    }
    ViewerMaterial m;
    m.line = tok[i].line;
    m.file = path;
    m.scriptDir = dir;
    if (i + 1 >= tok.size() || tok[i + 1].text == "{") {
      report.warning(path, tok[i].line, 0, "material without a name", "material.syntax");
      ++i;
      continue;
    }
    m.name = tok[i + 1].text;
    size_t k = i + 2;
    while (k < tok.size() && tok[k].text != "{") ++k;  // ": parent" inheritance is not followed
    if (k >= tok.size()) {
      report.warning(path, m.line, 0, "material '" + m.name + "' has no body", "material.syntax");
      break;
    }
    // walk the block; remember the nesting to take only technique 0 / pass 0 / texture_unit 0
    std::vector<std::string> stack;
    int techniques = 0, passes = 0, units = 0;
    std::string pending;  // keyword of the block about to open
    size_t end = k;
    int depth = 0;
    for (size_t j = k; j < tok.size(); ++j) {
      const Token& t = tok[j];
      if (t.text == "{") {
        ++depth;
        stack.push_back(pending);
        if (pending == "technique") ++techniques;
        if (pending == "pass") ++passes;
        if (pending == "texture_unit") ++units;
        pending.clear();
        continue;
      }
      if (t.text == "}") {
        --depth;
        if (!stack.empty()) stack.pop_back();
        if (depth == 0) {
          end = j + 1;
          break;
        }
        continue;
      }
      // collect the statement: the keyword and its arguments up to the end of the line
      std::vector<std::string> args;
      size_t e = j;
      while (e < tok.size() && tok[e].text != "{" && tok[e].text != "}") {
        args.push_back(tok[e].text);
        if (tok[e].endOfLine) break;
        ++e;
      }
      if (e < tok.size() && (tok[e].text == "{" || tok[e].text == "}")) --e;
      j = e;
      const std::string& key = args[0];
      if (key == "technique" || key == "pass" || key == "texture_unit") {
        pending = key;
        continue;
      }
      pending = "other";
      // only the first pass of the first technique and its first texture unit are shown
      const bool firstPass =
          techniques == 1 && passes == 1 && stack.size() >= 3 && stack[1] == "technique" && stack[2] == "pass";
      const bool inPass = firstPass && stack.size() == 3;
      const bool inUnit = firstPass && units == 1 && stack.size() == 4 && stack[3] == "texture_unit";
      auto colour = [&](glm::vec4& c, float* fifth) {
        float v[5] = {0, 0, 0, 1, 0};
        size_t n = args.size() - 1;
        if (n == 1 && args[1] == "vertexcolour") return;
        if (n < 3) {
          report.warning(path, t.line, 0, "'" + key + "' needs 3 or 4 numbers", "material.syntax");
          return;
        }
        for (size_t a = 0; a < std::min<size_t>(n, 5); ++a)
          if (!number(args[a + 1], v[a])) {
            report.warning(path, t.line, 0, "'" + key + "': '" + args[a + 1] + "' is not a number", "material.syntax");
            return;
          }
        c = glm::vec4(v[0], v[1], v[2], n >= 4 ? v[3] : 1.0f);
        if (fifth && n >= 5) *fifth = v[4];
        if (fifth && n == 4) {  // "specular r g b shininess"
          c.a = 1.0f;
          *fifth = v[3];
        }
      };
      if (inPass && key == "ambient") colour(m.ambient, nullptr);
      if (inPass && key == "diffuse") colour(m.diffuse, nullptr);
      if (inPass && key == "specular") colour(m.specular, &m.shininess);
      if (inPass && key == "emissive") colour(m.emissive, nullptr);
      if (inUnit && key == "texture" && args.size() >= 2) m.texture = args[1];
      if (inPass && key == "cull_hardware") {
        if (args.size() >= 2 && (args[1] == "clockwise" || args[1] == "anticlockwise" || args[1] == "none"))
          m.cullHardware = args[1];
        else
          report.warning(path, t.line, 0, "'cull_hardware' takes clockwise, anticlockwise or none", "material.syntax");
      }
    }
    if (depth != 0) report.warning(path, m.line, 0, "material '" + m.name + "': unbalanced braces", "material.syntax");
    if (!materials_.count(m.name)) {
      materials_.emplace(m.name, m);
    } else {
      report.warning(path, m.line, 0, "material '" + m.name + "' is defined again; the first definition is kept",
                     "material.duplicate");
    }
    i = std::max(end, i + 1);
    if (depth != 0) break;
  }
}

void MaterialLibrary::loadFolder(const std::string& dir, Diagnostics& report) {
  std::error_code ec;
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".material") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const std::string& f : files) loadScript(f, report);
}

const ViewerMaterial* MaterialLibrary::find(const std::string& name) const {
  auto it = materials_.find(name);
  return it == materials_.end() ? nullptr : &it->second;
}

}  // namespace hanim::viewer
