# libmodel: procedural creatures, project and stroke files, mesh import and repair, rigging.
# Never includes Qt (ARCHITECTURE.md).
add_library(polyp_model STATIC
  src/anemone.cpp
  src/atomic_file.cpp
  src/base64.cpp
  src/bone_heat.cpp
  src/coral.cpp
  src/mesh.cpp
  src/mesh_io.cpp
  src/mesh_repair.cpp
  src/skeleton.cpp
  src/project_file.cpp
  src/rig.cpp
  src/stroke_file.cpp
  src/tube.cpp
)
add_library(polyp::model ALIAS polyp_model)
target_include_directories(polyp_model PUBLIC include)
target_link_libraries(polyp_model PUBLIC polyp::anim
  PRIVATE nlohmann_json::nlohmann_json OpenMeshCore CGAL::CGAL OpenMP::OpenMP_CXX)
polyp_target_warnings(polyp_model)
