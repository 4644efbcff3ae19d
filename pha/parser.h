// The PHA parser (pha-spec.md §4): one .pha file -> one Module, strictly (D4.3, D4.4, D4.7, D4.8).
#pragma once

#include "core/diagnostics.h"
#include "core/xml_document.h"
#include "pha/module.h"

#include <optional>
#include <string>
#include <string_view>

namespace hanim::pha {

/// Parses a PHA document. Every problem becomes an error in `diags` (file, line, column, rule), and
/// parsing goes on so that one run reports them all; the returned Module holds what was valid.
/// The result is usable only when no error was added. Checked here:
/// - R4.2 root `pha` with `tickLength`; R4.3 its children only load/include/procedure;
/// - R4.6 procedure names present, well-formed ([A-Za-z_][A-Za-z0-9_-]*) and unique;
/// - D4.7 a procedure (and a parallel and a sequence) holds one or more steps;
/// - R4.8 `call` has `name` and `duration`;
/// - D4.3 unknown elements and attributes, with the nearest valid name suggested; stray text;
/// - D4.4/D4.8 numbers; D4.5 `src` dotted names;
/// - R9 `parallel` (duration), `sequence` (joints, weight), `call` (weight; joints only when the
///   call is a direct child of a parallel).
/// `dottedName` is stored in Module::dottedName (the loader computes it from ROOT, D4.9).
Module parseModule(const XmlDocument& doc, const std::string& dottedName, Diagnostics& diags);

/// Reads and parses a file. A file that cannot be read or is not well-formed XML gives an error
/// (rule "io" / "xml") and nullopt.
std::optional<Module> parseModuleFile(const std::string& path, const std::string& dottedName, Diagnostics& diags);

/// D4.8 numbers: an XML Schema double (optional sign, digits with optional fraction or a fraction
/// alone, optional exponent; surrounding XML whitespace allowed) except INF, -INF and NaN, and
/// finite after conversion ("1e999" is refused). Returns nullopt when the text is not one.
std::optional<double> parseDouble(std::string_view text);

/// D4.8 `repeat`: optional '+' then digits only. Saturates at UINT64_MAX. nullopt when not digits.
std::optional<uint64_t> parseCount(std::string_view text);

}  // namespace hanim::pha
