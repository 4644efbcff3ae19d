# The converter libraries' tests, one folder per library (x3d/, x3d2ogre/, validator/, bvh/, bvh2hanim/).
file(GLOB_RECURSE CONVERTERS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
hanim_test(converters_tests ${CONVERTERS_TESTS})
target_link_libraries(converters_tests PRIVATE hanim_x3d2ogre hanim_validator hanim_bvh2hanim)
# the CLI tests run the real programs
add_dependencies(converters_tests x3d2ogre hanim-validate bvh2hanim)
# the gzip tests make their own gzip streams
find_package(ZLIB REQUIRED)
target_link_libraries(converters_tests PRIVATE ZLIB::ZLIB)
