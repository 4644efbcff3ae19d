# bvh2hanim: BVH captures -> H-Anim 2.0 humanoids (X3D) with their motion as one clip.
add_library(hanim_bvh2hanim STATIC conversion.cpp)
target_link_libraries(hanim_bvh2hanim PUBLIC hanim_bvh hanim_x3d2ogre)

add_executable(bvh2hanim bvh2hanim_main.cpp)
target_link_libraries(bvh2hanim PRIVATE hanim_bvh2hanim nlohmann_json::nlohmann_json Threads::Threads)
set_target_properties(bvh2hanim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${HANIM_TOOLS_DIR})
