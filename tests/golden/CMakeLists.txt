# Golden digests of the tools' outputs on the corpus and the samples (golden_test.cpp).
hanim_test(golden_tests golden_test.cpp)
add_dependencies(golden_tests x3d2ogre pha)
