# The fuzz harnesses (harness/harness.h) are built in every configuration: the normal suite
# replays every input under tests/fuzz-regressions/<harness>/ and every seed under
# tests/fuzz/seeds/<harness>/ through them (fuzz_replay_tests). With -DHANIM_FUZZ=ON (clang) each
# harness also gets a libFuzzer target <harness>_fuzz; scripts/fuzz.sh builds and runs them.
if(NOT (TARGET hanim_pha AND TARGET hanim_x3d2ogre))
  return()
endif()
file(GLOB HANIM_FUZZ_HARNESS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness/*.cpp)
add_library(hanim_fuzz_harness STATIC ${HANIM_FUZZ_HARNESS})
target_link_libraries(hanim_fuzz_harness PUBLIC hanim_core hanim_x3d2ogre hanim_validator hanim_pha hanim_pha_edit hanim_bvh)

hanim_test(fuzz_replay_tests replay_test.cpp)
target_link_libraries(fuzz_replay_tests PRIVATE hanim_fuzz_harness)

if(NOT HANIM_FUZZ)
  return()
endif()
file(GLOB HANIM_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(src ${HANIM_FUZZ_TARGETS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,${HANIM_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${HANIM_FUZZ_SANITIZERS})
  target_link_libraries(${name} PRIVATE hanim_fuzz_harness)
endforeach()
