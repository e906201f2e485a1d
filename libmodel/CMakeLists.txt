# libmodel: procedural creatures, project and stroke files, mesh import and repair, rigging.
# Never includes Qt (ARCHITECTURE.md).
# VTK's non-rendering filters only (flying edges); its config needs MPI's C part first (build facts).
find_package(MPI COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore)

add_library(polyp_model STATIC
  src/anemone.cpp
  src/atomic_file.cpp
  src/base64.cpp
  src/bone_heat.cpp
  src/coral.cpp
  src/demo_motion.cpp
  src/swimmers.cpp
  src/frames.cpp
  src/gltf_export.cpp
  src/gltf_import.cpp
  src/gltf_read.cpp
  src/implicit.cpp
  src/level_of_detail.cpp
  src/mesh.cpp
  src/mesh_io.cpp
  src/mesh_repair.cpp
  src/outline_skeleton.cpp
  src/paint.cpp
  src/skeleton.cpp
  src/project_file.cpp
  src/project_part.cpp
  src/project_layers.cpp
  src/prototype_scene.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/prototype_scenes_data.cpp
  src/regions_file.cpp
  src/rig.cpp
  src/stroke_rig.cpp
  src/repaint.cpp
  src/rig_graph.cpp
  src/rig_edit.cpp
  src/stroke_file.cpp
  src/stroke_log.cpp
  src/tinygltf_impl.cpp
  src/tube.cpp
)
add_library(polyp::model ALIAS polyp_model)
# The prototype's scene layout (data/prototype/scenes.json) is compiled in, so the demos need no files.
set(POLYP_PROTOTYPE_SCENES_FILE ${PROJECT_SOURCE_DIR}/data/prototype/scenes.json)
file(READ ${POLYP_PROTOTYPE_SCENES_FILE} POLYP_PROTOTYPE_SCENES)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${POLYP_PROTOTYPE_SCENES_FILE})
configure_file(src/prototype_scenes_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/prototype_scenes_data.cpp @ONLY)
target_include_directories(polyp_model PUBLIC include)
target_link_libraries(polyp_model PUBLIC polyp::anim
  PRIVATE nlohmann_json::nlohmann_json OpenMeshCore OpenMeshTools CGAL::CGAL OpenMP::OpenMP_CXX
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore)
polyp_target_warnings(polyp_model)
# tinygltf's implementation is third-party code: compiled once, without the project's warnings.
set_source_files_properties(src/tinygltf_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")
