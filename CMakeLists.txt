cmake_minimum_required(VERSION 3.20)
# C is needed too: VTK's MPI dependency asks FindMPI for the C component (viewers.md §1).
project(hanim_pha VERSION 0.1.0 DESCRIPTION "X3D H-Anim to OGRE converters and PHA animation player" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release, Debug, RelWithDebInfo)" FORCE)
endif()

option(HANIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HANIM_BUILD_VIEWER "Build the VTK viewer pha-view" ON)
option(HANIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(HANIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(HANIM_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
# The sanitizers of a fuzz build: ASan + UBSan for the CI runs and findings; "undefined" alone
# runs several times faster, for long campaigns (docs/reliability.md).
set(HANIM_FUZZ_SANITIZERS "address,undefined" CACHE STRING "sanitizers of the fuzz build")

add_compile_options(-Wall -Wextra)
if(HANIM_FUZZ)
  # coverage instrumentation for every library; the fuzz targets link libFuzzer's main
  add_compile_options(-fsanitize=fuzzer-no-link,${HANIM_FUZZ_SANITIZERS} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${HANIM_FUZZ_SANITIZERS})
endif()
if(HANIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(LibXml2 REQUIRED)
find_package(LibXslt REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(Threads REQUIRED)

# Everything includes headers by folder: #include "core/skeleton.h".
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

# Where the installed/in-tree stylesheets live (the converter's default --xslt-dir).
set(HANIM_XSLT_DIR "${CMAKE_CURRENT_SOURCE_DIR}/xslt")
set(HANIM_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "The shared reference folder (docs, data, corpus)")

foreach(dir core converters xslt pha samples viewer)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

if(HANIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HANIM_BUILD_BENCH AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()
