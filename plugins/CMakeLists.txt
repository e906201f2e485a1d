# The plugin API (plugins/api), the built-in plugins (plugins/builtin, Qt static plugins loaded
# through the same checks as any other) and the example external plugin (plugins/examples).
set(CMAKE_AUTOMOC ON)

# Assimp through pkg-config: Debian's assimpTargets.cmake names draco and minizip targets that
# Debian does not ship.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp>=5.2)

add_library(polyp_builtin_plugins STATIC builtin/gltf_plugin.cpp builtin/mesh_files_plugin.cpp
  builtin/assimp_plugin.cpp)
target_compile_definitions(polyp_builtin_plugins PRIVATE QT_STATICPLUGIN)
target_include_directories(polyp_builtin_plugins PUBLIC api/include)
target_link_libraries(polyp_builtin_plugins PUBLIC polyp::model Qt6::Core PRIVATE PkgConfig::ASSIMP)
polyp_target_warnings(polyp_builtin_plugins)

add_library(polyp_plugin STATIC api/src/registry.cpp api/src/contained_read.cpp)
add_library(polyp::plugin ALIAS polyp_plugin)
target_include_directories(polyp_plugin PUBLIC api/include)
target_link_libraries(polyp_plugin PUBLIC polyp::model Qt6::Core PRIVATE polyp_builtin_plugins)
polyp_target_warnings(polyp_plugin)

if(NOT POLYP_FUZZ)
  add_subdirectory(examples)
endif()
