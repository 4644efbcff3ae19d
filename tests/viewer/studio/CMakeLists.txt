# The Qt Test suites of pha-studio: each *_test.cpp is a QObject test class run by its own
# program (studio_test_main.h), a ctest test named Studio.<file stem>.
# Imported targets are seen only below the folder that found them (viewer/studio): found again here.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets OpenGL Test)
find_package(VTK 9.1 REQUIRED COMPONENTS GUISupportQt)
file(GLOB STUDIO_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${STUDIO_TESTS})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(studio_${stem} ${src})
  set_target_properties(studio_${stem} PROPERTIES AUTOMOC ON)
  target_link_libraries(studio_${stem} PRIVATE hanim_studio hanim_test_support Qt5::Test nlohmann_json::nlohmann_json)
  if(HANIM_SANITIZE)
    target_sources(studio_${stem} PRIVATE ${CMAKE_SOURCE_DIR}/viewer/leak_check.cpp)
  endif()
  vtk_module_autoinit(TARGETS studio_${stem} MODULES VTK::GUISupportQt ${VTK_LIBRARIES})
  add_test(NAME Studio.${stem} COMMAND studio_${stem})
  # the converter programs the studio runs for X3D and BVH clip files (viewer/x3d_clip_tool.h)
  set(env "HANIM_STRICT_RULES=1")
  if(TARGET x3d2ogre)
    list(APPEND env "HANIM_X3D2OGRE=$<TARGET_FILE:x3d2ogre>")
  endif()
  if(HANIM_SANITIZE)
    # Qt's X11 platform plugin opens the keyboard map with libxkbcommon, which strndup()s a buffer
    # that is not NUL-terminated within its bound: AddressSanitizer's strict_string_checks reports
    # that read inside the system library, so the studio's suites run without that one check (the
    # project's own code is checked with it by every other suite).
    list(APPEND env "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=0")
  endif()
  set_tests_properties(Studio.${stem} PROPERTIES TIMEOUT 300 ENVIRONMENT "${env}")
  foreach(tool pha pha-view pha-studio x3d2ogre)
    if(TARGET ${tool})
      add_dependencies(studio_${stem} ${tool})
    endif()
  endforeach()
endforeach()
