// Reading a scene file whatever its encoding, told by its content and not by its name: gzip
// (magic bytes 1f 8b; .wrl.gz, .x3dv.gz, .x3dz or any name) is inflated first, with the size limit
// counted before the text is kept (a gzip bomb is refused before it is expanded in memory); then '<' is the XML
// encoding, `#X3D V3.x/V4.x` ClassicVRML and `#VRML V2.0` VRML97 (converters/x3d/vrml_reader.h).
// Anything else is refused with what it looks like (glTF, FBX, OBJ...), rule "format".
#pragma once

#include "core/xml_document.h"

#include <string>
#include <string_view>

namespace hanim::x3d {

enum class Encoding {
  Xml,      ///< X3D XML encoding
  Classic,  ///< X3D ClassicVRML (#X3D V3.x / V4.x utf8)
  Vrml97,   ///< VRML97 (#VRML V2.0 utf8)
};

/// "XML", "ClassicVRML" or "VRML97".
const char* encodingName(Encoding e);

/// The bytes of an input, inflated when they were gzip, and their encoding.
struct SceneInput {
  std::string text;
  Encoding encoding = Encoding::Xml;
  bool gzipped = false;
};

/// Reads `path` (at most limits.maxFileBytes, also after inflating). Throws InputError: "io" when it
/// cannot be read or its gzip stream is broken, "limit" when too large, "format" when it is not X3D
/// or VRML at all.
SceneInput readSceneInput(const std::string& path, const XmlLimits& limits = {});
/// The same for bytes in memory, named `name` in diagnostics.
SceneInput sceneInputFromMemory(std::string_view bytes, const std::string& name, const XmlLimits& limits = {});

/// Inflates a gzip stream (several members are read one after the other). The inflated size is
/// counted first, without keeping the output, so a gzip bomb is refused before it is expanded in
/// memory. Throws InputError at (name, 0, 0): "limit" as soon as the count passes `maxBytes`, "io"
/// for a broken stream.
std::string gunzip(std::string_view bytes, const std::string& name, uint64_t maxBytes);
/// `bytes` as one gzip member (best compression; no file name or time stamp, so the same bytes give
/// the same output).
std::string gzip(std::string_view bytes);
/// True when `bytes` start with the gzip magic (1f 8b).
bool isGzip(std::string_view bytes);

/// The document of an input: the XML parsed, or the ClassicVRML/VRML97 text read into the same
/// X3D tree (XmlDocument::adopt, with the places in the VRML text).
XmlDocument parseSceneDocument(SceneInput input, const std::string& name, const XmlLimits& limits = {});

/// readSceneInput then parseSceneDocument.
XmlDocument openSceneDocument(const std::string& path, const XmlLimits& limits = {}, Encoding* encoding = nullptr,
                              bool* gzipped = nullptr);

/// A scene file's name without its folder and without the extension of a scene file (.x3d, .x3dv,
/// .wrl, .x3dz, .x3dvz, .wrz, .xml and those with .gz): "a/Mira.wrl.gz" -> "Mira".
std::string sceneStem(const std::string& path);
/// True for a name with one of those extensions (folder expansion).
bool hasSceneExtension(const std::string& name);

}  // namespace hanim::x3d
