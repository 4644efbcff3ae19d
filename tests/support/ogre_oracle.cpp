#include "tests/support/ogre_oracle.h"

#include "tests/support/test_util.h"

#include <OGRE/Ogre.h>
#include <OGRE/OgreDefaultHardwareBufferManager.h>

#include <memory>
#include <mutex>
#include <stdexcept>

namespace hanim::test {

int ogreXmlConvert(const std::string& in, const std::string& out, std::string* log) {
  TempDir tmp;
  const std::string logFile = tmp.file("OgreXMLConverter.log");
  RunResult r = run({"OgreXMLConverter", "-q", "-o", "-log", logFile, in, out}, tmp.path());
  if (log) *log = fileExists(logFile) ? readText(logFile) : r.err;
  return r.exitCode;
}

namespace {

struct OgreRuntime {
  std::unique_ptr<Ogre::LogManager> logs;
  std::unique_ptr<Ogre::Root> root;
  std::unique_ptr<Ogre::DefaultHardwareBufferManager> buffers;
  int groups = 0;

  OgreRuntime() {
    logs = std::make_unique<Ogre::LogManager>();
    logs->createLog("ogre-oracle.log", true, false, true);  // no file, no debugger output
    logs->setLogDetail(Ogre::LL_LOW);
    root = std::make_unique<Ogre::Root>("", "", "");
    buffers = std::make_unique<Ogre::DefaultHardwareBufferManager>();
  }
};

OgreRuntime& runtime() {
  static OgreRuntime rt;  // one OGRE per process (Root is a singleton)
  return rt;
}

std::mutex& lock() {
  static std::mutex m;
  return m;
}

Ogre::AnimationStateSet applyStates(const Ogre::SkeletonPtr& skel, const std::vector<OgreState>& states) {
  Ogre::AnimationStateSet set;
  skel->_initAnimationState(&set);
  for (const OgreState& s : states) {
    if (!set.hasAnimationState(s.animation)) throw std::runtime_error("OGRE: no animation '" + s.animation + "'");
    Ogre::AnimationState* st = set.getAnimationState(s.animation);
    st->setLoop(false);
    st->setEnabled(true);
    st->setTimePosition(s.time);
    st->setWeight(s.weight);
  }
  skel->setAnimationState(set);
  return set;
}

}  // namespace

OgreOracle::OgreOracle(const std::string& dir) {
  std::lock_guard<std::mutex> g(lock());
  OgreRuntime& rt = runtime();
  group_ = "oracle" + std::to_string(++rt.groups);
  auto& rgm = Ogre::ResourceGroupManager::getSingleton();
  rgm.createResourceGroup(group_);
  rgm.addResourceLocation(dir, "FileSystem", group_);
  rgm.initialiseResourceGroup(group_);
}

OgreOracle::~OgreOracle() {
  std::lock_guard<std::mutex> g(lock());
  Ogre::ResourceGroupManager::getSingleton().destroyResourceGroup(group_);
}

std::vector<std::string> OgreOracle::animations(const std::string& skeletonFile) {
  std::lock_guard<std::mutex> g(lock());
  Ogre::SkeletonPtr skel =
      Ogre::static_pointer_cast<Ogre::Skeleton>(Ogre::SkeletonManager::getSingleton().load(skeletonFile, group_));
  std::vector<std::string> r;
  for (unsigned short i = 0; i < skel->getNumAnimations(); ++i) r.push_back(skel->getAnimation(i)->getName());
  return r;
}

std::vector<OgreBone> OgreOracle::pose(const std::string& skeletonFile, const std::vector<OgreState>& states) {
  std::lock_guard<std::mutex> g(lock());
  Ogre::SkeletonPtr skel =
      Ogre::static_pointer_cast<Ogre::Skeleton>(Ogre::SkeletonManager::getSingleton().load(skeletonFile, group_));
  applyStates(skel, states);
  std::vector<OgreBone> r;
  for (unsigned short i = 0; i < skel->getNumBones(); ++i) {
    Ogre::Bone* b = skel->getBone(i);
    const Ogre::Vector3 p = b->_getDerivedPosition();
    const Ogre::Quaternion q = b->_getDerivedOrientation();
    const Ogre::Vector3 s = b->_getDerivedScale();
    r.push_back({b->getName(), {p.x, p.y, p.z}, glm::dquat(q.w, q.x, q.y, q.z), {s.x, s.y, s.z}});
  }
  skel->reset(true);
  return r;
}

std::vector<std::vector<glm::vec3>> OgreOracle::skinnedPositions(const std::string& meshFile,
                                                                 const std::vector<OgreState>& states) {
  std::lock_guard<std::mutex> g(lock());
  Ogre::MeshPtr mesh = Ogre::MeshManager::getSingleton().load(meshFile, group_);
  if (!mesh->hasSkeleton()) throw std::runtime_error("OGRE: mesh '" + meshFile + "' has no skeleton");
  mesh->_updateCompiledBoneAssignments();  // what Entity does: adds blend indices and weights
  Ogre::SkeletonPtr skel = mesh->getSkeleton();
  applyStates(skel, states);
  std::vector<Ogre::Affine3> matrices(skel->getNumBones());
  skel->_getBoneMatrices(matrices.data());
  std::vector<std::vector<glm::vec3>> out;
  for (unsigned short si = 0; si < mesh->getNumSubMeshes(); ++si) {
    Ogre::SubMesh* sub = mesh->getSubMesh(si);
    const Ogre::VertexData* src = sub->useSharedVertices ? mesh->sharedVertexData : sub->vertexData;
    const Ogre::Mesh::IndexMap& map =
        sub->useSharedVertices ? mesh->sharedBlendIndexToBoneIndexMap : sub->blendIndexToBoneIndexMap;
    std::vector<const Ogre::Affine3*> blend(map.size());
    for (size_t i = 0; i < map.size(); ++i) blend[i] = &matrices[map[i]];
    std::unique_ptr<Ogre::VertexData> dst(src->clone(true));
    Ogre::Mesh::softwareVertexBlend(src, dst.get(), blend.data(), blend.size(), false);
    const Ogre::VertexElement* pe = dst->vertexDeclaration->findElementBySemantic(Ogre::VES_POSITION);
    Ogre::HardwareVertexBufferSharedPtr buf = dst->vertexBufferBinding->getBuffer(pe->getSource());
    auto* base = static_cast<unsigned char*>(buf->lock(Ogre::HardwareBuffer::HBL_READ_ONLY));
    std::vector<glm::vec3> pos(dst->vertexCount);
    for (size_t v = 0; v < dst->vertexCount; ++v) {
      float* f = nullptr;
      pe->baseVertexPointerToElement(base + (dst->vertexStart + v) * buf->getVertexSize(), &f);
      pos[v] = glm::vec3(f[0], f[1], f[2]);
    }
    buf->unlock();
    out.push_back(std::move(pos));
  }
  skel->reset(true);
  return out;
}

std::vector<OgreOracle::SubmeshMaterial> OgreOracle::meshMaterials(const std::string& meshFile) {
  std::lock_guard<std::mutex> g(lock());
  Ogre::MeshPtr mesh = Ogre::MeshManager::getSingleton().load(meshFile, group_);
  if (!mesh->hasSkeleton()) throw std::runtime_error("OGRE: mesh '" + meshFile + "' has no skeleton");
  if (!mesh->getSkeleton()) throw std::runtime_error("OGRE: mesh '" + meshFile + "': its skeleton did not load");
  std::vector<SubmeshMaterial> out;
  for (unsigned short si = 0; si < mesh->getNumSubMeshes(); ++si) {
    const std::string name = mesh->getSubMesh(si)->getMaterialName();
    out.push_back({name, Ogre::MaterialManager::getSingleton().resourceExists(name, group_)});
  }
  return out;
}

}  // namespace hanim::test
