// `pha bake FILE.pha --model SKELETON.skeleton.xml|MESH.mesh.xml [--root DIR] -o OUT
//  [--format ogre|x3d|gltf] [--fps N] [--force] [blending options]`: the blended program as one
// long clip (OGRE skeleton XML, X3D H-Anim with interpolators, or glTF .glb).
#include "core/atomic_file.h"
#include "core/gltf_writer.h"
#include "core/material_library.h"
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
  for (const std::string ext : {".mesh.xml", ".skeleton.xml", ".xml"})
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

Surface readSurface(const std::string& meshPath, const Mesh& mesh, Diagnostics& report) {
  MaterialLibrary library;
  library.loadFolder(folderOf(meshPath), report);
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
    if (!m->material.texture.empty())
      s.textureFiles[m->material.texture] = (fs::path(m->scriptDir) / m->material.texture).string();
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
    Diagnostics report;
    const Surface surface = m.mesh && format != "ogre" ? readSurface(c.model, *m.mesh, report) : Surface{};
    std::string bytes;
    if (format == "ogre") {
      bytes = bakeOgreSkeletonXml(m.skeleton, baked);
    } else if (format == "x3d") {
      X3dBakeModel model;
      model.name = modelStem(c.model);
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
  return {"bake", "FILE.pha --model SKELETON.skeleton.xml|MESH.mesh.xml -o OUT [--format ogre|x3d|gltf] [--fps N]",
          "bake the blended program into one clip (OGRE skeleton XML, X3D or glTF .glb)", runBake,
          "  --model FILE       the model: OGRE .skeleton.xml, or a .mesh.xml with its skeleton and the .material\n"
          "                     files beside it (X3D and glTF get the skinned mesh; X3D draws a skeleton alone as a\n"
          "                     mannequin)\n"
          "  -o OUT             output file (.skeleton.xml, .x3d or .glb picks the format)\n"
          "  --format F         ogre | x3d | gltf\n"
          "  --fps N            resample at N keys per second (default: the clips' own key times)\n"
          "  --name NAME        animation name (default: the entry procedure)\n"
          "  --force            replace an existing output\n" +
              blendOptionsHelp() + programOptionsHelp()};
}

}  // namespace hanim::pha::cli
