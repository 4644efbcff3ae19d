// Shared helpers of the viewer tests: an X display, a model on disk, small windows, pixel maths.
#pragma once

#include "core/atomic_file.h"
#include "core/ogre_xml.h"
#include "tests/support/test_util.h"
#include "viewer/headless_display.h"
#include "viewer/mannequin.h"
#include "viewer/model_loader.h"
#include "viewer/pha_source.h"
#include "viewer/viewer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace hanim::viewer::test {

/// Every test that opens a window calls this first: DISPLAY as given (xvfb-run), else a private
/// Xvfb started once for the whole test process.
inline void requireDisplay() {
  static const std::string why = ensureDisplay();
  ASSERT_EQ(why, "");
}

/// Writes the mannequin as a converted model: DIR/mannequin.{mesh.xml,skeleton.xml,material}.
/// Returns the mesh path.
inline std::string writeMannequin(const std::string& dir, glm::vec3 suit = {0.25f, 0.35f, 0.75f},
                                  glm::vec3 skin = {0.85f, 0.65f, 0.5f},
                                  MannequinDetail detail = MannequinDetail::small()) {
  const Mannequin m = makeMannequin(detail, suit, skin);
  writeFileAtomic(dir + "/mannequin.mesh.xml", writeMeshXml(m.mesh, m.skeleton.bones.size()), true);
  writeFileAtomic(dir + "/mannequin.skeleton.xml", writeSkeletonXml(m.skeleton, m.clips), true);
  writeFileAtomic(dir + "/mannequin.material", m.materialScript, true);
  return dir + "/mannequin.mesh.xml";
}

/// A small off-screen viewer (320x240 unless told) with the given models, skinned on the GPU and
/// lit per vertex unless told.
inline std::unique_ptr<Viewer> smallViewer(const std::vector<std::string>& meshes, int w = 320, int h = 240,
                                           SkinningMode skinning = SkinningMode::Gpu,
                                           Shading shading = Shading::Vertex) {
  ViewerOptions o;
  o.width = w;
  o.height = h;
  o.offscreen = true;
  o.skinning = skinning;
  o.shading = shading;
  auto v = std::make_unique<Viewer>(o);
  Diagnostics report;
  for (const std::string& m : meshes) v->addFigure(std::make_unique<Figure>(loadModel(m, {}, report), "", report));
  return v;
}

/// The sample humanoid Mira converted by this build's x3d2ogre into `dir`, with the sample walk
/// program to play on her. `skip` says why the test cannot run here (samples, converter or the
/// pha library missing); `error` is the converter's complaint when it failed.
struct WalkingMira {
  std::string mesh, program, skip, error;
};
inline WalkingMira convertMira(const std::string& dir) {
  WalkingMira m;
  const std::string mira = std::string(HANIM_SOURCE_DIR) + "/samples/humanoids/Mira.x3d";
  const std::string walks = std::string(HANIM_SOURCE_DIR) + "/samples/programs/Walks.pha";
  const std::string x3d2ogre = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";
  using hanim::test::fileExists;
  if (!fileExists(mira) || !fileExists(walks) || !fileExists(x3d2ogre)) {
    m.skip = "samples or x3d2ogre missing";
  } else {
    const auto conv = hanim::test::run({x3d2ogre, mira, "-o", dir});
    if (conv.exitCode != 0) m.error = conv.err.empty() ? "x3d2ogre failed" : conv.err;
    m.mesh = dir + "/Mira.mesh.xml";
    m.program = walks;
  }
  return m;
}

/// makePhaSource with this build's x3d2ogre: the viewer converts `.x3d` clip files (the samples'
/// clips) by running x3d2ogre (viewer/x3d_clip_tool.h), and this test program, in
/// build/tests/viewer, has no build/converters beside it. HANIM_X3D2OGRE, when already set, wins.
inline std::unique_ptr<AnimationSource> programSource(const PhaProgramSpec& spec, const Figure& f,
                                                      const PlaySettings& s) {
  ::setenv("HANIM_X3D2OGRE", HANIM_BINARY_DIR "/converters/x3d2ogre", 0);
  return makePhaSource(spec, f.skeleton(), s);
}

/// Every figure of `v` plays `program`'s main procedure (its folder is the PHA root).
inline void playProgram(Viewer& v, const std::string& program) {
  v.setSourceFactory([program](const Figure& f, const PlaySettings& s) {
    return programSource({program, std::filesystem::path(program).parent_path().string(), "main"}, f, s);
  });
}

/// Pixels that are not background: the background is a vertical gradient of greys/blues and the
/// ground a light grey, all with low saturation; `isFigure` says which pixels count.
template <class Pred>
PixelBox boxOf(const Image& img, const PixelBox& within, Pred isFigure) {
  PixelBox b{within.x1 + 1, within.y1 + 1, within.x0 - 1, within.y0 - 1};
  for (int y = within.y0; y <= within.y1; ++y)
    for (int x = within.x0; x <= within.x1; ++x)
      if (isFigure(img.at(x, y))) {
        b.x0 = std::min(b.x0, x);
        b.x1 = std::max(b.x1, x);
        b.y0 = std::min(b.y0, y);
        b.y1 = std::max(b.y1, y);
      }
  return b;
}

}  // namespace hanim::viewer::test
