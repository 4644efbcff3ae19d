# The documentation as a test: every command the README shows runs as written, and every link of
# the README and docs/ resolves.
hanim_test(docs_tests readme_test.cpp)
foreach(tool x3d2ogre hanim-validate pha pha-view)
  if(TARGET ${tool})
    add_dependencies(docs_tests ${tool})
  endif()
endforeach()
