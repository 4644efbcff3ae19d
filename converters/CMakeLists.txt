# X3D reading and normalising, X3D -> OGRE, the H-Anim validator, glTF export of a model.
# Every .cpp here except the *_main.cpp programs belongs to the library.
file(GLOB HANIM_CONVERTERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER HANIM_CONVERTERS_SOURCES EXCLUDE REGEX "_main\\.cpp$")
if(NOT HANIM_CONVERTERS_SOURCES)
  return()
endif()
add_library(hanim_converters STATIC ${HANIM_CONVERTERS_SOURCES})
target_link_libraries(hanim_converters PUBLIC hanim_core LibXslt::LibXslt LibXslt::LibExslt TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(hanim_converters PUBLIC HANIM_DEFAULT_XSLT_DIR="${HANIM_XSLT_DIR}")

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/x3d2ogre_main.cpp)
  add_executable(x3d2ogre x3d2ogre_main.cpp)
  target_link_libraries(x3d2ogre PRIVATE hanim_converters)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/hanim_validate_main.cpp)
  add_executable(hanim-validate hanim_validate_main.cpp)
  target_link_libraries(hanim-validate PRIVATE hanim_converters)
endif()
