# The H-Anim validator: names, hierarchy, LOA, pose, skin, DEFs of X3D humanoids and OGRE skeletons.
add_library(hanim_validator STATIC
  defs.cpp
  fix.cpp
  hierarchy.cpp
  loa.cpp
  names.cpp
  ogre_skeleton.cpp
  parts.cpp
  places.cpp
  pose.cpp
  report.cpp
  validator.cpp
  version.cpp
  x3d_humanoid.cpp
)
target_link_libraries(hanim_validator PUBLIC hanim_x3d PRIVATE nlohmann_json::nlohmann_json)

add_executable(hanim-validate hanim_validate_main.cpp)
target_link_libraries(hanim-validate PRIVATE hanim_validator)
set_target_properties(hanim-validate PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${HANIM_TOOLS_DIR})
