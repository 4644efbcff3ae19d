// The X3D -> OGRE conversion job, pass by pass (conversion.h).
#include "converters/x3d2ogre/conversion.h"

#include "converters/x3d/animation.h"
#include "converters/x3d/humanoid.h"
#include "converters/x3d/normalized_view.h"
#include "converters/x3d2ogre/bind_pose.h"
#include "converters/x3d2ogre/clip_keys.h"
#include "converters/x3d2ogre/humanoid_mesh.h"
#include "converters/x3d2ogre/mesh_output.h"
#include "converters/x3d2ogre/result_tree.h"
#include "converters/x3d2ogre/skeleton_output.h"
#include "converters/x3d2ogre/stylesheet.h"
#include "converters/x3d2ogre/xslt_extensions.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>

#ifndef HANIM_DEFAULT_XSLT_DIR
#define HANIM_DEFAULT_XSLT_DIR "xslt"
#endif

namespace hanim::x3d {

std::string defaultXsltDir() {
  if (const char* e = std::getenv("HANIM_XSLT_DIR"); e && *e) return e;
  return HANIM_DEFAULT_XSLT_DIR;
}

namespace {

std::string stemOf(const std::string& path) {
  std::string base = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  for (const char* ext : {".x3d", ".X3D", ".xml"})
    if (base.size() > std::strlen(ext) && base.compare(base.size() - std::strlen(ext), std::strlen(ext), ext) == 0) {
      base = base.substr(0, base.size() - std::strlen(ext));
      break;
    }
  return base;
}

// ---- pass 1: the scene, its humanoids and clips -------------------------------------------------

struct Input {
  std::unique_ptr<Scene> scene;
  std::vector<Humanoid> humanoids;
  std::vector<std::vector<X3dClip>> clips;  // per humanoid
};

/// `text` null: read the file `path`; else the text, named `path` in diagnostics.
Input readInput(const std::string& path, const std::string_view* text, const ConvertOptions& opt, Diagnostics& diags) {
  Input in;
  in.scene = text ? Scene::loadMemory(*text, path, opt.load) : Scene::load(path, opt.load);
  diags.append(in.scene->diagnostics);
  in.humanoids = findHumanoids(*in.scene, diags);
  if (in.humanoids.empty())
    throw InputError(path, 0, 0,
                     "no humanoid in this file (no HAnimHumanoid node, nor an H-Anim 1.1 Humanoid prototype instance); "
                     "nothing to convert",
                     "humanoid.missing");
  in.clips = findClips(*in.scene, in.humanoids, diags);
  return in;
}

// ---- pass 2: the maths, per humanoid --------------------------------------------------------------

struct HumanoidModel {
  BindPose bind;
  std::vector<JointClip> clips;     // per X3dClip of the humanoid
  std::optional<MeshBuild> mesh;    // unless clips only
  Diagnostics diags;                // what modelling it reported
  std::optional<InputError> error;  // why it cannot be converted (reported only if it is chosen)
};

bool finite(const Transform& t) {
  const float v[] = {t.translation.x, t.translation.y, t.translation.z, t.rotation.x, t.rotation.y,
                     t.rotation.z,    t.rotation.w,    t.scale.x,       t.scale.y,    t.scale.z};
  for (float x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

/// Numbers that fit 32-bit floats one by one can still overflow once composed (a humanoid scale
/// of 1e30 times a centre of 1e10): refused at the humanoid, before the stylesheets run.
void requireFinite(const Humanoid& h, const HumanoidModel& m) {
  const Place& hp = h.node->place;
  for (size_t j = 0; j < m.bind.bones.size(); ++j)
    if (!finite(m.bind.bones[j]))
      throw InputError(hp.file, hp.line, hp.column,
                       "the bind pose of joint '" + h.joints[j].name + "' overflows 32-bit floats (numbers too large)",
                       "x3d.number");
  for (const JointClip& c : m.clips) {
    if (!std::isfinite(c.length))
      throw InputError(hp.file, hp.line, hp.column, "a clip has a length that overflows 32-bit floats", "x3d.number");
    for (const JointTrack& t : c.tracks)
      for (const Key& k : t.keys)
        if (!finite(k.pose) || !std::isfinite(k.time))
          throw InputError(
              hp.file, hp.line, hp.column,
              "a clip of joint '" + h.joints[size_t(t.joint)].name + "' overflows 32-bit floats (numbers too large)",
              "x3d.number");
  }
}

HumanoidModel modelHumanoid(const Humanoid& h, const std::vector<X3dClip>& clips, const ConvertOptions& opt,
                            const std::string& path) {
  HumanoidModel m;
  try {
    const Place& hp = h.node->place;
    if (h.joints.empty())
      throw InputError(hp.file, hp.line, hp.column,
                       "humanoid '" + h.name + "' has no joints (its skeleton is empty); nothing to convert",
                       "hanim.nojoints");
    if (h.joints.size() > 65535) throw InputError(hp.file, hp.line, hp.column, "more than 65535 joints", "limit");
    const bool scaleAnimated = std::any_of(clips.begin(), clips.end(), [](const X3dClip& c) {
      return std::any_of(c.tracks.begin(), c.tracks.end(),
                         [](const FieldTrack& t) { return t.joint < 0 && !t.scaleTimes.empty(); });
    });
    m.bind = buildBindPose(h, m.diags, scaleAnimated);
    for (const X3dClip& c : clips) m.clips.push_back(buildClipKeys(c, h, m.bind, opt.maxRotationStep));
    // Skinned humanoids are bound in the binding pose: their default pose is a clip of its own,
    // after the X3D clips (the normalised document lists it as <h:clip pose="default">).
    if (m.bind.skinBind) m.clips.push_back(buildDefaultPose(h, m.bind));
    requireFinite(h, m);
    if (!opt.clipsOnly) {
      BindFrames frames;
      frames.humanoid = matrixOf(m.bind.humanoid);
      frames.jointChildFrame = jointChildFrames(h, m.bind);
      frames.rootBone = 0;
      MeshOptions mo;
      mo.primitiveSegments = opt.primitiveSegments;
      // textures are confined like Inlines: to the input's folder by default
      mo.confineTo = opt.load.confineTo.empty() ? dirOf(path) : opt.load.confineTo;
      m.mesh = buildHumanoidMesh(h, frames, mo, m.diags);
    }
  } catch (const InputError& e) {
    m.error = e;
  }
  return m;
}

// ---- pass 3: the normalised document with the converter's submeshes ------------------------------

/// Adds, below the element of each Shape's owner, the Shape that became triangles (with its
/// Appearance and Material DEFs and its geometry node), and per humanoid one <h:submesh> per
/// submesh: its facts and the Appearance of the first Shape in it.
void addSubmeshes(NormalizedView& view, const std::vector<Humanoid>& humanoids,
                  const std::vector<HumanoidModel>& models) {
  const auto firstChild = [](const Node* n, const char* cf) -> const Node* {
    auto v = n->childrenIn(cf);
    return v.empty() ? nullptr : v.front();
  };
  const auto appearance = [&](xmlNode* parent, const Node* shape) {
    if (const Node* app = firstChild(shape, "appearance")) {
      xmlNode* a = view.addElement(parent, "Appearance", app);
      if (const Node* mat = firstChild(app, "material")) view.addElement(a, "Material", mat);
      if (const Node* tex = firstChild(app, "texture")) view.addElement(a, tex->type.c_str(), tex);
    }
  };
  for (size_t hi = 0; hi < humanoids.size(); ++hi) {
    const HumanoidModel& m = models[hi];
    if (!m.mesh) continue;
    xmlNode* he = view.humanoidElement(hi);
    std::vector<const Node*> first(m.mesh->mesh.submeshes.size(), nullptr);
    for (const ShapeUse& u : m.mesh->shapes) {
      if (!first[u.submesh]) first[u.submesh] = u.shape;
      const std::vector<xmlNode*> owners =
          u.owner == humanoids[hi].node ? std::vector<xmlNode*>{he} : view.elementsOf(u.owner);
      for (xmlNode* owner : owners) {
        xmlNode* s = view.addElement(owner, "Shape", u.shape);
        if (owner == he) view.setAttribute(s, "containerField", "skin");
        view.setAttribute(s, "submesh", std::to_string(u.submesh), true);
        appearance(s, u.shape);
        if (const Node* g = firstChild(u.shape, "geometry")) view.addElement(s, g->type.c_str(), g);
      }
    }
    for (size_t i = 0; i < m.mesh->mesh.submeshes.size(); ++i) {
      const SubMesh& sm = m.mesh->mesh.submeshes[i];
      const Geometry& g = sm.geometry;
      xmlNode* e = view.addElement(he, "submesh", nullptr, true);
      view.setAttribute(e, "index", std::to_string(i));
      view.setAttribute(e, "vertices", std::to_string(g.vertexCount()));
      view.setAttribute(e, "triangles", std::to_string(sm.indices.size() / 3));
      view.setAttribute(e, "normals", g.normals.empty() ? "false" : "true");
      view.setAttribute(e, "uvsets", std::to_string(g.uvs.size()));
      view.setAttribute(e, "colours", g.colours.empty() ? "false" : "true");
      view.setAttribute(e, "wide-indices", g.vertexCount() > 65535 ? "true" : "false");
      view.setAttribute(e, "assignments", std::to_string(sm.assignments.size()));
      if (first[i]) appearance(e, first[i]);
    }
  }
}

// ---- pass 4: the stylesheets ------------------------------------------------------------------------

SkeletonFacts skeletonFacts(const std::vector<Humanoid>& humanoids, const std::vector<HumanoidModel>& models) {
  SkeletonFacts f;
  for (size_t hi = 0; hi < humanoids.size(); ++hi) {
    SkeletonFacts::Humanoid x;
    const Humanoid& h = humanoids[hi];
    for (const HumanoidJoint& j : h.joints) {
      x.parents.push_back(j.parent);
      x.names.push_back(!j.name.empty() ? j.name : j.node->def);
    }
    // A humanoid that could not be modelled has identity bind poses here; it fails if it is chosen.
    x.bind = models[hi].bind.bones;
    x.bind.resize(h.joints.size());
    for (const JointClip& c : models[hi].clips) x.clipLengths.push_back(c.length);
    f.humanoids.push_back(std::move(x));
  }
  return f;
}

struct Decisions {
  SkeletonMapping skeleton;
  std::optional<MeshMapping> mesh;
};

Decisions runStylesheets(NormalizedView& view, const std::string& baseName, const ConvertOptions& opt,
                         const std::vector<Humanoid>& humanoids, const std::vector<HumanoidModel>& models,
                         Diagnostics& diags) {
  const std::string dir = opt.xsltDir.empty() ? defaultXsltDir() : opt.xsltDir;
  Decisions d;
  {
    const std::string path = dir + "/skeleton.xsl";
    const std::shared_ptr<const Stylesheet> style = Stylesheet::cached(path);
    const SkeletonFacts facts = skeletonFacts(humanoids, models);
    std::vector<std::vector<Transform>> binds;
    for (const SkeletonFacts::Humanoid& x : facts.humanoids) binds.push_back(x.bind);
    Stylesheet::Result result = [&] {
      BindPoseScope scope(binds);
      // keep-names only when asked for: otherwise the stylesheet's own default decides
      std::vector<std::pair<std::string, std::string>> params{{"name", baseName}};
      if (opt.keepNames) params.push_back({"keep-names", "true"});
      return style->transform(view.document(), params);
    }();
    ResultTree tree(result.get(), path);
    diags.append(tree.takeDiagnostics(view));
    d.skeleton = readSkeletonOutput(tree, facts);
  }
  const HumanoidModel& m = models[d.skeleton.humanoid];
  if (m.error) throw *m.error;
  if (!m.mesh || m.mesh->mesh.submeshes.empty()) return d;
  {
    const std::string path = dir + "/mesh.xsl";
    const std::shared_ptr<const Stylesheet> style = Stylesheet::cached(path);
    Stylesheet::Result result = style->transform(
        view.document(),
        {{"name", baseName}, {"humanoid", std::to_string(d.skeleton.humanoid)}, {"skeleton", baseName + ".skeleton"}});
    ResultTree tree(result.get(), path);
    diags.append(tree.takeDiagnostics(view));
    d.mesh = readMeshOutput(tree, m.mesh->mesh, baseName + ".skeleton");
  }
  return d;
}

// ---- pass 5: the model with the stylesheets' decisions, and the files -----------------------------

SkeletonFile assembleSkeleton(const SkeletonMapping& map, const Humanoid& h, const HumanoidModel& m) {
  SkeletonFile f;
  f.cumulative = map.cumulative;
  for (size_t id = 0; id < map.bones.size(); ++id) {
    const int joint = map.jointOfBone[id];
    Bone b;
    b.name = map.bones[id];
    const int parentJoint = h.joints[size_t(joint)].parent;
    b.parent = parentJoint < 0 ? -1 : map.boneOfJoint[size_t(parentJoint)];
    b.bind = m.bind.bones[size_t(joint)];
    f.skeleton.bones.push_back(std::move(b));
  }
  for (const SkeletonMapping::Animation& a : map.animations) {
    const JointClip& jc = m.clips[a.clip];
    Clip c;
    c.name = a.name;
    c.length = jc.length;
    for (const JointTrack& jt : jc.tracks)
      c.tracks.push_back({map.bones[size_t(map.boneOfJoint[size_t(jt.joint)])], jt.keys});
    f.clips.push_back(std::move(c));
  }
  return f;
}

/// Texture/normal/colour index problems are repaired by the geometry functions (a default value is
/// used); only coordinate indices that point nowhere lose geometry.
bool attributeIndex(const std::string& message) {
  return message.find("texCoordIndex") != std::string::npos || message.find("normalIndex") != std::string::npos ||
         message.find("colorIndex") != std::string::npos;
}

/// References that point nowhere (a ROUTE to a missing node, a coordinate or skin index outside its
/// array) mean the file is broken: they are errors for the converter (exit 1, nothing written),
/// although the scene loader and the geometry functions report them as warnings and carry on.
void promoteBrokenReferences(Diagnostics& d) {
  for (Diagnostic& x : d.items)
    if (x.severity == Severity::Warning &&
        (x.rule == "x3d.route" || (x.rule == "x3d.geometry.index" && !attributeIndex(x.message))))
      x.severity = Severity::Error;
}

struct Prepared {
  Input input;
  std::vector<HumanoidModel> models;
  NormalizedView view;
};

Prepared prepare(const std::string& path, const std::string_view* text, const ConvertOptions& opt, Diagnostics& diags) {
  Input in = readInput(path, text, opt, diags);
  std::vector<HumanoidModel> models;
  for (size_t hi = 0; hi < in.humanoids.size(); ++hi)
    models.push_back(modelHumanoid(in.humanoids[hi], in.clips[hi], opt, path));
  NormalizedView view(*in.scene, in.humanoids, in.clips);
  addSubmeshes(view, in.humanoids, models);
  return {std::move(in), std::move(models), std::move(view)};
}

}  // namespace

std::string normalizedDocument(const std::string& path, const ConvertOptions& opt, Diagnostics& diags) {
  Prepared p = prepare(path, nullptr, opt, diags);
  for (const HumanoidModel& m : p.models) diags.append(m.diags);
  return p.view.text();
}

namespace {

Conversion convert(const std::string& path, const std::string_view* text, const ConvertOptions& opt,
                   Diagnostics& diags) {
  Conversion out;
  out.baseName = opt.name.empty() ? stemOf(path) : opt.name;
  Prepared p = prepare(path, text, opt, diags);
  Diagnostics decided;
  const Decisions d = runStylesheets(p.view, out.baseName, opt, p.input.humanoids, p.models, decided);
  const Humanoid& h = p.input.humanoids[d.skeleton.humanoid];
  HumanoidModel& m = p.models[d.skeleton.humanoid];
  diags.append(m.diags);
  diags.append(decided);
  const Place& hp = h.node->place;

  const SkeletonFile model = assembleSkeleton(d.skeleton, h, m);
  out.skeletonXml = writeSkeletonXml(model.skeleton, model.clips, nullptr, model.cumulative);
  out.skeleton = asRead(model);  // what reading skeletonXml gives, bit for bit
  if (p.input.clips[d.skeleton.humanoid].empty())
    diags.note(hp.file, hp.line, hp.column, "no animation reaches this humanoid's joints; the skeleton has no clips",
               "clip.none");
  else if (out.skeleton.clips.empty())
    diags.note(hp.file, hp.line, hp.column,
               "the skeleton stylesheet wrote none of the humanoid's " +
                   std::to_string(p.input.clips[d.skeleton.humanoid].size()) + " clips",
               "clip.none");

  out.summary.input = path;
  out.summary.humanoid = !h.name.empty() ? h.name : h.node->def;
  out.summary.joints = h.joints.size();
  out.summary.bones = out.skeleton.skeleton.bones.size();
  for (size_t i = 0; i < out.skeleton.clips.size(); ++i) {
    const Clip& c = out.skeleton.clips[i];
    ClipSummary cs;
    cs.name = c.name;
    cs.length = c.length;
    cs.tracks = c.tracks.size();
    for (const Track& t : c.tracks) cs.keys += t.keys.size();
    const std::vector<X3dClip>& x3dClips = p.input.clips[d.skeleton.humanoid];
    const size_t ci = d.skeleton.animations[i].clip;
    cs.source = ci < x3dClips.size() ? x3dClips[ci].source : "default pose";
    out.summary.clips.push_back(cs);
  }
  double ymin = 1e300, ymax = -1e300;
  for (const Trs& x : m.bind.bindModel) ymin = std::min(ymin, x.t.y), ymax = std::max(ymax, x.t.y);

  if (m.mesh && m.mesh->mesh.submeshes.empty())
    // OgreXMLConverter rejects a mesh without submeshes, so none is written.
    diags.warning(
        hp.file, hp.line, hp.column,
        "humanoid '" + out.summary.humanoid + "' has no geometry; only the skeleton is written (no mesh, no material)",
        "mesh.empty");
  if (d.mesh) {
    MeshBuild& mb = *m.mesh;
    out.mesh.skeletonLink = out.baseName + ".skeleton";
    for (size_t i : d.mesh->order) {
      SubMesh sm = std::move(mb.mesh.submeshes[i]);
      sm.material = d.mesh->materials[i];
      for (BoneAssignment& a : sm.assignments) a.bone = uint16_t(d.skeleton.boneOfJoint[a.bone]);
      const WeightReport& r = mb.weightLimits[i];
      if (r.verticesOverLimit)
        diags.warning("", 0, 0,
                      "submesh '" + sm.material + "': " + std::to_string(r.verticesOverLimit) +
                          " vertices had more than 4 joint weights; the " + std::to_string(r.influencesDropped) +
                          " lowest were dropped (largest " + formatFloat(r.maxDroppedWeight) +
                          ") and the rest renormalised",
                      "skin.limit");
      Material mat = mb.materials[i];
      mat.name = sm.material;
      out.mesh.submeshes.push_back(std::move(sm));
      out.materials.push_back(std::move(mat));
    }
    out.textureFiles = mb.textureFiles;
    for (const SubMesh& sm : out.mesh.submeshes) {
      for (const glm::vec3& v : sm.geometry.positions)
        ymin = std::min(ymin, double(v.y)), ymax = std::max(ymax, double(v.y));
      out.summary.vertices += sm.geometry.vertexCount();
      out.summary.triangles += sm.indices.size() / 3;
    }
    out.summary.submeshes = out.mesh.submeshes.size();
    out.meshXml = writeMeshXml(out.mesh, out.skeleton.skeleton.bones.size());
    out.materialScript = writeMaterialScript(out.materials);
  }
  out.summary.height = ymax > ymin ? ymax - ymin : 0.0;

  CoverageInput cov;
  cov.scene = p.input.scene.get();
  cov.humanoids = &p.input.humanoids;
  cov.clips = &p.input.clips;
  cov.chosen = d.skeleton.humanoid;
  cov.skeleton = &d.skeleton;
  if (m.mesh) {
    cov.mesh = &*m.mesh;
    cov.submeshMaterials = d.mesh ? d.mesh->materials : std::vector<std::string>(m.mesh->mesh.submeshes.size());
  }
  cov.skeletonName = out.baseName;
  out.summary.coverage = accountFor(cov, diags);
  promoteBrokenReferences(diags);
  diags.sortByPlace(path);
  return out;
}

}  // namespace

Conversion convertX3d(const std::string& path, const ConvertOptions& opt, Diagnostics& diags) {
  return convert(path, nullptr, opt, diags);
}

Conversion convertX3dText(std::string_view text, const std::string& name, const ConvertOptions& opt,
                          Diagnostics& diags) {
  return convert(name, &text, opt, diags);
}

SkeletonFile convertClipsFromX3d(const std::string& path, Diagnostics& diags) {
  ConvertOptions opt;
  opt.clipsOnly = true;
  return convertX3d(path, opt, diags).skeleton;
}

}  // namespace hanim::x3d
