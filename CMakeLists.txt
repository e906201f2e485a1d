cmake_minimum_required(VERSION 3.25)
# C is enabled because VTK's config runs find_package(MPI COMPONENTS C) (docs/architecture.md, build facts).
project(Polyp VERSION 0.1.0 DESCRIPTION "Sketch cyclic animations of organic shapes" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(POLYP_WERROR "Treat warnings as errors" OFF)
option(POLYP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POLYP_BUILD_APP "Build the Qt6 + VTK desktop app" ON)
option(POLYP_BUILD_TESTS "Build the tests" ON)
option(POLYP_BUILD_BENCH "Build the benchmarks" ON)
option(POLYP_FUZZ "Build only the libraries and the libFuzzer targets (clang; the fuzz preset)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Paths relative to the checkout, so every clone (CI's included) shares the cache.
  set(POLYP_CCACHE "${CMAKE_COMMAND}" -E env "CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}" CCACHE_NOHASHDIR=1
    "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER ${POLYP_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${POLYP_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(PolypWarnings)

# Eigen and OpenMesh through their CONFIG files: CGAL ships its own Find modules (build facts).
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(OpenMesh CONFIG REQUIRED)
# Compressed glTF in: Draco (through tinygltf) and meshopt.
find_package(draco CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)
# Last: CGAL puts its own Find modules on the module path (build facts).
find_package(CGAL CONFIG REQUIRED)

if(POLYP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(POLYP_FUZZ)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core)
  add_subdirectory(libanim)
  add_subdirectory(libmodel)
  add_subdirectory(plugins)
  add_subdirectory(tests/fuzz)
  return()
endif()

# QtCore for the plugin loader (polyp-cli links QtCore only); the app needs the rest.
find_package(Qt6 6.2 REQUIRED COMPONENTS Core)

add_subdirectory(libanim)
add_subdirectory(libmodel)
add_subdirectory(plugins)
add_subdirectory(app/render)

if(POLYP_BUILD_APP)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets OpenGL Test)
  add_subdirectory(app)
endif()
add_subdirectory(app/cli)

if(POLYP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POLYP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
