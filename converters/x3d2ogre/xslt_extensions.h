// C++ extension functions the stylesheets call (namespace URI "urn:hanim:x3d2ogre", usually bound
// to the prefix `h`). Arguments and results are strings of space-separated numbers, so the
// stylesheet splits results with EXSLT str:tokenize. Numbers are written in the shortest form that
// reads back to the same double (core formatDouble).
//
//   h:axis-angle('w x y z')                 -> 'angle ax ay az'  (radians, unit axis; identity: 0 1 0 0)
//   h:delta-translate('x y z', 'bx by bz')  -> 'x-bx y-by z-bz'
//   h:delta-rotate('w x y z', 'bw bx by bz')-> axis-angle of bind^-1 * key
//   h:delta-scale('x y z', 'bx by bz')      -> 'x/bx y/by z/bz'
//   h:float('v')                            -> v rounded to float and written as %.9g
//
// Malformed arguments raise an XPath error, which fails the transformation.
#pragma once

namespace hanim::x3d {

/// The namespace URI of the extension functions.
inline constexpr const char* kExtensionNamespace = "urn:hanim:x3d2ogre";

/// Registers the functions with libxslt (global, idempotent, thread-safe; call before transforming).
void registerXsltExtensions();

}  // namespace hanim::x3d
