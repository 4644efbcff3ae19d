// The fuzz harnesses: one function per input format, run on arbitrary bytes. Each is
// called by its libFuzzer target (tests/fuzz/<name>_fuzz.cpp, built with HANIM_FUZZ=ON) and, in the
// normal test suite, on every input kept under tests/fuzz-regressions/<name>/ and every committed
// seed (tests/fuzz/replay_test.cpp). A harness returns normally for every input: diagnostics and
// InputErrors are correct answers; a crash, a sanitizer report, a hang or any other exception is
// a bug.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace hanim::fuzz {

/// OGRE .skeleton.xml / .mesh.xml readers, and the writers on what they read.
void ogreXml(std::string_view bytes);
/// The PHA parser (pha-spec §4) and the D4.8 number grammars.
void phaParser(std::string_view bytes);
/// The language-2 expression parser and evaluator (pha-spec R10.5) on one expression's text.
void phaExpression(std::string_view bytes);
/// Loader + linker + blender on an in-memory ROOT (see phaBundle below); language-2 programs
/// (params, {EXPR}, let, if, repeat, extends) included.
void phaLink(std::string_view bytes);
/// x3d2ogre's whole conversion, stylesheets included, into memory.
void x3dConvert(std::string_view bytes);
/// hanim-validate on an X3D scene or an OGRE skeleton.
void validator(std::string_view bytes);
/// The ClassicVRML / VRML97 reader into the scene, the H-Anim view and --fix (an X3D 4 header is
/// put before a text that has none).
void vrmlReader(std::string_view bytes);
/// The BVH reader, then the capture as a humanoid and its X3D text (what bvh2hanim writes).
void bvhReader(std::string_view bytes);
/// The program editor's document (pha/edit): outline spans, a walk of structural edits (each one
/// leaves well-formed XML or is refused unchanged), layout, and undo back to the input.
void phaEdit(std::string_view bytes);
/// gzip input told by its content (inflating with the size limit), then the encoding's reader.
void gzipInput(std::string_view bytes);

struct Harness {
  const char* name;  ///< the libFuzzer target is <name>_fuzz; regressions live in tests/fuzz-regressions/<name>/
  void (*run)(std::string_view);
};
/// Every harness, for the replay test.
const std::vector<Harness>& harnesses();

/// One file of a PHA bundle.
struct BundleFile {
  std::string_view path;  ///< relative to ROOT ("Main.pha" for the first)
  std::string_view text;
};
/// Splits a PHA fuzz input into files. The input is the entry module, optionally followed by more
/// files, each introduced by a line "==> PATH" (PATH relative to ROOT, e.g. "m/Lib.pha" or
/// "c/Clips.skeleton.xml"; ".." may climb out of ROOT, which the loader must refuse, D4.5).
std::vector<BundleFile> phaBundle(std::string_view bytes);

}  // namespace hanim::fuzz
