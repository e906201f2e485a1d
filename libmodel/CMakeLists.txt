# libmodel: procedural creatures, project and stroke files, mesh import and repair, rigging.
# Never includes Qt (docs/architecture.md).
# VTK's non-rendering filters only (flying edges); its config needs MPI's C part first (build facts).
find_package(MPI COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore)

# Five rooms, each using only those before it (docs/architecture.md): core (meshes, progress,
# atomic files, JSON reading), shape (painting, implicit surfaces, tubes, repair, level of detail),
# then rig (skeletons, bone heat, rigs and their edits) and io (glTF, project, stroke, region and
# mesh files), then scenes (the demo creatures, the prototype's scenes and its logs).
add_library(polyp_model STATIC
  src/core/atomic_file.cpp
  src/core/base64.cpp
  src/core/mesh.cpp
  src/shape/implicit.cpp
  src/shape/level_of_detail.cpp
  src/shape/mesh_repair.cpp
  src/shape/outline_skeleton.cpp
  src/shape/paint.cpp
  src/shape/tube.cpp
  src/rig/bone_heat.cpp
  src/rig/repaint.cpp
  src/rig/rig.cpp
  src/rig/rig_pieces.cpp
  src/rig/rig_edit.cpp
  src/rig/rig_graph.cpp
  src/rig/skeleton.cpp
  src/rig/stroke_rig.cpp
  src/io/frames.cpp
  src/io/gltf_export.cpp
  src/io/gltf_import.cpp
  src/io/gltf_look.cpp
  src/io/gltf_read.cpp
  src/io/mesh_io.cpp
  src/io/project_file.cpp
  src/io/project_layers.cpp
  src/io/project_part.cpp
  src/io/regions_file.cpp
  src/io/stroke_file.cpp
  src/io/tinygltf_impl.cpp
  src/io/gltf_compressed.cpp
  src/scenes/anemone.cpp
  src/scenes/coral.cpp
  src/scenes/demo_motion.cpp
  src/scenes/prototype_scene.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/prototype_scenes_data.cpp
  src/scenes/stroke_log.cpp
  src/scenes/swimmers.cpp
)
add_library(polyp::model ALIAS polyp_model)
# The prototype's scene layout (data/prototype/scenes.json) is compiled in, so the demos need no files.
set(POLYP_PROTOTYPE_SCENES_FILE ${PROJECT_SOURCE_DIR}/data/prototype/scenes.json)
file(READ ${POLYP_PROTOTYPE_SCENES_FILE} POLYP_PROTOTYPE_SCENES)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${POLYP_PROTOTYPE_SCENES_FILE})
configure_file(src/scenes/prototype_scenes_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/prototype_scenes_data.cpp @ONLY)
target_include_directories(polyp_model PUBLIC include PRIVATE src)
target_link_libraries(polyp_model PUBLIC polyp::anim
  PRIVATE nlohmann_json::nlohmann_json OpenMeshCore OpenMeshTools CGAL::CGAL OpenMP::OpenMP_CXX
  draco::draco meshoptimizer::meshoptimizer
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore)
polyp_target_warnings(polyp_model)
# tinygltf's implementation is third-party code: compiled once, without the project's warnings.
set_source_files_properties(src/io/tinygltf_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")
