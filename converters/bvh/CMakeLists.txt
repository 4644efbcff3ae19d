# BVH motion capture: the reader, the name maps, the capture as an H-Anim humanoid with one clip.
add_library(hanim_bvh STATIC
  bvh_humanoid.cpp
  bvh_reader.cpp
  retarget.cpp
  name_map.cpp
)
target_link_libraries(hanim_bvh PUBLIC hanim_core)
set_target_properties(hanim_bvh PROPERTIES POSITION_INDEPENDENT_CODE ON)
