// `pha bake FILE.pha --model MODEL -o OUT [--format ogre|x3d|gltf] [--fps N] [--force] [blending and
// program options]`: the blended program as one long clip (OGRE skeleton XML, X3D H-Anim with
// interpolators, or glTF .glb); -o's extension and --format agree (core/output_policy.h).
#include "core/atomic_file.h"
#include "core/gltf_writer.h"
#include "core/material_library.h"
#include "core/output_policy.h"
#include "pha/bake_clip.h"
#include "pha/bake_gltf.h"
#include "pha/bake_ogre.h"
#include "pha/bake_x3d.h"
#include "pha/cli/blend_options.h"
#include "pha/cli/program.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>

namespace hanim::pha::cli {
namespace {

namespace fs = std::filesystem;

bool endsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

/// The model's name: its file name without .mesh.xml / .skeleton.xml (Mira for out/Mira.mesh.xml).
std::string modelStem(const std::string& path) {
  std::string name = fs::path(path).filename().string();
  for (const std::string ext : {".mesh.xml", ".skeleton.xml", ".xml", ".mesh", ".skeleton", ".x3d", ".x3dv", ".wrl",
                                ".x3d.gz", ".x3dv.gz", ".wrl.gz", ".x3dz"})
    if (endsWith(name, ext) && name.size() > ext.size()) return name.substr(0, name.size() - ext.size());
  return name;
}

std::string folderOf(const std::string& path) {
  const std::string d = fs::path(path).parent_path().string();
  return d.empty() ? "." : d;
}

/// What the mesh's submeshes are drawn with: their materials from every .material script beside
/// the mesh (core's MaterialLibrary, OGRE's pass defaults), and the file of each texture (beside
/// the script that names it).
struct Surface {
  std::vector<Material> materials;
  std::map<std::string, std::string> textureFiles;  ///< Material::texture -> file
};

Surface readSurface(const Model& model, const Mesh& mesh, Diagnostics& report) {
  const std::string& meshPath = model.meshPath;
  MaterialLibrary library;
  library.loadFolder(folderOf(meshPath), report);
  if (fs::path(model.sourceDir).lexically_normal() != fs::path(folderOf(meshPath)).lexically_normal())
    library.loadFolder(model.sourceDir, report);  // a converted model: the given file's folder
  Surface s;
  std::set<std::string> seen;
  for (const SubMesh& sm : mesh.submeshes) {
    if (!seen.insert(sm.material).second) continue;
    const ScriptMaterial* m = library.find(sm.material);
    if (!m) {
      report.warning(meshPath, 0, 0,
                     "submesh material '" + sm.material +
                         "' is in no .material file beside the mesh; the bake draws it with the default material",
                     "material.missing");
      continue;
    }
    s.materials.push_back(m->material);
    if (!m->material.texture.empty()) {
      // beside the script that names it, else beside the file given (a converted model)
      fs::path t = fs::path(m->scriptDir) / m->material.texture;
      std::error_code ec;
      if (!fs::is_regular_file(t, ec)) t = fs::path(model.sourceDir) / m->material.texture;
      s.textureFiles[m->material.texture] = t.string();
    }
  }
  return s;
}

/// ImageTexture urls for the X3D file `out`: each texture's path relative to the output's folder,
/// then its bare name (for a copy beside the texture); a texture file that does not exist is
/// left out with a warning.
std::map<std::string, std::vector<std::string>> textureUrls(const Surface& surface, const std::string& out,
                                                            Diagnostics& report) {
  std::map<std::string, std::vector<std::string>> urls;
  for (const auto& [name, file] : surface.textureFiles) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) {
      report.warning(file, 0, 0, "texture '" + name + "' not found; the X3D skin is drawn without it",
                     "material.texture");
      continue;
    }
    const std::string relative = fs::relative(file, folderOf(out), ec).generic_string();
    std::vector<std::string>& u = urls[name];
    if (!ec && !relative.empty()) u.push_back(relative);
    const std::string bare = fs::path(file).filename().string();
    if (u.empty() || u.front() != bare) u.push_back(bare);
  }
  return urls;
}

/// The formats of `-o` and the file endings that hold them (core/output_policy.h).
const std::vector<OutputFormat>& bakeFormats() {
  static const std::vector<OutputFormat> f = {{"ogre", {".skeleton.xml"}}, {"x3d", {".x3d"}}, {"gltf", {".glb"}}};
  return f;
}

struct BakeCommand {
  BlendCommandOptions blend;
  BakeOptions bake;
  std::string out, format;
};

OptionTable bakeOptions(BakeCommand& b) {
  OptionTable t;
  addBlendCommandOptions(t, b.blend, false);
  t.group("bake");
  t.add({"-o",
         {"--output"},
         "OUT",
         "output file: .skeleton.xml (ogre), .x3d (x3d) or .glb (gltf)",
         false,
         [&b](const std::string& v) { b.out = v; }});
  t.value("--format", "ogre|x3d|gltf", "output format (default: from -o's extension)", [&b](const std::string& v) {
    if (v != "ogre" && v != "x3d" && v != "gltf")
      throw UsageError("--format must be ogre, x3d or gltf, not '" + v + "'");
    b.format = v;
  });
  t.value("--fps", "N", "resample at N keys per second (default: the clips' own key times)",
          [&b](const std::string& v) { b.bake.fps = hanim::cli::parseNumber("--fps", v, 1e-3, 10000.0); });
  t.value("--name", "NAME", "animation name (default: the entry procedure)",
          [&b](const std::string& v) { b.bake.name = v; });
  return t;
}

int runBake(const std::vector<std::string>& args) {
  BakeCommand b;
  takeProgramFile(bakeOptions(b).parse(args), b.blend.program);
  BlendCommandOptions& c = b.blend;
  BakeOptions& bake = b.bake;
  const std::string& out = b.out;
  requireModel(c);
  if (out.empty()) throw UsageError("-o OUT is required");
  std::string format;
  try {
    format = outputFormatOf(out, b.format, bakeFormats(), "-o").name;
  } catch (const OutputError& e) {
    std::cerr << e.diagnostic.format() << "\n";
    return kExitUsage;
  }
  BlendInputs in;
  if (const int status = loadBlendInputs(c, out, in)) return status;
  const Timeline& tl = *in.linked.timeline;
  const Model& m = in.model;
  return runBlendWork("bake", [&] {
    Blender blender(tl, m.skeleton, c.settings);
    std::cerr << blender.diagnostics().format();
    const Clip baked = bakeClip(blender, tl, bake);
    Diagnostics report;
    const Surface surface = m.mesh && format != "ogre" ? readSurface(m, *m.mesh, report) : Surface{};
    std::string bytes;
    if (format == "ogre") {
      bytes = bakeOgreSkeletonXml(m.skeleton, baked);
    } else if (format == "x3d") {
      X3dBakeModel model;
      model.name = modelStem(requireModel(c));
      model.skeleton = &m.skeleton;
      model.mesh = m.mesh ? &*m.mesh : nullptr;
      model.materials = &surface.materials;
      model.textureUrls = textureUrls(surface, out, report);
      model.program = tl.module;
      model.diagnosticsFile = c.program.file;
      bytes = bakeX3d(model, baked, &report);
    } else {
      bytes = bakeGlb(m.skeleton, baked, m.mesh ? &*m.mesh : nullptr, &surface.materials,
                      loadGltfImages(surface.textureFiles, report));
    }
    std::cerr << report.format();
    writeFileAtomic(out, bytes, c.force);
  });
}

}  // namespace

Subcommand bakeSubcommand() {
  return {"bake", "FILE.pha --model MODEL -o OUT [--format ogre|x3d|gltf] [options]",
          "bake the blended program into one clip (OGRE skeleton XML, X3D or glTF .glb)", runBake, [] {
            static BakeCommand scratch;
            return bakeOptions(scratch);
          }};
}

}  // namespace hanim::pha::cli
