# X3D H-Anim -> OGRE: bind pose, bone names, clips, geometry, the stylesheet runner; glTF export.
add_library(hanim_x3d2ogre STATIC
  bind_pose.cpp
  clip_keys.cpp
  conversion.cpp
  coverage.cpp
  ear_clip.cpp
  geometry.cpp
  geometry_builder.cpp
  gltf_export.cpp
  humanoid_mesh.cpp
  mesh_output.cpp
  primitives.cpp
  result_tree.cpp
  skeleton_output.cpp
  stylesheet.cpp
  xslt_extensions.cpp
)
target_link_libraries(hanim_x3d2ogre PUBLIC hanim_x3d PRIVATE LibXslt::LibXslt LibXslt::LibExslt Threads::Threads)
target_compile_definitions(hanim_x3d2ogre PRIVATE HANIM_DEFAULT_XSLT_DIR="${HANIM_XSLT_DIR}")

add_executable(x3d2ogre x3d2ogre_main.cpp)
target_link_libraries(x3d2ogre PRIVATE hanim_x3d2ogre nlohmann_json::nlohmann_json Threads::Threads)
set_target_properties(x3d2ogre PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${HANIM_TOOLS_DIR})
