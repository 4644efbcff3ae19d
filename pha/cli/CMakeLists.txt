# The `pha` command line: hanim_pha_cli holds the subcommands (check, timeline, bake, analyze) and
# the options they share; pha_main.cpp holds their table and dispatches. `.x3d` clip files are
# and `.bvh` clip files are converted in this process by the converter libraries (program.cpp's
# x3dClipLoader).
add_library(hanim_pha_cli STATIC
  analyze.cpp
  bake.cpp
  blend_options.cpp
  check.cpp
  program.cpp
  timeline.cpp)
target_link_libraries(hanim_pha_cli PUBLIC hanim_pha hanim_x3d2ogre hanim_bvh2hanim PRIVATE nlohmann_json::nlohmann_json)

add_executable(pha pha_main.cpp)
target_link_libraries(pha PRIVATE hanim_pha_cli)
# build/pha/pha, the path the README, the scripts and the tests use.
set_target_properties(pha PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/pha)
