// Helpers for the PHA tests: small deterministic clip files (the samples' stand-ins, with lengths
// chosen so that hand arithmetic stays simple), a temporary ROOT to write modules into, and a
// one-call load + link.
#pragma once

#include "core/diagnostics.h"
#include "core/ogre_xml.h"
#include "pha/linker.h"
#include "pha/loader.h"
#include "tests/support/test_util.h"

#include <optional>
#include <string>
#include <vector>

namespace hanim::pha::test {

/// An 8-bone H-Anim leg skeleton: humanoid_root > sacroiliac > {l,r}_hip > {l,r}_knee > {l,r}_talocrural.
Skeleton legSkeleton();

/// A two-bone clip of `length` seconds: keys at 0, length/2 and length rotating `bone` about X by
/// 0, degrees, 0. Deterministic.
Clip swingClip(const std::string& name, float length, const std::string& bone, float degrees);

/// The clip files of the §12 example, written with core's writeSkeletonXml under `root`:
///  feet_movements1/Steps.skeleton.xml       left_step, right_step  (0.9 s each)
///  feet_movements2/Cool_Steps.skeleton.xml  left_step, right_step  (1.2 s each)
///  basic_movements/turn_clips.skeleton.xml  turn_left_half, turn_right_half (1.0 s each)
void writeSampleClipFiles(const std::string& root);

/// The committed sample programs folder (samples/programs in the source tree).
std::string sampleProgramsDir();

/// The `pha` executable of this build.
std::string phaBinary();

/// A temporary ROOT with helpers to write modules and link them.
class Root {
 public:
  Root();
  const std::string& path() const { return dir_.path(); }
  /// Writes `text` to ROOT/`relative` (folders created).
  std::string write(const std::string& relative, const std::string& text) const;
  /// Writes a clip file ROOT/`relative` with the given clips on legSkeleton().
  std::string writeClips(const std::string& relative, const std::vector<Clip>& clips) const;
  /// Copies the committed sample .pha files and writes the sample clip files.
  void installSamples() const;

  /// Loads ROOT/`entry` and links it; diagnostics land in `diags`.
  std::optional<Timeline> link(const std::string& entry, Diagnostics& diags, LinkOptions options = {}) const;
  /// The same, expecting failure: returns all diagnostics formatted (one per line).
  std::string errors(const std::string& entry, LinkOptions options = {}) const;

 private:
  hanim::test::TempDir dir_;
};

/// `<?xml version="1.0"?><pha tickLength="T">BODY</pha>`.
std::string module(const std::string& body, double tickLength = 1.0);

}  // namespace hanim::pha::test
