// Name resolution (pha-spec §4 R4.11, R4.7; D4.1, D4.6, D4.10): what the name of a call refers
// to, seen from the module that makes the call. The linker resolves every call of every module
// read with it before it checks recursion and flattens (pha/linker.h).
#pragma once

#include "core/diagnostics.h"
#include "pha/loader.h"
#include "pha/module.h"

#include <cstdint>
#include <string>

namespace hanim::pha {

/// What a call names: a clip of a clip file, or a procedure of a module, by index into the Program.
struct Callee {
  enum Kind : uint8_t { Unresolved, Clip, Procedure } kind = Unresolved;
  uint32_t a = 0;  ///< Clip: index into Program::clipFiles; Procedure: index into Program::modules
  uint32_t b = 0;  ///< Clip: index into that file's clips; Procedure: index into that module's procedures
  /// Procedure: the module the name was found through (R10.13's receiver): the caller's own module
  /// for its own and inherited procedures, else the included (or qualified) module, which may be a
  /// module that inherits the procedure from its base (R10.12). `a` is where it is defined.
  uint32_t via = 0;
  bool operator==(const Callee& o) const { return kind == o.kind && a == o.a && b == o.b; }
};

/// Resolves `call`, made by a procedure of `program.modules[module]`. The name must name exactly
/// one procedure or clip:
/// - unqualified (`walk`): among the module's own procedures, the procedures of the modules it
///   includes directly and the clips of the files it loads directly;
/// - qualified (`a.b.File.walk`): the module part names the caller itself, a module it includes
///   or a clip file it loads (as written in its `include`/`load`), matched longest first; the
///   first length that finds anything wins (D4.10);
/// - `main` is never a callee (R4.7).
/// Problems are errors in `diags` at the call, and the result is Unresolved: an unknown name
/// (what was searched, and up to 3 visible names within typo distance, pha/name_syntax.h), an
/// ambiguous one (every candidate, with a note where each is defined), a `main`, and a qualified
/// name whose module exists in the program or under ROOT but is not the caller's (D4.1). A name
/// that fails because a target the caller includes or loads could not be read adds nothing (that
/// `include`/`load` was reported). A call with an empty name is Unresolved without a message (the
/// parser reported it). `module` must be a valid index.
Callee resolveCall(const Program& program, uint32_t module, const Call& call, Diagnostics& diags);

/// The procedure `name` of module `m` as the module has it (R10.12): its own, else the nearest of
/// its base chain's; {Unresolved} when none (cycles in the chain end the search).
Callee findProcedure(const Program& program, uint32_t m, const std::string& name);

/// The base chain of module `m`: m, its base, the base's base... (stops at a missing base or a
/// cycle).
std::vector<uint32_t> baseChain(const Program& program, uint32_t m);

/// "Module.procedure": the dotted name of module `module` of `program`, a dot and the name of its
/// procedure `procedure` (both valid indices), as messages and Timeline paths show it (D6.4).
std::string qualifiedProcedureName(const Program& program, uint32_t module, uint32_t procedure);

}  // namespace hanim::pha
