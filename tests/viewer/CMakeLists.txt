file(GLOB VIEWER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(VIEWER_TESTS AND TARGET hanim_viewer)
  hanim_test(viewer_tests ${VIEWER_TESTS})
  target_link_libraries(viewer_tests PRIVATE hanim_viewer)
  if(HANIM_SANITIZE)
    target_sources(viewer_tests PRIVATE ${CMAKE_SOURCE_DIR}/viewer/leak_check.cpp)
  endif()
  vtk_module_autoinit(TARGETS viewer_tests MODULES ${VTK_LIBRARIES})
  if(TARGET pha-view)
    add_dependencies(viewer_tests pha-view)
  endif()
  # hud_layout_test reads the linker's timeline through `pha timeline --json`.
  if(TARGET pha)
    add_dependencies(viewer_tests pha)
  endif()
endif()
# The corpus test converts a real humanoid with the converter of this build; the .bvh clip tests
# run this build's bvh2hanim.
if(TARGET viewer_tests AND TARGET x3d2ogre)
  add_dependencies(viewer_tests x3d2ogre)
endif()
if(TARGET viewer_tests AND TARGET bvh2hanim)
  add_dependencies(viewer_tests bvh2hanim)
endif()

# pha-studio: one Qt Test suite per file (tests/viewer/studio/*_test.cpp, each with its own main:
# studio_test_main.h), driving the real widgets under an X display (Xvfb, started by the suite
# when DISPLAY is not set).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studio/CMakeLists.txt AND TARGET hanim_studio)
  add_subdirectory(studio)
endif()
