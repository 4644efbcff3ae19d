# PHA: parser, module loader, linker, timeline, sampler/blender, baker, analyser; CLI `pha`.
file(GLOB HANIM_PHA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER HANIM_PHA_SOURCES EXCLUDE REGEX "_main\\.cpp$")
if(HANIM_PHA_SOURCES)
  add_library(hanim_pha STATIC ${HANIM_PHA_SOURCES})
  target_link_libraries(hanim_pha PUBLIC hanim_core nlohmann_json::nlohmann_json)
  if(TARGET hanim_x3d2ogre)
    target_link_libraries(hanim_pha PUBLIC hanim_x3d2ogre)
    # `.x3d` clip files are converted on the fly (pha/cli.cpp wires converters/x3d2ogre/conversion.h in).
    target_compile_definitions(hanim_pha PRIVATE HANIM_PHA_WITH_X3D)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/pha_main.cpp)
    add_executable(pha pha_main.cpp)
    # Whole archive: subcommands (pha/cli_*.cpp) register themselves from static initialisers that
    # nothing references, which a plain static link would drop (pha/cli.h).
    target_link_libraries(pha PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,hanim_pha>")
  endif()
endif()
