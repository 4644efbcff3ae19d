// A small hand-made humanoid fragment used by the core and OGRE-judged tests: bones with
// non-identity bind rotations and non-zero bind translations, listed child-before-parent; clips
// whose keys start after 0 and end before the length; a vertex with 6 weights.
#pragma once

#include "core/clip.h"
#include "core/mesh.h"
#include "core/skeleton.h"

#include <vector>

namespace hanim::test {

Skeleton testSkeleton();
std::vector<Clip> testClips();
Mesh testMesh();

}  // namespace hanim::test
