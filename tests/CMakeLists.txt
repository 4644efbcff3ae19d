find_package(GTest REQUIRED)
pkg_check_modules(OGRE REQUIRED IMPORTED_TARGET OGRE)
find_package(PNG REQUIRED)
include(GoogleTest)

# The folder with the shared reference material (corpus, data); tests skip cleanly without it.
add_compile_definitions(
  HANIM_SHARED_DIR="${HANIM_SHARED_DIR}"
  HANIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HANIM_BINARY_DIR="${CMAKE_BINARY_DIR}")

# Test support: temporary folders, running tools, OGRE itself as the judge (ogre-xml.md §7), and
# PNG pictures.
add_library(hanim_test_support STATIC
  support/growth.cpp
  support/ogre_oracle.cpp
  support/png_image.cpp
  support/test_model.cpp
  support/test_util.cpp)
# libpng (scripts/install-deps.sh: libpng-dev): support/png_image.cpp
# zlib: support/test_util.cpp (gzipZeros)
find_package(ZLIB REQUIRED)
target_link_libraries(hanim_test_support PUBLIC hanim_core PkgConfig::OGRE GTest::gtest PRIVATE PNG::PNG ZLIB::ZLIB)
# OGRE's headers are not -Wextra clean.
target_compile_options(hanim_test_support PRIVATE -Wno-deprecated-copy -Wno-unused-parameter)

# One test program per library folder, named after it; sources mirror the library tree.
function(hanim_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hanim_test_support GTest::gtest_main)
  # HANIM_STRICT_RULES: any diagnostic id outside core's catalogue aborts (core/rules.h).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT HANIM_STRICT_RULES=1)
endfunction()

file(GLOB CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
hanim_test(core_tests ${CORE_TESTS})

foreach(dir converters pha viewer samples fuzz golden docs)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

# Every C++ file is clang-format clean (scripts/check-format.sh).
find_program(HANIM_CLANG_FORMAT clang-format)
if(HANIM_CLANG_FORMAT)
  add_test(NAME CodeFormat.EveryFileIsClangFormatClean COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-format.sh)
endif()
