// `pha bake FILE.pha --model SKELETON.skeleton.xml|MESH.mesh.xml [--root DIR] -o OUT
//  [--format ogre|x3d|gltf] [--fps N] [--force] [blending options]`: the blended program as one
// long clip (OGRE skeleton XML, X3D H-Anim with interpolators, or glTF .glb).
#include "core/atomic_file.h"
#include "pha/bake_clip.h"
#include "pha/bake_gltf.h"
#include "pha/bake_ogre.h"
#include "pha/bake_x3d.h"
#include "pha/cli/blend_options.h"
#include "pha/cli/program.h"

#include <cstdlib>
#include <iostream>

namespace hanim::pha::cli {
namespace {

bool endsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

int runBake(const std::vector<std::string>& args) {
  BlendCommandOptions c;
  BakeOptions bake;
  std::string out, format;
  for (size_t i = 0; i < args.size();) {
    const std::string& a = args[i];
    if (a == "-o" || a == "--output") {
      out = optionValue(args, i);
    } else if (a == "--format") {
      format = optionValue(args, i);
      if (format != "ogre" && format != "x3d" && format != "gltf")
        throw UsageError("--format must be ogre, x3d or gltf, not '" + format + "'");
    } else if (a == "--fps") {
      const std::string v = optionValue(args, i);
      char* end = nullptr;
      bake.fps = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end || !(bake.fps > 0.0) || bake.fps > 10000.0)
        throw UsageError("--fps must be a number in (0, 10000], not '" + v + "'");
    } else if (a == "--name") {
      bake.name = optionValue(args, i);
    } else if (!parseBlendCommandOption(args, i, c)) {
      throw UsageError("unknown option '" + a + "'");
    }
  }
  requireModel(c);
  if (out.empty()) throw UsageError("-o OUT is required");
  if (format.empty()) {
    if (endsWith(out, ".x3d"))
      format = "x3d";
    else if (endsWith(out, ".glb"))
      format = "gltf";
    else
      format = "ogre";
  }
  BlendInputs in;
  if (const int status = loadBlendInputs(c, out, in)) return status;
  const Timeline& tl = *in.linked.timeline;
  const Model& m = in.model;
  return runBlendWork("bake", [&] {
    Blender blender(tl, m.skeleton, c.settings);
    std::cerr << blender.diagnostics().format();
    const Clip baked = bakeClip(blender, tl, bake);
    std::string bytes;
    if (format == "ogre")
      bytes = bakeOgreSkeletonXml(m.skeleton, baked);
    else if (format == "x3d")
      bytes = bakeX3d(m.skeleton, baked, tl.module.empty() ? "humanoid" : tl.module);
    else
      bytes = bakeGlb(m.skeleton, baked, m.mesh ? &*m.mesh : nullptr);
    writeFileAtomic(out, bytes, c.force);
  });
}

}  // namespace

Subcommand bakeSubcommand() {
  return {
      "bake", "FILE.pha --model SKELETON.skeleton.xml|MESH.mesh.xml -o OUT [--format ogre|x3d|gltf] [--fps N]",
      "bake the blended program into one clip (OGRE skeleton XML, X3D or glTF .glb)", runBake,
      "  --model FILE       the model: OGRE .skeleton.xml, or a .mesh.xml (its skeleton; glTF gets the skinned mesh)\n"
      "  -o OUT             output file (.skeleton.xml, .x3d or .glb picks the format)\n"
      "  --format F         ogre | x3d | gltf\n"
      "  --fps N            resample at N keys per second (default: the clips' own key times)\n"
      "  --name NAME        animation name (default: the entry procedure)\n"
      "  --force            replace an existing output\n" +
          blendOptionsHelp() + programOptionsHelp()};
}

}  // namespace hanim::pha::cli
