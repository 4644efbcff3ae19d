#include "core/x3d_writer.h"

#include "core/quaternion.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string_view>
#include <type_traits>

namespace hanim {

namespace {

/// `v` rounded to `decimals` places when that rounding is certain from v * 10^decimals computed
/// in doubles (the product's error, at most |x| * 2^-53, cannot reach a tie): the written digits are
/// then the same as the correctly rounded ones printf gives. False near ties and for large or
/// non-finite values (the caller then uses the exact conversion).
bool roundedScaled(double v, int decimals, long long& rounded) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12};
  if (decimals < 0 || decimals > 12) return false;
  const double x = v * kPow10[decimals];
  if (!(std::abs(x) < 1e15)) return false;               // also NaN
  const double whole = std::floor(x), frac = x - whole;  // both exact below 2^52
  if (std::abs(frac - 0.5) <= std::abs(x) * 2.3e-16 + 1e-300) return false;
  rounded = (long long)whole + (frac > 0.5 ? 1 : 0);
  return true;
}

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/// Writes the n digits of u < 10^n (leading zeros included) ending at `end`.
inline void writeDigits(char* end, unsigned long long u, int n) {
  for (; n >= 2; n -= 2) {
    const unsigned d = unsigned(u % 100);
    u /= 100;
    end -= 2;
    end[0] = kDigitPairs[2 * d];
    end[1] = kDigitPairs[2 * d + 1];
  }
  if (n) end[-1] = char('0' + u);
}

/// writeDigits with the count a constant (the loop unrolled).
template <int N>
inline void writeDigitsFixed(char* end, unsigned long long u) {
  if constexpr (N >= 2) {
    const unsigned d = unsigned(u % 100);
    end[-2] = kDigitPairs[2 * d];
    end[-1] = kDigitPairs[2 * d + 1];
    writeDigitsFixed<N - 2>(end - 2, u / 100);
  } else if constexpr (N == 1) {
    end[-1] = char('0' + u);
  }
}

/// The number of decimal digits of u (1 for 0).
inline int digitCount(unsigned long long u) {
  int n = 1;
  for (; u >= 100; u /= 100) n += 2;
  return u >= 10 ? n + 1 : n;
}

/// Writes the decimal of r / 10^D (|r| < 10^15) with trailing zeros of the fraction and "-0"
/// removed at `w` (at most 18 characters); returns the end. D a constant, so that the divisions
/// are multiplications and the digit loops unrolled.
template <int D>
char* writeScaledFixed(char* w, long long r) {
  if (r == 0) {
    *w++ = '0';
    return w;
  }
  constexpr unsigned long long kScale = [] {
    unsigned long long p = 1;
    for (int i = 0; i < D; ++i) p *= 10;
    return p;
  }();
  if (r < 0) *w++ = '-';
  const unsigned long long u = r < 0 ? 0ull - (unsigned long long)r : (unsigned long long)r;
  const unsigned long long whole = u / kScale, fraction = u % kScale;
  if (whole < 10) {
    *w++ = char('0' + whole);
  } else {
    const int n = digitCount(whole);
    writeDigits(w + n, whole, n);
    w += n;
  }
  if (fraction == 0) return w;
  *w = '.';
  char* end = w + 1 + D;
  writeDigitsFixed<D>(end, fraction);
  while (end[-1] == '0') --end;  // trailing zeros go (a digit of the fraction is not 0)
  return end;
}

/// writeScaledFixed<decimals>, 0 <= decimals <= 12.
char* writeScaled(char* w, long long r, int decimals) {
  switch (decimals) {
    case 0:
      return writeScaledFixed<0>(w, r);
    case 1:
      return writeScaledFixed<1>(w, r);
    case 2:
      return writeScaledFixed<2>(w, r);
    case 3:
      return writeScaledFixed<3>(w, r);
    case 4:
      return writeScaledFixed<4>(w, r);
    case 5:
      return writeScaledFixed<5>(w, r);
    case 6:
      return writeScaledFixed<6>(w, r);
    case 7:
      return writeScaledFixed<7>(w, r);
    case 8:
      return writeScaledFixed<8>(w, r);
    case 9:
      return writeScaledFixed<9>(w, r);
    case 10:
      return writeScaledFixed<10>(w, r);
    case 11:
      return writeScaledFixed<11>(w, r);
    default:
      return writeScaledFixed<12>(w, r);
  }
}

/// Appends text and decimals to a string through a block of its own, one append per block: the
/// interpolators' key values, millions of numbers for a long clip. The same characters as
/// appendDecimal and std::string::append.
class NumberWriter {
 public:
  explicit NumberWriter(std::string& out) : out_(out) {}
  NumberWriter(const NumberWriter&) = delete;
  NumberWriter& operator=(const NumberWriter&) = delete;
  ~NumberWriter() { flush(); }

  void text(std::string_view t) {
    if (t.size() > kRoom) {
      flush();
      out_.append(t);
      return;
    }
    room(t.size());
    for (const char c : t) block_[n_++] = c;
  }
  void decimal(double v, int decimals) {
    long long r = 0;
    if (roundedScaled(v, decimals, r)) {
      room(kScaledChars);
      n_ = size_t(writeScaled(block_ + n_, r, decimals) - block_);
    } else {
      flush();
      appendDecimal(out_, v, decimals);
    }
  }
  void flush() {
    out_.append(block_, n_);
    n_ = 0;
  }

 private:
  static constexpr size_t kBlock = 1 << 15, kRoom = 256, kScaledChars = 18;
  void room(size_t k) {
    if (n_ + k > kBlock) flush();
  }
  std::string& out_;
  char block_[kBlock];
  size_t n_ = 0;
};

}  // namespace

void appendDecimal(std::string& out, double v, int decimals) {
  char buf[48];
  long long r = 0;
  if (roundedScaled(v, decimals, r)) {
    char* const w = writeScaled(buf, r, decimals);
    out.append(buf, size_t(w - buf));
    return;
  }
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  std::string wide;
  const char* first = buf;
  size_t n = size_t(end - buf);
  if (ec != std::errc()) {  // beyond 48 characters: as printf writes it
    wide.resize(size_t(std::snprintf(nullptr, 0, "%.*f", decimals, v)) + 1);
    wide.resize(size_t(std::snprintf(wide.data(), wide.size(), "%.*f", decimals, v)));
    first = wide.data();
    n = wide.size();
  }
  if (decimals > 0) {  // fixed notation with decimals always has the point
    while (n > 0 && first[n - 1] == '0') --n;
    if (n > 0 && first[n - 1] == '.') --n;
  }
  if (n == 2 && first[0] == '-' && first[1] == '0') {
    out += '0';
    return;
  }
  out.append(first, n);
}

std::string formatDecimal(double v, int decimals) {
  std::string s;
  appendDecimal(s, v, decimals);
  return s;
}

std::vector<X3dInfluence> quantiseSkinWeights(const std::vector<X3dInfluence>& in) {
  double sum = 0.0;
  for (const auto& i : in) sum += i.weight;
  if (in.empty() || !(sum > 0.0)) throw std::invalid_argument("X3D writer: a skin vertex without weights");
  std::vector<X3dInfluence> sorted = in;
  std::stable_sort(sorted.begin(), sorted.end(), [](const X3dInfluence& a, const X3dInfluence& b) {
    return a.weight > b.weight || (a.weight == b.weight && a.joint < b.joint);
  });
  std::vector<X3dInfluence> out;
  int total = 0;
  for (size_t k = 1; k < sorted.size(); ++k) {
    const int q = int(std::lround(sorted[k].weight / sum * 1000.0));
    if (q <= 0) continue;
    out.push_back({sorted[k].joint, q / 1000.0});
    total += q;
  }
  out.insert(out.begin(), {sorted[0].joint, (1000 - total) / 1000.0});
  std::sort(out.begin(), out.end(), [](const X3dInfluence& a, const X3dInfluence& b) { return a.joint < b.joint; });
  return out;
}

namespace {

/// The document as it is written: appends to one string (an ostringstream copies the ~30 MB of a
/// long capture's keys more than once).
class Out {
 public:
  Out& operator<<(std::string_view s) {
    s_.append(s);
    return *this;
  }
  Out& operator<<(char ch) {
    s_ += ch;
    return *this;
  }
  template <class T, std::enable_if_t<std::is_integral_v<T>, int> = 0>
  Out& operator<<(T v) {
    s_ += std::to_string(v);
    return *this;
  }
  std::string& str() { return s_; }

 private:
  std::string s_;
};

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '\'':
        o += "&apos;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

class Writer {
 public:
  explicit Writer(const X3dHumanoidScene& s) : s_(s) {}

  static void writeVec(NumberWriter& out, const glm::dvec3& v, int decimals) {
    out.decimal(v.x, decimals);
    out.text(" ");
    out.decimal(v.y, decimals);
    out.text(" ");
    out.decimal(v.z, decimals);
  }
  void writeRotation(NumberWriter& out, const glm::dquat& q) const {
    const AxisAngle a = toAxisAngle(q);
    if (a.angle < 1e-9) {
      out.text("0 0 1 0");
      return;
    }
    writeVec(out, a.axis, s_.rotationDecimals);
    out.text(" ");
    out.decimal(a.angle, s_.rotationDecimals);
  }
  std::string vec(const glm::dvec3& v, int decimals) const {
    return formatDecimal(v.x, decimals) + " " + formatDecimal(v.y, decimals) + " " + formatDecimal(v.z, decimals);
  }
  std::string pos(const glm::dvec3& v) const { return vec(v, s_.positionDecimals); }
  std::string rotation(const glm::dquat& q) const {
    const AxisAngle a = toAxisAngle(q);
    if (a.angle < 1e-9) return "0 0 1 0";
    return vec(a.axis, s_.rotationDecimals) + " " + formatDecimal(a.angle, s_.rotationDecimals);
  }

  void check() const {
    if (s_.joints.empty()) throw std::invalid_argument("X3D writer: a humanoid without joints");
    for (size_t j = 0; j < s_.joints.size(); ++j) {
      const int p = s_.joints[j].parent;
      if ((j == 0 && p >= 0) || p >= int(j))
        throw std::invalid_argument("X3D writer: joint '" + s_.joints[j].name +
                                    "': a root comes first and parents before their children");
      if (s_.joints[j].skinIndex.size() != s_.joints[j].skinWeight.size())
        throw std::invalid_argument("X3D writer: joint '" + s_.joints[j].name + "': one skin weight per index");
      for (uint32_t v : s_.joints[j].skinIndex)
        if (!s_.skin || v >= s_.skin->positions.size())
          throw std::invalid_argument("X3D writer: joint '" + s_.joints[j].name + "': a skin index outside the skin");
    }
    if (s_.skin) {
      const X3dSkin& m = *s_.skin;
      const size_t n = m.positions.size();
      if (m.parts.empty()) throw std::invalid_argument("X3D writer: a skin without parts");
      if ((!m.normals.empty() && m.normals.size() != n) || (!m.texCoords.empty() && m.texCoords.size() != n))
        throw std::invalid_argument("X3D writer: skin normals and texture coordinates are one per point");
      for (const X3dSkinPart& p : m.parts) {
        for (uint32_t v : p.triangles)
          if (v >= n) throw std::invalid_argument("X3D writer: a skin triangle index outside the skin");
        if (!p.textureUrls.empty() && m.texCoords.empty())
          throw std::invalid_argument("X3D writer: a textured skin part without texture coordinates");
      }
    }
    if (const auto& f = s_.followViewpoint)
      if (f->clip < 0 || size_t(f->clip) >= s_.clips.size() ||
          f->positions.size() != s_.clips[size_t(f->clip)].fractions.size())
        throw std::invalid_argument("X3D writer: the follow viewpoint needs a clip and one position per key");
    for (const X3dClip& c : s_.clips) {
      if (c.fractions.size() < 2) throw std::invalid_argument("X3D writer: clip " + c.name + " needs two keys");
      for (const X3dTrack& t : c.tracks)
        if (t.joint < 0 || size_t(t.joint) >= s_.joints.size() ||
            (!t.rotations.empty() && t.rotations.size() != c.fractions.size()) ||
            (!t.translations.empty() && t.translations.size() != c.fractions.size()))
          throw std::invalid_argument("X3D writer: clip " + c.name + ": a track without one value per key");
    }
  }

  void joint(Out& o, size_t j, int depth) const {
    const X3dJoint& jd = s_.joints[j];
    const std::string ind(size_t(depth) * 2, ' ');
    o << ind << "<HAnimJoint DEF='hanim_" << jd.name << "' name='" << jd.name << "' center='" << pos(jd.center) << "'";
    if (jd.parent < 0) o << " containerField='skeleton'";
    if (!jd.skinIndex.empty()) {
      o << "\n" << ind << "    skinCoordIndex='";
      for (size_t i = 0; i < jd.skinIndex.size(); ++i) o << (i ? " " : "") << jd.skinIndex[i];
      o << "'\n" << ind << "    skinCoordWeight='";
      for (size_t i = 0; i < jd.skinWeight.size(); ++i) o << (i ? " " : "") << formatDecimal(jd.skinWeight[i], 3);
      o << "'";
    }
    o << ">\n";
    if (!jd.segment.empty()) {
      o << ind << "  <HAnimSegment DEF='hanim_" << jd.segment << "' name='" << jd.segment << "'>\n";
      if (!jd.segmentShapes.empty()) {
        o << ind << "    <Transform translation='" << pos(jd.center) << "'>\n" << jd.segmentShapes;
        o << ind << "    </Transform>\n";
      }
      for (const X3dSite& s : s_.sites) {
        if (s.joint != int(j)) continue;
        o << ind << "    <HAnimSite DEF='hanim_" << s.name << "' name='" << s.name << "' translation='"
          << pos(s.position) << "'/>\n";
      }
      o << ind << "  </HAnimSegment>\n";
    }
    for (size_t c = j + 1; c < s_.joints.size(); ++c)
      if (s_.joints[c].parent == int(j)) joint(o, c, depth + 1);
    o << ind << "</HAnimJoint>\n";
  }

  void material(Out& o, const X3dMaterial& m, std::set<std::string>& defs) const {
    if (!m.def.empty() && defs.count(m.def)) {
      o << "          <Material USE='" << m.def << "'/>\n";
      return;
    }
    o << "          <Material ";
    if (!m.def.empty()) {
      o << "DEF='" << m.def << "' ";
      defs.insert(m.def);
    }
    o << "diffuseColor='" << vec(m.diffuse, 3) << "' specularColor='" << vec(m.specular, 3) << "' shininess='"
      << formatDecimal(m.shininess, 3) << "'";
    if (formatDecimal(m.ambientIntensity, 3) != "0.2")
      o << " ambientIntensity='" << formatDecimal(m.ambientIntensity, 3) << "'";
    if (vec(m.emissive, 3) != "0 0 0") o << " emissiveColor='" << vec(m.emissive, 3) << "'";
    if (formatDecimal(m.transparency, 3) != "0") o << " transparency='" << formatDecimal(m.transparency, 3) << "'";
    o << "/>\n";
  }

  void skin(Out& o) const {
    const X3dSkin& m = *s_.skin;
    o << "      <Coordinate DEF='SkinCoord' containerField='skinCoord' point='";
    for (size_t i = 0; i < m.positions.size(); ++i) o << (i ? " " : "") << pos(m.positions[i]);
    o << "'/>\n";
    if (!m.normals.empty()) {
      o << "      <Normal DEF='SkinNormal' containerField='skinNormal' vector='";
      for (size_t i = 0; i < m.normals.size(); ++i) o << (i ? " " : "") << vec(m.normals[i], 3);
      o << "'/>\n";
    }
    std::set<std::string> defs;
    bool texCoordWritten = false;
    for (const X3dSkinPart& p : m.parts) {
      o << "      <Shape containerField='skin'>\n        <Appearance>\n";
      material(o, p.material, defs);
      if (!p.textureUrls.empty()) {
        o << "          <ImageTexture url='";
        for (size_t i = 0; i < p.textureUrls.size(); ++i)
          o << (i ? " " : "") << "\"" << escape(p.textureUrls[i]) << "\"";
        o << "'/>\n";
      }
      o << "        </Appearance>\n";
      o << "        <IndexedFaceSet solid='true' ccw='true' coordIndex='";
      for (size_t t = 0; t + 2 < p.triangles.size(); t += 3)
        o << (t ? " " : "") << p.triangles[t] << " " << p.triangles[t + 1] << " " << p.triangles[t + 2] << " -1";
      o << "'>\n          <Coordinate USE='SkinCoord'/>\n";
      if (!m.normals.empty()) o << "          <Normal USE='SkinNormal'/>\n";
      if (!p.textureUrls.empty()) {
        // one (s, t) per skin point: texCoordIndex is left out, so coordIndex indexes them too
        if (texCoordWritten) {
          o << "          <TextureCoordinate USE='SkinTexCoord'/>\n";
        } else {
          o << "          <TextureCoordinate DEF='SkinTexCoord' point='";
          for (size_t i = 0; i < m.texCoords.size(); ++i)
            o << (i ? " " : "") << formatDecimal(m.texCoords[i].x, 5) << " " << formatDecimal(m.texCoords[i].y, 5);
          o << "'/>\n";
          texCoordWritten = true;
        }
      }
      o << "        </IndexedFaceSet>\n      </Shape>\n";
    }
  }

  void followViewpoint(Out& o) const {
    const X3dFollowViewpoint& f = *s_.followViewpoint;
    o << "    <Viewpoint DEF='FollowView' description='" << escape(f.description) << "' position='"
      << pos(f.positions.front()) << "' orientation='" << rotation(f.orientation) << "' centerOfRotation='"
      << pos(f.centerOfRotation) << "'/>\n";
  }

  void followPath(Out& o, const X3dClip& c) const {
    const X3dFollowViewpoint& f = *s_.followViewpoint;
    const std::string def = c.name + "_FollowView_position";
    o << "    <PositionInterpolator DEF='" << def << "' key='" << keys(c) << "'\n      keyValue='";
    for (size_t i = 0; i < f.positions.size(); ++i) o << (i ? ", " : "") << pos(f.positions[i]);
    o << "'/>\n";
    o << "    <ROUTE fromNode='" << c.name << "' fromField='fraction_changed' toNode='" << def
      << "' toField='set_fraction'/>\n";
    o << "    <ROUTE fromNode='" << def << "' fromField='value_changed' toNode='FollowView' toField='position'/>\n";
  }

  std::string keys(const X3dClip& c) const {
    std::string k;
    k.reserve(c.fractions.size() * 10);
    for (size_t i = 0; i < c.fractions.size(); ++i) {
      if (i) k += ' ';
      appendDecimal(k, c.fractions[i], s_.keyDecimals);
    }
    return k;
  }

  void clip(Out& o, const X3dClip& c) const {
    if (!c.description.empty()) o << "    <!-- " << escape(c.description) << " -->\n";
    o << "    <TimeSensor DEF='" << c.name << "' cycleInterval='" << formatDecimal(c.cycleInterval, s_.keyDecimals)
      << "' loop='" << (c.loop ? "true" : "false") << "'/>\n";
    const std::string keys = this->keys(c);
    std::vector<std::pair<std::string, std::string>> routes;  // interpolator DEF -> joint DEF + field
    for (const X3dTrack& t : c.tracks) {
      if (t.translations.empty()) continue;
      const std::string& joint = s_.joints[size_t(t.joint)].name;
      const std::string def = c.name + "_" + joint + "_translation";
      o << "    <PositionInterpolator DEF='" << def << "' key='" << keys << "'\n      keyValue='";
      {
        NumberWriter values(o.str());
        for (size_t i = 0; i < t.translations.size(); ++i) {
          if (i) values.text(", ");
          writeVec(values, t.translations[i], s_.positionDecimals);
        }
      }
      o << "'/>\n";
      routes.push_back({def, "hanim_" + joint + " translation"});
    }
    for (const X3dTrack& t : c.tracks) {
      if (t.rotations.empty()) continue;
      const std::string& joint = s_.joints[size_t(t.joint)].name;
      const std::string def = c.name + "_" + joint + "_rotation";
      o << "    <OrientationInterpolator DEF='" << def << "' key='" << keys << "'\n      keyValue='";
      {
        NumberWriter values(o.str());
        for (size_t i = 0; i < t.rotations.size(); ++i) {
          if (i) values.text(", ");
          writeRotation(values, t.rotations[i]);
        }
      }
      o << "'/>\n";
      routes.push_back({def, "hanim_" + joint + " rotation"});
    }
    for (const auto& [def, target] : routes) {
      const std::string node = target.substr(0, target.find(' ')), field = target.substr(target.find(' ') + 1);
      o << "    <ROUTE fromNode='" << c.name << "' fromField='fraction_changed' toNode='" << def
        << "' toField='set_fraction'/>\n";
      o << "    <ROUTE fromNode='" << def << "' fromField='value_changed' toNode='" << node << "' toField='" << field
        << "'/>\n";
    }
  }

 private:
  const X3dHumanoidScene& s_;
};

}  // namespace

std::string writeX3dHumanoid(const X3dHumanoidScene& s) {
  const Writer w(s);
  w.check();
  Out o;
  {
    // room for the clips' keys and values (most of a long clip's bytes): one allocation
    size_t bytes = 65536 + s.joints.size() * 1024;
    for (const X3dClip& clip : s.clips)
      for (const X3dTrack& t : clip.tracks)
        bytes += (t.rotations.empty() ? 0 : clip.fractions.size() * (12 + 4 * size_t(s.rotationDecimals + 5))) +
                 (t.translations.empty() ? 0 : clip.fractions.size() * (12 + 3 * size_t(s.positionDecimals + 5)));
    o.str().reserve(bytes);
  }
  o << "<?xml version='1.0' encoding='UTF-8'?>\n";
  o << "<X3D profile='Immersive' version='4.0'>\n  <head>\n    <component name='HAnim' level='1'/>\n";
  o << "    <meta name='title' content='" << escape(s.title) << "'/>\n";
  o << "    <meta name='description' content='" << escape(s.description) << "'/>\n";
  for (const auto& [name, content] : s.meta)
    o << "    <meta name='" << escape(name) << "' content='" << escape(content) << "'/>\n";
  o << "  </head>\n";
  o << "  <Scene>\n    <WorldInfo title='" << escape(s.title) << "'/>\n";
  o << "    <NavigationInfo type='\"EXAMINE\" \"ANY\"'/>\n";
  if (s.followViewpoint) w.followViewpoint(o);
  const std::string height = formatDecimal(s.joints[0].center.y, 3);
  o << "    <Viewpoint description='Front' position='0 " << height << " 4.2' centerOfRotation='0 " << height
    << " 0'/>\n";
  o << "    <HAnimHumanoid DEF='hanim_" << s.name << "' name='" << s.name << "' version='2.0' loa='" << s.loa << "'";
  if (!s.info.empty()) {
    o << "\n        info='";
    for (size_t i = 0; i < s.info.size(); ++i) o << (i ? " " : "") << "\"" << escape(s.info[i]) << "\"";
    o << "'";
  }
  o << ">\n";
  for (size_t j = 0; j < s.joints.size(); ++j)
    if (s.joints[j].parent < 0) w.joint(o, j, 3);
  if (s.skin) w.skin(o);
  for (const X3dJoint& j : s.joints) o << "      <HAnimJoint USE='hanim_" << j.name << "' containerField='joints'/>\n";
  for (const X3dJoint& j : s.joints)
    if (!j.segment.empty()) o << "      <HAnimSegment USE='hanim_" << j.segment << "' containerField='segments'/>\n";
  for (const X3dSite& site : s.sites)
    if (site.joint >= 0 && !s.joints[size_t(site.joint)].segment.empty())
      o << "      <HAnimSite USE='hanim_" << site.name << "' containerField='sites'/>\n";
  o << "    </HAnimHumanoid>\n";
  for (size_t c = 0; c < s.clips.size(); ++c) {
    w.clip(o, s.clips[c]);
    if (s.followViewpoint && s.followViewpoint->clip == int(c)) w.followPath(o, s.clips[c]);
  }
  o << "  </Scene>\n</X3D>\n";
  return std::move(o.str());
}

}  // namespace hanim
