#include "core/material.h"

#include "core/xml_document.h"

#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>

namespace hanim {

namespace {

void checkToken(const std::string& s, const std::string& what) {
  if (s.empty()) throw std::invalid_argument(what + " is empty");
  for (char c : s)
    if (std::isspace(static_cast<unsigned char>(c)) || c == '{' || c == '}' || c == '"' || c == '\'')
      throw std::invalid_argument(what + " '" + s + "' contains whitespace, a quote or a brace");
}

void checkFinite(const glm::vec3& v, const std::string& what) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    throw std::invalid_argument(what + " is not finite");
}

}  // namespace

std::string writeMaterialScript(const std::vector<Material>& materials) {
  std::string o;
  std::set<std::string> names;
  auto rgb = [&](const glm::vec3& c) { o += formatFloat(c.r) + " " + formatFloat(c.g) + " " + formatFloat(c.b); };
  for (const Material& m : materials) {
    checkToken(m.name, "material name");
    if (!names.insert(m.name).second) throw std::invalid_argument("material name '" + m.name + "' used twice");
    if (!m.texture.empty()) checkToken(m.texture, "texture file");
    checkFinite(m.diffuse, "diffuse of " + m.name);
    checkFinite(m.ambient, "ambient of " + m.name);
    checkFinite(m.specular, "specular of " + m.name);
    checkFinite(m.emissive, "emissive of " + m.name);
    if (!std::isfinite(m.shininess) || !std::isfinite(m.alpha))
      throw std::invalid_argument("shininess/alpha of " + m.name + " is not finite");
    o += "material " + m.name + "\n{\n  technique\n  {\n    pass\n    {\n";
    o += "      ambient ";
    rgb(m.ambient);
    o += "\n      diffuse ";
    rgb(m.diffuse);
    o += " " + formatFloat(m.alpha) + "\n      specular ";
    rgb(m.specular);
    o += " " + formatFloat(m.shininess) + "\n      emissive ";
    rgb(m.emissive);
    o += "\n";
    if (m.alpha < 1.0f) o += "      scene_blend alpha_blend\n      depth_write off\n";
    if (!m.texture.empty()) o += "      texture_unit\n      {\n        texture " + m.texture + "\n      }\n";
    o += "    }\n  }\n}\n\n";
  }
  return o;
}

namespace {

struct Token {
  std::string text;
  int line;
};

std::vector<Token> lex(std::string_view s) {
  std::vector<Token> out;
  int line = 1;
  size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      i += 2;
      while (i + 1 < s.size() && !(s[i] == '*' && s[i + 1] == '/')) line += s[i++] == '\n';
      i += 2;
    } else if (c == '{' || c == '}') {
      out.push_back({std::string(1, c), line});
      ++i;
    } else if (c == '"') {
      size_t j = s.find('"', i + 1);
      if (j == std::string_view::npos) j = s.size();
      out.push_back({std::string(s.substr(i + 1, j - i - 1)), line});
      i = j + 1;
    } else {
      size_t j = i;
      while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j])) && s[j] != '{' && s[j] != '}') ++j;
      out.push_back({std::string(s.substr(i, j - i)), line});
      i = j;
    }
  }
  return out;
}

}  // namespace

std::vector<Material> readMaterialScript(std::string_view text, const std::string& file) {
  std::vector<Token> t = lex(text);
  std::vector<Material> out;
  auto fail = [&](int line, const std::string& msg) -> void {
    throw std::runtime_error(file + ":" + std::to_string(line) + ": " + msg);
  };
  // Groups tokens into lines of the same source line for attribute parsing.
  size_t i = 0;
  auto number = [&](const Token& k) -> float {
    float v = 0;
    auto r = std::from_chars(k.text.data(), k.text.data() + k.text.size(), v);
    if (r.ec != std::errc() || r.ptr != k.text.data() + k.text.size() || !std::isfinite(v))
      fail(k.line, "'" + k.text + "' is not a number");
    return v;
  };
  while (i < t.size()) {
    if (t[i].text != "material") {
      // Other top-level statements: a one-line one (`import * from "x.material"`) is skipped with
      // its line; a block (vertex_program, abstract pass ...) with its header and body.
      const int line = t[i].line;
      while (i < t.size() && t[i].line == line && t[i].text != "{") ++i;
      if (i >= t.size() || t[i].text != "{") continue;
      int depth = 0;
      for (; i < t.size(); ++i) {
        if (t[i].text == "{")
          ++depth;
        else if (t[i].text == "}" && --depth == 0)
          break;
      }
      if (depth != 0) fail(t.empty() ? 0 : t.back().line, "unbalanced braces");
      ++i;
      continue;
    }
    const int startLine = t[i].line;
    if (i + 1 >= t.size()) fail(startLine, "material without a name");
    Material m;
    m.name = t[i + 1].text;
    i += 2;
    while (i < t.size() && t[i].text != "{") ++i;  // ": Base" inheritance
    if (i >= t.size()) fail(startLine, "material '" + m.name + "' has no body");
    int depth = 0;
    int techniques = 0, passes = 0;
    int techDepth = -1, passDepth = -1;
    bool inFirstPass = false;
    for (; i < t.size(); ++i) {
      const Token& k = t[i];
      if (k.text == "{") {
        ++depth;
        continue;
      }
      if (k.text == "}") {
        if (depth == passDepth) inFirstPass = false, passDepth = -1;
        if (depth == techDepth) techDepth = -1;
        if (--depth == 0) break;
        continue;
      }
      if (k.text == "technique" && techDepth < 0 && depth == 1) {
        ++techniques;
        techDepth = depth + 1;
        continue;
      }
      if (k.text == "pass" && techDepth == depth && techniques == 1) {
        ++passes;
        passDepth = depth + 1;
        inFirstPass = passes == 1;
        continue;
      }
      if (!inFirstPass || depth != passDepth) {
        if (k.text == "texture" && inFirstPass && i + 1 < t.size() && m.texture.empty()) m.texture = t[i + 1].text;
        continue;
      }
      // Attribute: its arguments are the following tokens on the same line.
      std::vector<Token> args;
      size_t j = i + 1;
      while (j < t.size() && t[j].line == k.line && t[j].text != "{" && t[j].text != "}") args.push_back(t[j++]);
      auto colour = [&](glm::vec3& c, float* fourth) {
        if (!args.empty() && args[0].text == "vertexcolour") return;
        for (size_t a = 0; a < args.size() && a < 3; ++a) c[int(a)] = number(args[a]);
        if (fourth && args.size() >= 4) *fourth = number(args[3]);
      };
      if (k.text == "ambient")
        colour(m.ambient, nullptr);
      else if (k.text == "diffuse")
        colour(m.diffuse, &m.alpha);
      else if (k.text == "specular") {
        // `specular r g b shininess` or `specular r g b a shininess`: the shininess is the last
        colour(m.specular, nullptr);
        if (args.size() >= 4 && args[0].text != "vertexcolour") m.shininess = number(args.back());
      }
      else if (k.text == "emissive" || k.text == "self_illumination")
        colour(m.emissive, nullptr);
      i = j - 1;
    }
    if (depth != 0) fail(startLine, "material '" + m.name + "': unbalanced braces");
    ++i;
    out.push_back(m);
  }
  return out;
}

}  // namespace hanim
