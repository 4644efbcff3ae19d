# Build integration of the samples (included by samples/CMakeLists.txt).
#
# With the converter present, `all` regenerates the sample X3D files with hanim-sample-gen into
# ${CMAKE_BINARY_DIR}/samples/generated (so the build follows the generator; tests check that the
# committed files equal that output), converts the humanoids to OGRE XML in
# ${CMAKE_BINARY_DIR}/samples/humanoids and the clip files (--clips-only) to
# ${CMAKE_BINARY_DIR}/samples/programs/<dir>/<File>.skeleton.xml, and copies the PHA programs and
# their configuration next to them, so ${CMAKE_BINARY_DIR}/samples/programs is a complete PHA
# root (pha-spec R4.4) for the viewer and `pha bake`. No-op until x3d2ogre exists.
if(NOT TARGET x3d2ogre OR NOT TARGET hanim-sample-gen)
  return()
endif()

set(HANIM_SAMPLES_OUT ${CMAKE_BINARY_DIR}/samples)
set(HANIM_SAMPLES_GEN ${HANIM_SAMPLES_OUT}/generated)
set(HANIM_SAMPLES_STAMP ${HANIM_SAMPLES_GEN}/hanim-sample-gen.stamp)

add_custom_command(
  OUTPUT ${HANIM_SAMPLES_STAMP}
  COMMAND hanim-sample-gen ${HANIM_SAMPLES_GEN}
  COMMAND ${CMAKE_COMMAND} -E touch ${HANIM_SAMPLES_STAMP}
  DEPENDS hanim-sample-gen
  COMMENT "hanim-sample-gen: regenerating the sample X3D files"
  VERBATIM)

set(HANIM_SAMPLES_OUTPUTS)

# The humanoids: mesh, skeleton and material.
file(GLOB HANIM_SAMPLE_HUMANOIDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/humanoids/*.x3d)
foreach(src ${HANIM_SAMPLE_HUMANOIDS})
  get_filename_component(name ${src} NAME_WE)
  set(out ${HANIM_SAMPLES_OUT}/humanoids)
  add_custom_command(
    OUTPUT ${out}/${name}.mesh.xml ${out}/${name}.skeleton.xml ${out}/${name}.material
    COMMAND x3d2ogre ${HANIM_SAMPLES_GEN}/humanoids/${name}.x3d -o ${out} --force
    DEPENDS ${HANIM_SAMPLES_STAMP} x3d2ogre
    COMMENT "x3d2ogre humanoids/${name}.x3d"
    VERBATIM)
  list(APPEND HANIM_SAMPLES_OUTPUTS ${out}/${name}.mesh.xml)
endforeach()

# The clip library: one OGRE skeleton with its animations per clip file.
file(GLOB_RECURSE HANIM_SAMPLE_CLIPS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/programs
     ${CMAKE_CURRENT_SOURCE_DIR}/programs/*.x3d)
foreach(rel ${HANIM_SAMPLE_CLIPS})
  get_filename_component(dir ${rel} DIRECTORY)
  get_filename_component(name ${rel} NAME_WE)
  set(out ${HANIM_SAMPLES_OUT}/programs/${dir})
  add_custom_command(
    OUTPUT ${out}/${name}.skeleton.xml
    COMMAND x3d2ogre --clips-only ${HANIM_SAMPLES_GEN}/programs/${rel} -o ${out} --force
    DEPENDS ${HANIM_SAMPLES_STAMP} x3d2ogre
    COMMENT "x3d2ogre --clips-only programs/${rel}"
    VERBATIM)
  list(APPEND HANIM_SAMPLES_OUTPUTS ${out}/${name}.skeleton.xml)
endforeach()

# PHA programs, pha.config.xml and resources.cfg, copied into the build tree's PHA root.
file(GLOB_RECURSE HANIM_SAMPLE_PROGRAMS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/programs
     ${CMAKE_CURRENT_SOURCE_DIR}/programs/*.pha ${CMAKE_CURRENT_SOURCE_DIR}/programs/*.xml
     ${CMAKE_CURRENT_SOURCE_DIR}/programs/*.cfg)
foreach(rel ${HANIM_SAMPLE_PROGRAMS})
  if(rel MATCHES "\\.skeleton\\.xml$")
    continue()  # clip skeletons in the build tree come from the X3D files above
  endif()
  set(out ${HANIM_SAMPLES_OUT}/programs/${rel})
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/programs/${rel} ${out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/programs/${rel}
    VERBATIM)
  list(APPEND HANIM_SAMPLES_OUTPUTS ${out})
endforeach()

add_custom_target(hanim_samples_ogre ALL DEPENDS ${HANIM_SAMPLES_OUTPUTS})
