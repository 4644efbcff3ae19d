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
#include <fstream>
#include <iostream>

namespace hanim::pha::cli {
namespace {

bool endsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

int runBake(const std::vector<std::string>& args) {
  ProgramOptions o;
  BlendSettings settings;
  BakeOptions bake;
  std::string model, out, format;
  bool force = false;
  for (size_t i = 0; i < args.size();) {
    const std::string& a = args[i];
    auto value = [&]() {
      if (i + 1 >= args.size()) throw UsageError("option " + a + " needs a value");
      i += 2;
      return args[i - 1];
    };
    try {
      if (a == "--model") {
        model = value();
      } else if (a == "-o" || a == "--output") {
        out = value();
      } else if (a == "--format") {
        format = value();
        if (format != "ogre" && format != "x3d" && format != "gltf")
          throw UsageError("--format must be ogre, x3d or gltf, not '" + format + "'");
      } else if (a == "--fps") {
        const std::string v = value();
        char* end = nullptr;
        bake.fps = std::strtod(v.c_str(), &end);
        if (end == v.c_str() || *end || !(bake.fps > 0.0) || bake.fps > 10000.0)
          throw UsageError("--fps must be a number in (0, 10000], not '" + v + "'");
      } else if (a == "--name") {
        bake.name = value();
      } else if (a == "--force") {
        force = true;
        ++i;
      } else if (!parseBlendOption(args, i, settings) && !parseProgramOption(args, i, o)) {
        throw UsageError("unknown option '" + a + "'");
      }
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  if (model.empty()) throw UsageError("--model SKELETON.skeleton.xml (or MESH.mesh.xml) is required");
  if (out.empty()) throw UsageError("-o OUT is required");
  if (format.empty()) {
    if (endsWith(out, ".x3d"))
      format = "x3d";
    else if (endsWith(out, ".glb"))
      format = "gltf";
    else
      format = "ogre";
  }
  if (!force && std::ifstream(out).good()) {
    std::cerr << out << ": error: the output exists; use --force to replace it\n";
    return 2;
  }
  Model m;
  if (const int status = loadModelForCli(model, m, std::cerr)) return status;
  Linked l = loadAndLink(o, true, std::cerr);
  if (l.status != 0 || !l.timeline) return l.status ? l.status : 1;
  if (o.mode) settings.mode = BlendMode(o.mode);
  try {
    Blender blender(*l.timeline, m.skeleton, settings);
    std::cerr << blender.diagnostics().format();
    const Clip baked = bakeClip(blender, *l.timeline, bake);
    std::string bytes;
    if (format == "ogre")
      bytes = bakeOgreSkeletonXml(m.skeleton, baked);
    else if (format == "x3d")
      bytes = bakeX3d(m.skeleton, baked, l.timeline->module.empty() ? "humanoid" : l.timeline->module);
    else
      bytes = bakeGlb(m.skeleton, baked, m.mesh ? &*m.mesh : nullptr);
    writeFileAtomic(out, bytes, force);
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: cannot bake: " << e.what() << "\n";
    return 1;
  } catch (const std::runtime_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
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
