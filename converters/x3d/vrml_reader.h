// The ClassicVRML (X3D 19776-2, `#X3D V3.x/V4.x utf8`) and VRML97 (ISO 14772-1, `#VRML V2.0 utf8`)
// reader. It builds the tree the XML encoding of the same scene would give (X3D 19776-3 ↔ 19776-1):
// nodes as elements, SF/MF values as attributes in the XML encoding's text form (what
// parseMFVec3f and the other typed parsers read: hex integers as decimal, TRUE/FALSE as true/false,
// an SFString unquoted, MFStrings quoted), SFNode/MFNode values as child elements with their
// containerField, PROTO as ProtoDeclare, instances of declared prototypes as ProtoInstance with
// fieldValues, IS as IS/connect, EXTERNPROTO as ExternProtoDeclare, ROUTE, IMPORT, EXPORT, and
// PROFILE/COMPONENT/UNIT/META in the head. The one scene loader (scene.h) then does the rest (DEF/USE,
// prototype expansion, Inline, ExternProto files, limits) as for an XML file. Every element and
// value keeps its line and column in the VRML text (SourceMark), so diagnostics name the VRML
// place and hanim-validate --fix edits the VRML bytes.
#pragma once

#include "core/xml_document.h"

#include <string>

namespace hanim::x3d {

/// Reads `text` (ClassicVRML or VRML97, told by its first line). Throws InputError: "vrml" for a
/// syntax error (at its line and column), "limit" for nesting deeper than limits.maxDepth or more
/// than limits.maxElements nodes.
XmlDocument readVrml(std::string text, const std::string& name, const XmlLimits& limits = {});

}  // namespace hanim::x3d
