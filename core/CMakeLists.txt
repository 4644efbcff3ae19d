add_library(hanim_core STATIC
  atomic_file.cpp
  cli_options.cpp
  clip.cpp
  diagnostics.cpp
  diagnostics_json.cpp
  edit_distance.cpp
  gltf_writer.cpp
  hanim_tables.cpp
  material.cpp
  material_library.cpp
  mesh.cpp
  model_input.cpp
  ogre_xml_keys.cpp
  ogre_xml_reader.cpp
  ogre_xml_writer.cpp
  output_policy.cpp
  process_temp_dir.cpp
  quaternion.cpp
  rules.cpp
  skeleton.cpp
  tool_process.cpp
  transform.cpp
  x3d_mannequin.cpp
  x3d_writer.cpp
  xml_document.cpp
)
target_link_libraries(hanim_core PUBLIC glm::glm LibXml2::LibXml2 nlohmann_json::nlohmann_json)
# glTF export (gltf_writer.cpp); tinygltf's header is used by no public core header.
target_link_libraries(hanim_core PRIVATE TinyGLTF::TinyGLTF)
set_target_properties(hanim_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# One version for every tool of the suite (core/output_policy.h: versionLine).
set_source_files_properties(output_policy.cpp PROPERTIES COMPILE_DEFINITIONS HANIM_VERSION="${PROJECT_VERSION}")
