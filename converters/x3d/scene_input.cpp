// Encoding detection and gzip input (scene_input.h).
#include "converters/x3d/scene_input.h"

#include "converters/x3d/vrml_reader.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace hanim::x3d {

const char* encodingName(Encoding e) {
  switch (e) {
    case Encoding::Xml:
      return "XML";
    case Encoding::Classic:
      return "ClassicVRML";
    case Encoding::Vrml97:
      return "VRML97";
  }
  return "?";
}

bool isGzip(std::string_view b) { return b.size() >= 2 && uint8_t(b[0]) == 0x1f && uint8_t(b[1]) == 0x8b; }

namespace {

/// Inflates every gzip member of `bytes`, one after the other, handing each piece of output to
/// `take(data, size)`. Throws InputError "limit" as soon as the output passes `maxBytes` (before
/// that piece is handed on), "io" for a broken stream.
template <class Take>
void inflateMembers(std::string_view bytes, const std::string& name, uint64_t maxBytes, Take take) {
  if (bytes.size() > UINT32_MAX) throw InputError(name, 0, 0, "gzip file larger than 4 GiB", "limit");
  z_stream z{};
  // 16 + MAX_WBITS: gzip framing only (no raw deflate, no zlib header)
  if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) throw InputError(name, 0, 0, "gzip: cannot start zlib", "io");
  char buf[65536];
  int rc = Z_OK;
  size_t pos = 0;
  uint64_t total = 0;
  for (;;) {  // one gzip member after another (concatenated .gz files)
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data() + pos));
    z.avail_in = uInt(bytes.size() - pos);
    do {
      z.next_out = reinterpret_cast<Bytef*>(buf);
      z.avail_out = sizeof buf;
      rc = inflate(&z, Z_NO_FLUSH);
      if (rc != Z_OK && rc != Z_STREAM_END) break;
      const size_t got = sizeof buf - z.avail_out;
      if (total + got > maxBytes) {
        inflateEnd(&z);
        throw InputError(name, 0, 0,
                         "gzip content is larger than the limit of " + std::to_string(maxBytes) +
                             " bytes once inflated (refused while inflating)",
                         "limit");
      }
      total += got;
      take(buf, got);
    } while (rc != Z_STREAM_END);
    if (rc != Z_STREAM_END) break;
    pos = bytes.size() - z.avail_in;
    while (pos < bytes.size() && bytes[pos] == '\0') ++pos;  // zero padding after a member
    if (!isGzip(bytes.substr(pos))) break;
    inflateReset(&z);
  }
  const std::string why = rc == Z_BUF_ERROR ? "the stream is truncated" : z.msg ? z.msg : "the stream is corrupt";
  inflateEnd(&z);
  if (rc != Z_STREAM_END) throw InputError(name, 0, 0, "gzip: cannot inflate the file: " + why, "io");
}

}  // namespace

std::string gunzip(std::string_view bytes, const std::string& name, uint64_t maxBytes) {
  // Twice: first the inflated size is counted, nothing kept (a bomb is refused there, before any of
  // it is held in memory), then the text is inflated into a string of that size.
  uint64_t size = 0;
  inflateMembers(bytes, name, maxBytes, [&](const char*, size_t n) { size += n; });
  std::string out;
  out.reserve(size_t(size));
  inflateMembers(bytes, name, maxBytes, [&](const char* data, size_t n) { out.append(data, n); });
  return out;
}

std::string gzip(std::string_view bytes) {
  z_stream z{};
  if (deflateInit2(&z, Z_BEST_COMPRESSION, Z_DEFLATED, 16 + MAX_WBITS, 9, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("gzip: cannot start zlib");
  std::string out(deflateBound(&z, uLong(bytes.size())) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = uInt(bytes.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  const int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw std::runtime_error("gzip: compression failed");
  return out;
}

namespace {

bool startsWith(std::string_view s, std::string_view p) { return s.size() >= p.size() && s.substr(0, p.size()) == p; }

/// What a file that is neither X3D nor VRML looks like, for the message ("" when unknown).
std::string lookalike(std::string_view b) {
  if (startsWith(b, "glTF")) return "binary glTF (.glb)";
  if (startsWith(b, "Kaydara FBX Binary")) return "FBX";
  if (startsWith(b, "; FBX")) return "FBX (ASCII)";
  if (startsWith(b, "PK\x03\x04")) return "a ZIP archive";
  if (startsWith(b, "BLENDER")) return "a Blender .blend file";
  if (startsWith(b, "#VRML V1.0")) return "VRML 1.0, which is not read (VRML97 and X3D are)";
  if (startsWith(b, "ply\n") || startsWith(b, "ply\r")) return "PLY";
  if (startsWith(b, "HIERARCHY")) return "BVH motion capture";
  if (startsWith(b, "solid ")) return "STL (ASCII)";
  if (startsWith(b, "\x89PNG") || startsWith(b, "\xff\xd8\xff")) return "an image";
  if (startsWith(b, "{")) {
    const std::string_view head = b.substr(0, 4096);
    if (head.find("\"X3D\"") != std::string_view::npos) return "the X3D JSON encoding, which is not read";
    if (head.find("\"asset\"") != std::string_view::npos || head.find("\"scenes\"") != std::string_view::npos)
      return "glTF (JSON)";
    return "JSON";
  }
  // Wavefront OBJ: lines of "v x y z", "f a b c", "o name", "mtllib", comments.
  int objLines = 0, other = 0;
  size_t p = 0;
  for (int k = 0; k < 50 && p < b.size(); ++k) {
    size_t e = b.find('\n', p);
    if (e == std::string_view::npos) e = b.size();
    std::string_view line = b.substr(p, e - p);
    p = e + 1;
    if (line.empty() || line[0] == '#' || line == "\r") continue;
    if (startsWith(line, "v ") || startsWith(line, "vn ") || startsWith(line, "vt ") || startsWith(line, "f ") ||
        startsWith(line, "o ") || startsWith(line, "g ") || startsWith(line, "mtllib ") ||
        startsWith(line, "usemtl ") || startsWith(line, "s "))
      ++objLines;
    else
      ++other;
  }
  if (objLines >= 3 && objLines > other) return "Wavefront OBJ";
  return {};
}

}  // namespace

SceneInput sceneInputFromMemory(std::string_view bytes, const std::string& name, const XmlLimits& limits) {
  SceneInput in;
  if (bytes.size() > limits.maxFileBytes)
    throw InputError(name, 0, 0, "file is larger than the limit of " + std::to_string(limits.maxFileBytes) + " bytes",
                     "limit");
  if (isGzip(bytes)) {
    in.text = gunzip(bytes, name, limits.maxFileBytes);
    in.gzipped = true;
  } else {
    in.text = std::string(bytes);
  }
  std::string_view t = in.text;
  if (startsWith(t, "\xef\xbb\xbf")) t.remove_prefix(3);
  const std::string_view head = t;
  while (!t.empty() && (t[0] == ' ' || t[0] == '\t' || t[0] == '\r' || t[0] == '\n')) t.remove_prefix(1);
  if (t.empty() || startsWith(t, "<")) {  // an empty file is XML that is not well-formed
    in.encoding = Encoding::Xml;
  } else if (startsWith(head, "#X3D V")) {
    in.encoding = Encoding::Classic;
  } else if (startsWith(head, "#VRML V2.0")) {
    in.encoding = Encoding::Vrml97;
  } else {
    const std::string like = lookalike(t);
    throw InputError(name, 1, 1,
                     std::string("not an X3D or VRML file") +
                         (!like.empty() ? " (looks like " + like + (in.gzipped ? ", inside gzip)" : ")")
                          : in.gzipped  ? " (inside gzip)"
                                        : "") +
                         "; expected the X3D XML encoding ('<'), ClassicVRML ('#X3D V3.x utf8' / '#X3D V4.x utf8') "
                         "or VRML97 ('#VRML V2.0 utf8'), optionally gzipped",
                     "format");
  }
  return in;
}

SceneInput readSceneInput(const std::string& path, const XmlLimits& limits) {
  return sceneInputFromMemory(readInputFile(path, limits.maxFileBytes), path, limits);
}

XmlDocument parseSceneDocument(SceneInput input, const std::string& name, const XmlLimits& limits) {
  if (input.encoding == Encoding::Xml) return XmlDocument::parseText(std::move(input.text), name, limits);
  return readVrml(std::move(input.text), name, limits);
}

XmlDocument openSceneDocument(const std::string& path, const XmlLimits& limits, Encoding* encoding, bool* gzipped) {
  SceneInput in = readSceneInput(path, limits);
  if (encoding) *encoding = in.encoding;
  if (gzipped) *gzipped = in.gzipped;
  return parseSceneDocument(std::move(in), path, limits);
}

namespace {
const char* const kExtensions[] = {".x3d.gz", ".x3dv.gz", ".wrl.gz", ".xml.gz", ".x3dvz", ".x3dz",
                                   ".wrz",    ".x3dv",    ".wrl",    ".x3d",    ".xml"};

bool endsWithNoCase(const std::string& s, const char* suffix) {
  const size_t n = std::strlen(suffix);
  if (s.size() <= n) return false;
  for (size_t i = 0; i < n; ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - n + i])) != suffix[i]) return false;
  return true;
}
}  // namespace

std::string sceneStem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  for (const char* ext : kExtensions)
    if (endsWithNoCase(base, ext)) return base.substr(0, base.size() - std::strlen(ext));
  return base;
}

bool hasSceneExtension(const std::string& name) {
  for (const char* ext : kExtensions)
    if (std::strcmp(ext, ".xml") != 0 && std::strcmp(ext, ".xml.gz") != 0 && endsWithNoCase(name, ext)) return true;
  return false;
}

}  // namespace hanim::x3d
