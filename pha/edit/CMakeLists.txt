# The editable PHA program of pha-studio (hanim_pha_edit): the source text with the place of every
# element and attribute, structural edits that leave every unedited byte as it was, undo and redo,
# and the library of clips and procedures under ROOT. No GUI: the studio's widgets sit on top.
file(GLOB HANIM_PHA_EDIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(HANIM_PHA_EDIT_SOURCES)
  add_library(hanim_pha_edit STATIC ${HANIM_PHA_EDIT_SOURCES})
  target_link_libraries(hanim_pha_edit PUBLIC hanim_pha)
endif()
