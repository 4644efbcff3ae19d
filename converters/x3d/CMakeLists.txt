# Reading X3D scenes (XML encoding): DEF/USE, prototypes, Inline, ROUTEs; the H-Anim view.
add_library(hanim_x3d STATIC
  animation.cpp
  humanoid.cpp
  normalized_view.cpp
  scene.cpp
  scene_limits.cpp
  skin_check.cpp
  time_warp.cpp
)
target_link_libraries(hanim_x3d PUBLIC hanim_core)
