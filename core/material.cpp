#include "core/material.h"

#include "core/xml_document.h"

#include <algorithm>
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
    if (m.cullHardware == CullHardware::Anticlockwise) o += "      cull_hardware anticlockwise\n";
    if (m.cullHardware == CullHardware::None) o += "      cull_hardware none\n";
    if (m.alpha < 1.0f) o += "      scene_blend alpha_blend\n      depth_write off\n";
    if (!m.texture.empty()) o += "      texture_unit\n      {\n        texture " + m.texture + "\n      }\n";
    o += "    }\n  }\n}\n\n";
  }
  return o;
}

Material ogrePassDefaults() {
  Material m;
  m.ambient = m.diffuse = glm::vec3(1.0f);
  m.specular = m.emissive = glm::vec3(0.0f);
  m.shininess = 0.0f;
  m.alpha = 1.0f;
  return m;
}

namespace {

struct Token {
  std::string text;
  int line;
  bool brace;  // "{" or "}" (a quoted "{" is a name, not a brace)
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
      out.push_back({std::string(1, c), line, true});
      ++i;
    } else if (c == '"') {
      size_t j = s.find('"', i + 1);
      if (j == std::string_view::npos) j = s.size();
      out.push_back({std::string(s.substr(i + 1, j - i - 1)), line, false});
      line += int(std::count(s.begin() + long(i), s.begin() + long(std::min(j, s.size())), '\n'));
      i = j + 1;
    } else {
      size_t j = i;
      while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j])) && s[j] != '{' && s[j] != '}') ++j;
      out.push_back({std::string(s.substr(i, j - i)), line, false});
      i = j;
    }
  }
  return out;
}

bool isOpen(const Token& t) { return t.brace && t.text == "{"; }
bool isClose(const Token& t) { return t.brace && t.text == "}"; }

/// OGRE reads numbers with a stream: an optional sign, digits, a fraction, an exponent.
bool parseNumber(const std::string& s, float& v) {
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  const auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e && b != e && std::isfinite(v);
}

class ScriptReader {
 public:
  ScriptReader(std::string_view text, const std::string& file, const Material& defaults, Diagnostics& diags)
      : t_(lex(text)), file_(file), defaults_(defaults), diags_(diags) {}

  std::vector<Material> read() {
    std::vector<Material> out;
    while (i_ < t_.size() && !stopped_) {
      if (t_[i_].brace || t_[i_].text != "material") {
        skipTopLevelStatement();
        continue;
      }
      const int line = t_[i_].line;
      if (i_ + 1 >= t_.size() || t_[i_ + 1].brace) {
        warn(line, "material without a name");
        ++i_;
        continue;
      }
      Material m = defaults_;
      m.name = t_[i_ + 1].text;
      m.line = line;
      i_ += 2;
      while (i_ < t_.size() && !isOpen(t_[i_])) ++i_;  // ": BASE" inheritance keeps only the name
      if (i_ >= t_.size()) {
        warn(line, "material '" + m.name + "' has no body");
        break;
      }
      readBody(m);
      out.push_back(std::move(m));
    }
    return out;
  }

 private:
  enum class Block { Material, Technique, Pass, TextureUnit, Other };
  struct Open {
    Block kind;
    bool chosen;  // on the path of the first technique's first pass
    int children = 0;
  };

  void warn(int line, const std::string& message) { diags_.warning(file_, line, 0, message, "material.syntax"); }

  /// `import ...` or a block of its own (vertex_program, abstract pass, ...): skipped whole.
  void skipTopLevelStatement() {
    const int line = t_[i_].line;
    while (i_ < t_.size() && t_[i_].line == line && !isOpen(t_[i_])) ++i_;
    if (i_ >= t_.size() || !isOpen(t_[i_])) return;
    const int open = t_[i_].line;
    int depth = 0;
    for (; i_ < t_.size(); ++i_) {
      if (isOpen(t_[i_])) ++depth;
      if (isClose(t_[i_]) && --depth == 0) break;
    }
    if (depth != 0) {
      warn(open, "unbalanced braces");
      stopped_ = true;
    }
    ++i_;
  }

  /// The body from its "{" (at i_) to the matching "}".
  void readBody(Material& m) {
    std::vector<Open> stack;
    Block pending = Block::Other;  // what the next "{" opens: the kind of the statement before it
    bool textureTaken = false;
    for (; i_ < t_.size(); ++i_) {
      const Token& k = t_[i_];
      if (isOpen(k)) {
        bool chosen = stack.empty();
        if (!stack.empty()) {
          Open& parent = stack.back();
          const bool counted = (pending == Block::Technique && parent.kind == Block::Material) ||
                               (pending == Block::Pass && parent.kind == Block::Technique) ||
                               (pending == Block::TextureUnit && parent.kind == Block::Pass);
          chosen = parent.chosen && counted && (pending == Block::TextureUnit || parent.children++ == 0);
        }
        stack.push_back({stack.empty() ? Block::Material : pending, chosen});
        pending = Block::Other;
        continue;
      }
      if (isClose(k)) {
        stack.pop_back();
        if (stack.empty()) {
          ++i_;
          return;
        }
        continue;
      }
      // A statement: the keyword and its arguments up to the end of the line.
      std::vector<std::string> args;
      size_t j = i_ + 1;
      for (; j < t_.size() && t_[j].line == k.line && !t_[j].brace; ++j) args.push_back(t_[j].text);
      i_ = j - 1;
      const std::string& key = k.text;
      pending = key == "technique"      ? Block::Technique
                : key == "pass"         ? Block::Pass
                : key == "texture_unit" ? Block::TextureUnit
                                        : Block::Other;
      if (stack.empty() || !stack.back().chosen) continue;
      if (stack.back().kind == Block::TextureUnit) {
        if (key == "texture" && !args.empty() && !textureTaken) m.texture = args[0], textureTaken = true;
        continue;
      }
      if (stack.back().kind == Block::Pass) attribute(m, key, args, k.line);
    }
    warn(m.line, "material '" + m.name + "': unbalanced braces");
    stopped_ = true;
  }

  void attribute(Material& m, const std::string& key, const std::vector<std::string>& args, int line) {
    const bool isSpecular = key == "specular";
    glm::vec3* colour = key == "ambient"                                  ? &m.ambient
                        : key == "diffuse"                                ? &m.diffuse
                        : isSpecular                                      ? &m.specular
                        : key == "emissive" || key == "self_illumination" ? &m.emissive
                                                                          : nullptr;
    if (colour) {
      if (!args.empty() && args[0] == "vertexcolour") return;
      if (args.size() < 3) {
        warn(line, "'" + key + "' needs 3 or 4 numbers");
        return;
      }
      float v[5] = {0, 0, 0, 0, 0};
      const size_t used = std::min<size_t>(args.size(), isSpecular ? 5 : 4);
      for (size_t a = 0; a < used; ++a)
        if (!parseNumber(args[a], v[a])) {
          warn(line, "'" + key + "': '" + args[a] + "' is not a number");
          return;
        }
      *colour = glm::vec3(v[0], v[1], v[2]);
      if (key == "diffuse" && used == 4) m.alpha = v[3];
      if (isSpecular && used >= 4) m.shininess = v[used - 1];
      return;
    }
    if (key == "cull_hardware") {
      const std::string v = args.empty() ? std::string() : args[0];
      if (v == "clockwise")
        m.cullHardware = CullHardware::Clockwise;
      else if (v == "anticlockwise")
        m.cullHardware = CullHardware::Anticlockwise;
      else if (v == "none")
        m.cullHardware = CullHardware::None;
      else
        warn(line, "'cull_hardware' takes clockwise, anticlockwise or none");
    }
  }

  std::vector<Token> t_;
  const std::string& file_;
  const Material& defaults_;
  Diagnostics& diags_;
  size_t i_ = 0;
  bool stopped_ = false;
};

}  // namespace

std::vector<Material> readMaterialScript(std::string_view text, const std::string& file, const Material& defaults,
                                         Diagnostics& diags) {
  return ScriptReader(text, file, defaults, diags).read();
}

std::vector<Material> readMaterialScript(std::string_view text, const std::string& file) {
  Diagnostics diags;
  std::vector<Material> m = readMaterialScript(text, file, Material{}, diags);
  if (!diags.items.empty()) {
    const Diagnostic& d = diags.items.front();
    throw std::runtime_error(file + ":" + std::to_string(d.line) + ": " + d.message);
  }
  return m;
}

}  // namespace hanim
