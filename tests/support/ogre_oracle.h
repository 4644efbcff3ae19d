// OGRE itself as the judge of our OGRE XML (ogre-xml.md §7): files are converted with
// `OgreXMLConverter -q -o` and loaded with Debian's libOgreMain, headless (no render system).
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <string>
#include <vector>

namespace hanim::test {

/// Runs `OgreXMLConverter -q -o IN OUT` (log in a temporary file). Returns the exit code;
/// `log` receives the converter's log when non-null.
int ogreXmlConvert(const std::string& in, const std::string& out, std::string* log = nullptr);

/// One bone as OGRE derives it (model space of the skeleton).
struct OgreBone {
  std::string name;
  glm::dvec3 position;
  glm::dquat orientation;
  glm::dvec3 scale;
};

/// One animation state to enable.
struct OgreState {
  std::string animation;
  float time = 0.0f;
  float weight = 1.0f;
};

/// Loads binary .skeleton / .mesh files from a folder with OGRE and evaluates them.
class OgreOracle {
 public:
  /// `dir` holds the binary files; each OgreOracle gets its own resource group.
  explicit OgreOracle(const std::string& dir);
  ~OgreOracle();

  /// Names of the skeleton's animations.
  std::vector<std::string> animations(const std::string& skeletonFile);
  /// Derived bone transforms after applying `states` (non-looping, so t == length is the end).
  std::vector<OgreBone> pose(const std::string& skeletonFile, const std::vector<OgreState>& states);
  /// The mesh's software-skinned vertex positions, per submesh, with the mesh's own skeleton
  /// (the `skeletonlink`) posed by `states`. Uses OGRE's rationalised bone assignments
  /// (<= 4 weights, renormalised) and Mesh::softwareVertexBlend.
  std::vector<std::vector<glm::vec3>> skinnedPositions(const std::string& meshFile,
                                                       const std::vector<OgreState>& states);

  /// One submesh as OGRE loads it: its material name and whether a .material script of the folder
  /// (parsed by OGRE when the folder's resource group is initialised) defines it.
  struct SubmeshMaterial {
    std::string material;
    bool defined = false;
  };
  /// Loads the mesh with its skeleton (the `skeletonlink` must name a skeleton file of the folder:
  /// throws otherwise) and lists its submeshes' materials.
  std::vector<SubmeshMaterial> meshMaterials(const std::string& meshFile);

 private:
  std::string group_;
};

}  // namespace hanim::test
