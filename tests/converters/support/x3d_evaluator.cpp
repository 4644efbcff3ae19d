// Independent X3D evaluator (see the header). Written from the X3D/H-Anim text (hanim.md §4.1,
// §5, §6), not from the converter: own parsing of attributes, own quaternions and slerp, own
// matrices.
#include "tests/converters/support/x3d_evaluator.h"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

namespace hanim::test {

namespace {

// ---- tiny maths (double, column vectors) --------------------------------------------------------

struct Q {
  double w = 1, x = 0, y = 0, z = 0;
};
Q mul(const Q& a, const Q& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
Q axisAngle(double x, double y, double z, double a) {
  const double n = std::sqrt(x * x + y * y + z * z);
  if (n == 0) return {};
  const double s = std::sin(a / 2) / n;
  return {std::cos(a / 2), x * s, y * s, z * s};
}
Q slerpQ(Q a, Q b, double u) {
  double d = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  if (d < 0) b = {-b.w, -b.x, -b.y, -b.z}, d = -d;
  double ka, kb;
  if (d > 0.9999999) {
    ka = 1 - u, kb = u;
  } else {
    const double th = std::acos(std::min(1.0, d));
    ka = std::sin((1 - u) * th) / std::sin(th);
    kb = std::sin(u * th) / std::sin(th);
  }
  Q r{ka * a.w + kb * b.w, ka * a.x + kb * b.x, ka * a.y + kb * b.y, ka * a.z + kb * b.z};
  const double n = std::sqrt(r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z);
  return {r.w / n, r.x / n, r.y / n, r.z / n};
}
glm::dmat4 rotM(const Q& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  glm::dmat4 m(1.0);
  // column-major: m[col][row]
  m[0][0] = 1 - 2 * (y * y + z * z), m[0][1] = 2 * (x * y + w * z), m[0][2] = 2 * (x * z - w * y);
  m[1][0] = 2 * (x * y - w * z), m[1][1] = 1 - 2 * (x * x + z * z), m[1][2] = 2 * (y * z + w * x);
  m[2][0] = 2 * (x * z + w * y), m[2][1] = 2 * (y * z - w * x), m[2][2] = 1 - 2 * (x * x + y * y);
  return m;
}
glm::dmat4 transM(const glm::dvec3& t) {
  glm::dmat4 m(1.0);
  m[3] = glm::dvec4(t, 1.0);
  return m;
}
glm::dmat4 scaleM(const glm::dvec3& s) {
  glm::dmat4 m(1.0);
  m[0][0] = s.x, m[1][1] = s.y, m[2][2] = s.z;
  return m;
}

std::vector<double> nums(const std::string& s) {
  std::vector<double> v;
  const char* p = s.c_str();
  while (*p) {
    while (*p && (std::isspace(static_cast<unsigned char>(*p)) || *p == ',')) ++p;
    if (!*p) break;
    char* e = nullptr;
    double d = std::strtod(p, &e);
    if (e == p) throw std::runtime_error("evaluator: bad number in '" + s.substr(0, 40) + "'");
    v.push_back(d);
    p = e;
  }
  return v;
}

std::string attr(const xmlNode* n, const char* a) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(a));
  if (!v) return {};
  std::string s = reinterpret_cast<const char*>(v);
  xmlFree(v);
  return s;
}
bool hasAttr(const xmlNode* n, const char* a) { return xmlHasProp(n, reinterpret_cast<const xmlChar*>(a)) != nullptr; }
std::string name(const xmlNode* n) { return reinterpret_cast<const char*>(n->name); }
std::vector<const xmlNode*> elements(const xmlNode* n) {
  std::vector<const xmlNode*> v;
  for (const xmlNode* c = n->children; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE) v.push_back(c);
  return v;
}

std::string strip(std::string f) {
  if (f.rfind("set_", 0) == 0) f = f.substr(4);
  if (f.size() > 8 && f.substr(f.size() - 8) == "_changed") f = f.substr(0, f.size() - 8);
  return f;
}

struct Fields {
  glm::dvec3 t{0}, c{0}, s{1};
  Q r, so;
};

glm::dmat4 matrixOf(const Fields& f) {
  return transM(f.t) * transM(f.c) * rotM(f.r) * rotM(f.so) * scaleM(f.s) * glm::inverse(rotM(f.so)) * transM(-f.c);
}

Fields readFields(const xmlNode* n) {
  Fields f;
  auto v3 = [&](const char* a, glm::dvec3& out) {
    if (!hasAttr(n, a)) return;
    auto v = nums(attr(n, a));
    if (v.size() == 3) out = {v[0], v[1], v[2]};
  };
  auto rot = [&](const char* a, Q& out) {
    if (!hasAttr(n, a)) return;
    auto v = nums(attr(n, a));
    if (v.size() == 4) out = axisAngle(v[0], v[1], v[2], v[3]);
  };
  v3("translation", f.t);
  v3("center", f.c);
  v3("scale", f.s);
  rot("rotation", f.r);
  rot("scaleOrientation", f.so);
  return f;
}

/// A channel: an interpolator's keys (fractions) and values.
struct Channel {
  std::vector<double> key;
  std::vector<Q> rot;
  std::vector<glm::dvec3> pos;
  bool isRot = true;
  double cycle = 1;  // seconds per fraction unit (OrientationInterpolator keys × cycleInterval)
  /// ScalarInterpolators between the TimeSensor and this interpolator, in order: (keys, values).
  std::vector<std::pair<std::vector<double>, std::vector<double>>> warps;
};

/// A ScalarInterpolator's value at fraction f: linear between keys, the first/last value outside;
/// at a repeated key (a step) the later value.
double sampleScalar(const std::vector<double>& k, const std::vector<double>& v, double f) {
  if (k.empty()) return f;
  if (f < k.front()) return v.front();
  if (f >= k.back()) return v.back();
  size_t i = 1;
  while (i < k.size() && k[i] <= f) ++i;
  return v[i - 1] + (v[i] - v[i - 1]) * (f - k[i - 1]) / (k[i] - k[i - 1]);
}

double warped(const Channel& c, double f) {
  for (const auto& [k, v] : c.warps) f = sampleScalar(k, v, f);
  return f;
}

Q sampleRot(const Channel& c, double f) {
  f = warped(c, f);
  const auto& k = c.key;
  if (f <= k.front()) return c.rot.front();
  if (f >= k.back()) return c.rot.back();
  size_t i = 1;
  while (i < k.size() && k[i] <= f) ++i;
  return slerpQ(c.rot[i - 1], c.rot[i], (f - k[i - 1]) / (k[i] - k[i - 1]));
}
glm::dvec3 samplePos(const Channel& c, double f) {
  f = warped(c, f);
  const auto& k = c.key;
  if (f <= k.front()) return c.pos.front();
  if (f >= k.back()) return c.pos.back();
  size_t i = 1;
  while (i < k.size() && k[i] <= f) ++i;
  const double u = (f - k[i - 1]) / (k[i] - k[i - 1]);
  return c.pos[i - 1] + (c.pos[i] - c.pos[i - 1]) * u;
}

}  // namespace

struct X3dEvaluator::Impl {
  std::vector<xmlDocPtr> docs;
  std::vector<Joint> joints;
  std::vector<const xmlNode*> jointEl;
  std::vector<Fields> rest;
  Fields humanoid;
  std::vector<ClipInfo> clips;
  // per clip: joint -> (rotation channel, translation channel); motion clips use frames instead
  struct ClipData {
    std::map<int, Channel> rot, pos;
    double cycle = 1;
  };
  std::vector<ClipData> data;
  std::vector<glm::dvec3> skin;
  std::vector<std::vector<std::pair<int, double>>> weights;

  ~Impl() {
    for (auto d : docs) xmlFreeDoc(d);
  }

  xmlDocPtr open(const std::string& path) {
    xmlDocPtr d = xmlReadFile(path.c_str(), nullptr, XML_PARSE_NONET | XML_PARSE_NOWARNING | XML_PARSE_NOERROR);
    if (!d) throw std::runtime_error("evaluator: cannot parse " + path);
    docs.push_back(d);
    return d;
  }

  static void collectDefs(const xmlNode* n, std::map<std::string, const xmlNode*>& defs, bool intoProtos) {
    for (const xmlNode* c : elements(n)) {
      if (!intoProtos && (name(c) == "ProtoDeclare" || name(c) == "ExternProtoDeclare")) continue;
      if (hasAttr(c, "DEF")) defs[attr(c, "DEF")] = c;
      collectDefs(c, defs, intoProtos);
    }
  }

  static const xmlNode* findFirst(const xmlNode* n, const std::string& type) {
    for (const xmlNode* c : elements(n)) {
      if (name(c) == type && !hasAttr(c, "USE")) return c;
      if (name(c) == "ProtoDeclare" || name(c) == "ExternProtoDeclare") continue;
      if (const xmlNode* f = findFirst(c, type)) return f;
    }
    return nullptr;
  }

  void addJoint(const xmlNode* j, int parent) {
    const int me = int(joints.size());
    joints.push_back({attr(j, "name"), attr(j, "DEF"), parent});
    jointEl.push_back(j);
    rest.push_back(readFields(j));
    for (const xmlNode* c : elements(j))
      if (name(c) == "HAnimJoint" && !hasAttr(c, "USE")) addJoint(c, me);
  }

  Channel readInterp(const xmlNode* e, double cycle) {
    Channel c;
    c.isRot = name(e) == "OrientationInterpolator";
    c.key = nums(attr(e, "key"));
    auto v = nums(attr(e, "keyValue"));
    const size_t per = c.isRot ? 4 : 3;
    const size_t n = std::min(c.key.size(), v.size() / per);
    c.key.resize(n);
    for (size_t i = 0; i < n; ++i) {
      if (c.isRot)
        c.rot.push_back(axisAngle(v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]));
      else
        c.pos.push_back({v[3 * i], v[3 * i + 1], v[3 * i + 2]});
    }
    c.cycle = cycle;
    return c;
  }

  void load(const std::string& path) {
    xmlDocPtr d = open(path);
    const xmlNode* root = xmlDocGetRootElement(d);
    const xmlNode* scene = nullptr;
    for (const xmlNode* c : elements(root))
      if (name(c) == "Scene") scene = c;
    if (!scene) throw std::runtime_error("evaluator: no Scene");
    const xmlNode* h = findFirst(scene, "HAnimHumanoid");
    if (!h) throw std::runtime_error("evaluator: no HAnimHumanoid");
    humanoid = readFields(h);
    for (const xmlNode* c : elements(h))
      if (name(c) == "HAnimJoint" && !hasAttr(c, "USE") && attr(c, "containerField") != "joints") addJoint(c, -1);
    std::map<std::string, const xmlNode*> defs;
    collectDefs(scene, defs, false);
    // Skin
    const xmlNode* coord = nullptr;
    for (const xmlNode* c : elements(h))
      if ((name(c) == "Coordinate" || name(c) == "CoordinateDouble") && attr(c, "containerField") == "skinCoord")
        coord = hasAttr(c, "USE") ? defs[attr(c, "USE")] : c;
    if (coord) {
      auto p = nums(attr(coord, "point"));
      for (size_t i = 0; i + 2 < p.size(); i += 3) skin.push_back({p[i], p[i + 1], p[i + 2]});
      weights.resize(skin.size());
      for (size_t j = 0; j < joints.size(); ++j) {
        auto idx = nums(attr(jointEl[j], "skinCoordIndex"));
        auto w = nums(attr(jointEl[j], "skinCoordWeight"));
        for (size_t k = 0; k < idx.size(); ++k) {
          const long i = long(idx[k]);
          if (i >= 0 && size_t(i) < skin.size()) weights[size_t(i)].push_back({int(j), k < w.size() ? w[k] : 1.0});
        }
      }
    }
    std::map<const xmlNode*, int> jointOf;
    for (size_t j = 0; j < jointEl.size(); ++j) jointOf[jointEl[j]] = int(j);

    // Routes of the main file: (fromDEF, field) -> list of (toDEF, field).
    struct R {
      std::string fn, ff, tn, tf;
    };
    std::vector<R> routes;
    std::function<void(const xmlNode*)> gather = [&](const xmlNode* n) {
      for (const xmlNode* c : elements(n)) {
        if (name(c) == "ROUTE")
          routes.push_back(
              {attr(c, "fromNode"), strip(attr(c, "fromField")), attr(c, "toNode"), strip(attr(c, "toField"))});
        else if (name(c) != "ProtoDeclare" && name(c) != "ExternProtoDeclare")
          gather(c);
      }
    };
    gather(scene);

    // TimeSensors of the main file.
    for (const auto& [def, el] : defs) (void)def, (void)el;
    std::vector<const xmlNode*> order;
    std::function<void(const xmlNode*)> walk = [&](const xmlNode* n) {
      for (const xmlNode* c : elements(n)) {
        if (name(c) == "ProtoDeclare" || name(c) == "ExternProtoDeclare") continue;
        order.push_back(c);
        walk(c);
      }
    };
    walk(scene);
    for (const xmlNode* ts : order) {
      if (name(ts) != "TimeSensor" || hasAttr(ts, "USE")) continue;
      ClipData cd;
      cd.cycle = hasAttr(ts, "cycleInterval") ? nums(attr(ts, "cycleInterval"))[0] : 1.0;
      const std::string tdef = attr(ts, "DEF");
      // fraction_changed -> (ScalarInterpolator: a time warp)* -> Orientation/PositionInterpolator
      // -> a joint's rotation or translation.
      std::function<void(const std::string&, const std::string&, std::vector<const xmlNode*>)> follow =
          [&](const std::string& from, const std::string& field, std::vector<const xmlNode*> warps) {
            if (warps.size() > 8) return;
            for (const R& r1 : routes) {
              if (r1.fn != from || r1.ff != field || r1.tf != "fraction") continue;
              const xmlNode* next = defs.count(r1.tn) ? defs[r1.tn] : nullptr;
              if (!next) continue;
              if (name(next) == "ScalarInterpolator") {
                if (std::find(warps.begin(), warps.end(), next) != warps.end()) continue;
                auto w = warps;
                w.push_back(next);
                follow(r1.tn, "value", w);
                continue;
              }
              if (name(next) != "OrientationInterpolator" && name(next) != "PositionInterpolator") continue;
              for (const R& r2 : routes) {
                if (r2.fn != r1.tn || r2.ff != "value") continue;
                const xmlNode* target = defs.count(r2.tn) ? defs[r2.tn] : nullptr;
                if (!target || !jointOf.count(target)) continue;
                Channel c = readInterp(next, cd.cycle);
                for (const xmlNode* w : warps) {
                  auto k = nums(attr(w, "key")), v = nums(attr(w, "keyValue"));
                  const size_t n = std::min(k.size(), v.size());
                  k.resize(n), v.resize(n);
                  c.warps.push_back({k, v});
                }
                if (r2.tf == "rotation" && c.isRot) cd.rot[jointOf[target]] = c;
                if (r2.tf == "translation" && !c.isRot) cd.pos[jointOf[target]] = c;
              }
            }
          };
      follow(tdef, "fraction", {});
      if (cd.rot.empty() && cd.pos.empty()) continue;
      clips.push_back({tdef, cd.cycle});
      data.push_back(cd);
    }
    // Animation inside an (Extern)Proto instance: body TimeSensor -> body interpolators whose
    // value_changed IS an instance field routed to joints (BoxMan + LOA1_WalkAnimation).
    for (const xmlNode* inst : order) {
      if (name(inst) != "ProtoInstance") continue;
      const std::string pname = attr(inst, "name"), idef = attr(inst, "DEF");
      const xmlNode* decl = nullptr;
      for (const xmlNode* c : order)
        if (name(c) == "ProtoDeclare" && attr(c, "name") == pname) decl = c;
      for (const xmlNode* c : elements(scene))
        if (!decl && name(c) == "ProtoDeclare" && attr(c, "name") == pname) decl = c;
      std::string declFile = path;
      for (const xmlNode* c : elements(scene)) {
        if (decl || name(c) != "ExternProtoDeclare" || attr(c, "name") != pname) continue;
        // take the .x3d url that exists next to the file
        const std::string urls = attr(c, "url");
        size_t p = 0;
        while ((p = urls.find('"', p)) != std::string::npos) {
          const size_t q = urls.find('"', p + 1);
          std::string u = urls.substr(p + 1, q - p - 1);
          p = q + 1;
          const std::string file = u.substr(0, u.find('#'));
          if (file.find("://") != std::string::npos || file.size() < 4 || file.substr(file.size() - 4) != ".x3d")
            continue;
          const std::string full = path.substr(0, path.find_last_of('/') + 1) + file;
          if (FILE* f = std::fopen(full.c_str(), "r")) {
            std::fclose(f);
            xmlDocPtr od = open(full);
            const xmlNode* oroot = xmlDocGetRootElement(od);
            for (const xmlNode* s : elements(oroot))
              if (name(s) == "Scene")
                for (const xmlNode* pd : elements(s))
                  if (name(pd) == "ProtoDeclare" && attr(pd, "name") == pname) decl = pd, declFile = full;
            break;
          }
        }
      }
      if (!decl) continue;
      // defaults and fieldValues
      std::map<std::string, std::string> values;
      for (const xmlNode* c : elements(decl))
        if (name(c) == "ProtoInterface")
          for (const xmlNode* f : elements(c))
            if (hasAttr(f, "value")) values[attr(f, "name")] = attr(f, "value");
      for (const xmlNode* fv : elements(inst))
        if (name(fv) == "fieldValue" && hasAttr(fv, "value")) values[attr(fv, "name")] = attr(fv, "value");
      const xmlNode* body = nullptr;
      for (const xmlNode* c : elements(decl))
        if (name(c) == "ProtoBody") body = c;
      if (!body) continue;
      std::map<std::string, const xmlNode*> bdefs;
      collectDefs(body, bdefs, true);
      std::vector<R> broutes;
      std::function<void(const xmlNode*)> g2 = [&](const xmlNode* n) {
        for (const xmlNode* c : elements(n)) {
          if (name(c) == "ROUTE")
            broutes.push_back(
                {attr(c, "fromNode"), strip(attr(c, "fromField")), attr(c, "toNode"), strip(attr(c, "toField"))});
          else
            g2(c);
        }
      };
      g2(body);
      auto isField = [&](const xmlNode* e, const std::string& nodeField) -> std::string {
        for (const xmlNode* c : elements(e))
          if (name(c) == "IS")
            for (const xmlNode* k : elements(c))
              if (strip(attr(k, "nodeField")) == nodeField) return attr(k, "protoField");
        return {};
      };
      for (const auto& [tdef, ts] : bdefs) {
        if (name(ts) != "TimeSensor") continue;
        ClipData cd;
        std::string ci = isField(ts, "cycleInterval");
        cd.cycle = !ci.empty() && values.count(ci) ? nums(values[ci])[0]
                   : hasAttr(ts, "cycleInterval")  ? nums(attr(ts, "cycleInterval"))[0]
                                                   : 1.0;
        for (const R& r1 : broutes) {
          if (r1.fn != tdef || r1.ff != "fraction" || !bdefs.count(r1.tn)) continue;
          const xmlNode* interp = bdefs[r1.tn];
          const std::string out = strip(isField(interp, "value"));
          if (out.empty()) continue;
          for (const R& r2 : routes) {
            if (r2.fn != idef || strip(r2.ff) != out) continue;
            const xmlNode* target = defs.count(r2.tn) ? defs[r2.tn] : nullptr;
            if (!target || !jointOf.count(target)) continue;
            Channel c = readInterp(interp, cd.cycle);
            if (r2.tf == "rotation" && c.isRot) cd.rot[jointOf[target]] = c;
            if (r2.tf == "translation" && !c.isRot) cd.pos[jointOf[target]] = c;
          }
        }
        if (cd.rot.empty() && cd.pos.empty()) continue;
        clips.push_back({tdef, cd.cycle});
        data.push_back(cd);
      }
      (void)declFile;
    }
    // HAnimMotion: frames as keys (fraction = frame / (frames - 1)); degrees; listed channel order.
    for (const xmlNode* m : order) {
      if (name(m) != "HAnimMotion") continue;
      std::vector<std::string> jn;
      {
        std::string w;
        for (char ch : attr(m, "joints") + " ") {
          if (std::isspace(static_cast<unsigned char>(ch)) || ch == ',') {
            if (!w.empty()) jn.push_back(w), w.clear();
          } else {
            w += ch;
          }
        }
      }
      std::vector<std::string> cw;
      {
        std::string w;
        for (char ch : attr(m, "channels") + " ") {
          if (std::isspace(static_cast<unsigned char>(ch))) {
            if (!w.empty()) cw.push_back(w), w.clear();
          } else {
            w += ch;
          }
        }
      }
      std::vector<std::vector<std::string>> groups;
      for (size_t i = 0; i < cw.size();) {
        const size_t n = size_t(std::atol(cw[i].c_str()));
        groups.emplace_back(cw.begin() + long(i) + 1, cw.begin() + long(i + 1 + n));
        i += n + 1;
      }
      size_t per = 0;
      for (auto& g : groups) per += g.size();
      auto values = nums(attr(m, "values"));
      const size_t frames = values.size() / per;
      const double fd = hasAttr(m, "frameDuration") ? nums(attr(m, "frameDuration"))[0] : 0.1;
      ClipData cd;
      cd.cycle = double(frames - 1) * fd;
      size_t off = 0;
      for (size_t g = 0; g < groups.size(); ++g) {
        const size_t goff = off;
        off += groups[g].size();
        if (g >= jn.size() || jn[g] == "IGNORED") continue;
        int j = -1;
        for (size_t k = 0; k < joints.size(); ++k) {
          const std::string& n = joints[k].name;
          if (n == jn[g] || (jn[g] == "HumanoidRoot" && n == "humanoid_root") ||
              (jn[g] == "humanoid_root" && n == "HumanoidRoot"))
            j = int(k);
        }
        if (j < 0) continue;
        Channel rc, pc;
        rc.isRot = true, pc.isRot = false;
        bool hasPos = false;
        for (size_t f = 0; f < frames; ++f) {
          Q q;
          glm::dvec3 p = rest[size_t(j)].t;
          for (size_t k = 0; k < groups[g].size(); ++k) {
            const std::string& c = groups[g][k];
            const double v = values[f * per + goff + k];
            if (c.find("rotation") != std::string::npos)
              q = mul(q, axisAngle(c[0] == 'X' ? 1 : 0, c[0] == 'Y' ? 1 : 0, c[0] == 'Z' ? 1 : 0, v * M_PI / 180.0));
            else if (c.find("position") != std::string::npos)
              p[c[0] - 'X'] = v, hasPos = true;
          }
          const double key = frames > 1 ? double(f) / double(frames - 1) : 0.0;
          rc.key.push_back(key), rc.rot.push_back(q);
          pc.key.push_back(key), pc.pos.push_back(p);
        }
        rc.cycle = pc.cycle = cd.cycle;
        cd.rot[j] = rc;
        if (hasPos) cd.pos[j] = pc;
      }
      const std::string nm = attr(m, "name").empty() ? attr(m, "DEF") : attr(m, "name");
      clips.push_back({nm, cd.cycle});
      data.push_back(cd);
    }
  }

  std::vector<glm::dmat4> globals(int clip, double t) const {
    std::vector<glm::dmat4> g(joints.size());
    const glm::dmat4 H = matrixOf(humanoid);
    for (size_t j = 0; j < joints.size(); ++j) {
      Fields f = rest[j];
      if (clip >= 0) {
        const ClipData& cd = data[size_t(clip)];
        const double frac = cd.cycle > 0 ? t / cd.cycle : 0;
        if (auto it = cd.rot.find(int(j)); it != cd.rot.end()) f.r = sampleRot(it->second, frac);
        if (auto it = cd.pos.find(int(j)); it != cd.pos.end()) f.t = samplePos(it->second, frac);
      }
      g[j] = (joints[j].parent >= 0 ? g[size_t(joints[j].parent)] : H) * matrixOf(f);
    }
    return g;
  }
};

X3dEvaluator::X3dEvaluator(const std::string& path) : impl_(new Impl) {
  try {
    impl_->load(path);
  } catch (...) {
    delete impl_;
    throw;
  }
}
X3dEvaluator::~X3dEvaluator() { delete impl_; }
const std::vector<X3dEvaluator::Joint>& X3dEvaluator::joints() const { return impl_->joints; }
const std::vector<X3dEvaluator::ClipInfo>& X3dEvaluator::clips() const { return impl_->clips; }

std::vector<glm::dvec3> X3dEvaluator::jointPositions(int clip, double t) const {
  auto g = impl_->globals(clip, t);
  std::vector<glm::dvec3> out;
  for (size_t j = 0; j < g.size(); ++j) out.push_back(glm::dvec3(g[j] * glm::dvec4(impl_->rest[j].c, 1.0)));
  return out;
}

std::vector<glm::dvec3> X3dEvaluator::skinPositions(int clip, double t) const {
  auto g = impl_->globals(clip, t);
  const glm::dmat4 H = matrixOf(impl_->humanoid);
  std::vector<glm::dvec3> out;
  for (size_t i = 0; i < impl_->skin.size(); ++i) {
    const glm::dvec4 p(impl_->skin[i], 1.0);
    double sum = 0;
    glm::dvec3 v(0.0);
    for (auto& [j, w] : impl_->weights[i]) {
      v += w * glm::dvec3(g[size_t(j)] * p);
      sum += w;
    }
    v += (1 - sum) * glm::dvec3(H * p);
    out.push_back(v);
  }
  return out;
}

std::vector<std::vector<std::pair<int, double>>> X3dEvaluator::skinWeights() const { return impl_->weights; }

std::vector<glm::dvec3> X3dEvaluator::skinRest() const {
  const glm::dmat4 H = matrixOf(impl_->humanoid);
  std::vector<glm::dvec3> out;
  for (const glm::dvec3& p : impl_->skin) out.push_back(glm::dvec3(H * glm::dvec4(p, 1.0)));
  return out;
}

double X3dEvaluator::height() const {
  double lo = 1e300, hi = -1e300;
  for (const glm::dvec3& p : jointPositions(-1, 0)) lo = std::min(lo, p.y), hi = std::max(hi, p.y);
  for (const glm::dvec3& p : skinRest()) lo = std::min(lo, p.y), hi = std::max(hi, p.y);
  return hi > lo ? hi - lo : 0;
}

}  // namespace hanim::test
