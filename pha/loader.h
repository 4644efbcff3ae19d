// The module loader (pha-spec.md §4 R4.4/R4.5, §5 R5.1/R5.2; D4.5, D4.9, D4.10, D4.11): finds
// ROOT, maps dotted names to files under it, reads every module and clip file once, and keeps the
// resolved targets of every load/include for the linker.
#pragma once

#include "core/diagnostics.h"
#include "core/ogre_xml.h"
#include "pha/clip_file_cache.h"
#include "pha/clip_source.h"
#include "pha/config.h"
#include "pha/module.h"
#include "pha/root_files.h"

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace hanim::pha {

/// The clip files `load` looks for, by extension, in the order R4.4 decides between them: OGRE
/// XML, OGRE binary, then X3D in each encoding (XML, ClassicVRML, VRML97, and gzipped; the encoding
/// and gzip are told by the content), then BVH motion capture (.bvh), converted when loaded.
const std::vector<std::string>& clipFileExtensions();
/// Whether a clip file's name (one of clipFileExtensions) is X3D or BVH, read through
/// LoadOptions::x3dClips.
bool isX3dClipFile(const std::string& source);

struct LoadOptions {
  /// ROOT (--root). "" = `rootDir` of `config` when set, else the entry file's folder (chooseRoot).
  std::string root;
  /// Configuration already read (see readConfig); only rootDir is used here.
  Config config;
  /// Converter for X3D and BVH clip files (isX3dClipFile); empty = they are refused with a clear
  /// error. It is given the file's path and reads it itself (from disk, whatever `files` is).
  X3dClipLoader x3dClips;
  /// Where ROOT, the entry file, modules and `.skeleton.xml` clip files are read from; null = the
  /// file system. Not owned; must outlive the call.
  const RootFiles* files = nullptr;
  /// Clip files kept from earlier loads (pha/clip_file_cache.h): a clip file whose version
  /// (`files`' for OGRE XML, the disk's for the binary and converted kinds, which are read from
  /// disk) is the kept one's is not read again, and one read now is kept. A file that cannot be
  /// read is not kept (so it is reported at every load). Null = read every clip file. Not owned;
  /// must outlive the call.
  ClipFileCache* clipCache = nullptr;
};

/// A clip file as loaded (R5.2: once, whatever the number of modules that load it).
struct LoadedClipFile {
  std::string dottedName;                    ///< e.g. "feet_movements1.Steps"
  std::string source;                        ///< path relative to ROOT, e.g. "feet_movements1/Steps.skeleton.xml"
  std::string path;                          ///< the path opened (ROOT + "/" + source)
  std::shared_ptr<const SkeletonFile> data;  ///< null when it could not be loaded (error reported)
};

/// Every module and clip file reachable from the entry, read once each.
struct Program {
  std::string root;                       ///< ROOT as used in paths (as given or derived; no trailing '/')
  std::string rootOrigin;                 ///< where ROOT came from (RootChoice::origin)
  std::string entryFile;                  ///< the entry file as given
  uint32_t entry = 0;                     ///< index of the entry module in `modules`
  std::vector<Module> modules;            ///< the entry first, then breadth-first include order
  std::vector<LoadedClipFile> clipFiles;  ///< first-load order
  /// Parallel to modules[i].includes / modules[i].loads: the module / clip-file index each names,
  /// or UINT32_MAX where the target was missing or unreadable (the error was reported there).
  std::vector<std::vector<uint32_t>> includeTargets, loadTargets;
  /// Parallel to modules: the module that modules[i] extends (R10.12), or UINT32_MAX when it extends
  /// nothing or its base could not be read (the error was reported at `extends`).
  std::vector<uint32_t> bases;
  /// Dotted name -> index (D4.10: two separate namespaces).
  std::map<std::string, uint32_t> moduleByName, clipFileByName;
};

/// The entry file cannot be read at all (exit status 2, architecture.md §4).
class UnreadableInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads one clip file (R4.4) as `load` does: OGRE XML through `options.files` (or the disk), a
/// binary `.skeleton` through OgreXMLConverter, X3D and BVH through `options.x3dClips`. Throws
/// InputError (rule "io", "xml", ...) at the file when it cannot be read, and at (path, 0, 0) with
/// rule R4.4 when it is X3D or BVH and there is no converter.
SkeletonFile readClipFile(const std::string& path, const LoadOptions& options);

/// Loads the entry module and, iteratively (a chain of 10,000 includes uses no deeper stack than
/// one), everything it includes and loads. Problems in modules and clip files are errors in
/// `diags` (reported at the load/include element that named the target, D4.11); the loader goes on
/// with the rest. Throws UnreadableInput when the entry file or ROOT cannot be opened.
Program loadProgram(const std::string& entryFile, const LoadOptions& options, Diagnostics& diags);

/// The dotted name of a file under ROOT (D4.9): "ROOT/a/b/File.pha" -> "a.b.File". A file outside
/// ROOT gets its bare file name without extension (decision, recorded in docs/pha-language.md).
std::string dottedNameOf(const std::string& file, const std::string& root);
std::string dottedNameOf(const std::string& file, const std::string& root, const RootFiles& files);

}  // namespace hanim::pha
