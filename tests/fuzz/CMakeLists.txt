# libFuzzer targets (clang: -DCMAKE_CXX_COMPILER=clang++ -DHANIM_FUZZ=ON). scripts/fuzz.sh builds
# and runs them; their crash inputs are kept in tests/fuzz-regressions/ and replayed by the
# normal suite (tests/core/fuzz_regressions_test.cpp and friends).
if(NOT HANIM_FUZZ)
  return()
endif()
file(GLOB HANIM_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(src ${HANIM_FUZZ_TARGETS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE hanim_core)
  foreach(lib hanim_converters hanim_pha)
    if(TARGET ${lib})
      target_link_libraries(${name} PRIVATE ${lib})
    endif()
  endforeach()
endforeach()
