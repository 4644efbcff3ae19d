// The humanoid a program plays on, in any of the forms the suite reads (architecture.md §4, the
// same in `pha` and `pha-view`): OGRE XML (.mesh.xml, .skeleton.xml) as it is; binary OGRE
// (.mesh, .skeleton) converted to XML by OgreXMLConverter; an X3D H-Anim humanoid converted by
// the suite's converter (in `pha` the converter library, in `pha-view` the x3d2ogre program: the
// caller hands it in). Converted files go to a folder of this process (core/process_temp_dir.h).
#pragma once

#include "core/diagnostics.h"

#include <functional>
#include <optional>
#include <string>

namespace hanim {

enum class ModelForm { OgreXml, OgreBinary, X3d };

/// The form of a model file, by its name: .mesh.xml / .skeleton.xml; .mesh / .skeleton; .x3d,
/// .x3dv, .wrl, .x3dz (and .gz of any of them). nullopt for anything else.
std::optional<ModelForm> modelFormOf(const std::string& path);

/// Converts the X3D humanoid `x3d` into `outDir` as STEM.skeleton.xml, STEM.mesh.xml and
/// STEM.material (the mesh and materials when the humanoid has geometry); throws InputError for a
/// file that cannot be converted. Its notes and warnings go to `report`.
using X3dModelConverter = std::function<void(const std::string& x3d, const std::string& outDir, const std::string& stem,
                                             Diagnostics& report)>;

/// A model as OGRE XML files.
struct OgreXmlModel {
  std::string path;                     ///< the .mesh.xml (or .skeleton.xml for a skeleton alone) to read
  std::string sourceDir;                ///< the given file's folder: its .material files and textures
  ModelForm form = ModelForm::OgreXml;  ///< the form it was given in
};

/// A binary OGRE .mesh or .skeleton converted by OgreXMLConverter into a fresh folder of this
/// process; returns the XML file's path. Throws InputError [ogre.convert] when it fails.
std::string ogreBinaryAsXml(const std::string& path);

/// `path` as OGRE XML: as it is, or converted (a binary mesh's linked binary skeleton too, into
/// the same folder, so the mesh's <skeletonlink> finds it). Throws InputError: a file that does
/// not exist or cannot be read [io], a name of no model form [model.form], a conversion that
/// fails [ogre.convert] (or the converter's own error for X3D).
OgreXmlModel ogreXmlModel(const std::string& path, const X3dModelConverter& x3d, Diagnostics& report);

}  // namespace hanim
