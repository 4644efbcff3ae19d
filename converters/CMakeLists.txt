# The converters: one folder and one library each (docs/architecture.md):
#   x3d/       hanim_x3d       reading X3D scenes, the H-Anim view, the normalised H-Anim document
#   x3d2ogre/  hanim_x3d2ogre  X3D -> OGRE (bind pose, names, clips, geometry, stylesheets); x3d2ogre
#   validator/ hanim_validator H-Anim naming and hierarchy checks; hanim-validate
#   bvh/       hanim_bvh       reading BVH motion capture, name maps, the capture as a humanoid
#   bvh2hanim/ hanim_bvh2hanim BVH files -> X3D humanoids with one clip each; bvh2hanim
# The executables are written to build/converters/ (build/converters/x3d2ogre, .../hanim-validate),
# so each library builds in build/converters/<folder>-lib.
set(HANIM_TOOLS_DIR ${CMAKE_CURRENT_BINARY_DIR})
foreach(dir x3d x3d2ogre validator bvh bvh2hanim)
  add_subdirectory(${dir} ${dir}-lib)
endforeach()
