# PHA: parser, module loader, linker, timeline, blender, baker, analyser (the library hanim_pha,
# which depends on core only); the `pha` command line is its own target in cli/.
file(GLOB HANIM_PHA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hanim_pha STATIC ${HANIM_PHA_SOURCES})
target_link_libraries(hanim_pha PUBLIC hanim_core)
# The JSON writers (timeline_format.cpp, analyze.cpp); nlohmann_json is header-only and no public
# header of the library includes it.
target_link_libraries(hanim_pha PRIVATE nlohmann_json::nlohmann_json)
# The plot's PNG (plot_canvas.cpp) is deflated by zlib.
find_package(ZLIB REQUIRED)
target_link_libraries(hanim_pha PRIVATE ZLIB::ZLIB)

add_subdirectory(cli)
add_subdirectory(edit)
