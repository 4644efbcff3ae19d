# Reading X3D scenes (XML, ClassicVRML and VRML97 encodings, gzipped or not): DEF/USE, prototypes,
# Inline, ROUTEs; the H-Anim view.
add_library(hanim_x3d STATIC
  animation.cpp
  humanoid.cpp
  normalized_view.cpp
  scene.cpp
  scene_input.cpp
  scene_limits.cpp
  skin_check.cpp
  time_warp.cpp
  vrml_lexer.cpp
  vrml_reader.cpp
)
find_package(ZLIB REQUIRED)
target_link_libraries(hanim_x3d PUBLIC hanim_core PRIVATE ZLIB::ZLIB)
