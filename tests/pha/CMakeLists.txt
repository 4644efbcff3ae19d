# The tests of pha/ (hanim_pha), pha/cli/ (the `pha` command line, run as a program by
# cli/cli_test.cpp) and pha/schema/ (the PHA schema against the parser); sources mirror the
# library tree.
file(GLOB PHA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/schema/*.cpp)
if(PHA_TESTS AND TARGET hanim_pha)
  hanim_test(pha_tests ${PHA_TESTS})
  # hanim_pha_cli: the in-process `.x3d` clip converter (cli::x3dClipLoader) the sample tests use
  target_link_libraries(pha_tests PRIVATE hanim_pha hanim_pha_cli nlohmann_json::nlohmann_json)
  if(TARGET pha)
    add_dependencies(pha_tests pha)
  endif()
  # the bake tests convert the sample humanoids and validate the baked X3D with this build's tools;
  # the tool-surface test runs every tool
  foreach(tool x3d2ogre hanim-validate bvh2hanim pha-view pha-studio)
    if(TARGET ${tool})
      add_dependencies(pha_tests ${tool})
    endif()
  endforeach()
endif()

# pha/edit (hanim_pha_edit): the editable program of pha-studio, without any GUI.
file(GLOB PHA_EDIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/edit/*_test.cpp)
if(PHA_EDIT_TESTS AND TARGET hanim_pha_edit)
  hanim_test(pha_edit_tests ${PHA_EDIT_TESTS})
  target_link_libraries(pha_edit_tests PRIVATE hanim_pha_edit hanim_pha_cli)
  if(TARGET pha)
    add_dependencies(pha_edit_tests pha)
  endif()
endif()
