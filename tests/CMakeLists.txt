find_package(GTest REQUIRED)
include(GoogleTest)

# Test data shipped with the project.
set(POLYP_TEST_DATA "${CMAKE_SOURCE_DIR}/data")

# polyp_add_gtest(<name> LABEL <label> SOURCES ... LIBS ...)
function(polyp_add_gtest name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    POLYP_TEST_DATA="${POLYP_TEST_DATA}"
    POLYP_CLI="$<TARGET_FILE:polyp-cli>"
    POLYP_NODE_MODULES="${CMAKE_SOURCE_DIR}/build/npm/node_modules"
    POLYP_VALIDATE_GLTF="${CMAKE_SOURCE_DIR}/tests/tools/validate_gltf.js"
    POLYP_THREE_POSE="${CMAKE_SOURCE_DIR}/tests/tools/three_pose.mjs"
    POLYP_BLENDER_BONES="${CMAKE_SOURCE_DIR}/tests/tools/blender_bones.py"
    POLYP_EXAMPLE_PLUGINS="${POLYP_EXAMPLE_PLUGIN_DIR}"
    POLYP_WRONG_API_PLUGINS="${CMAKE_BINARY_DIR}/tests/plugins/wrong_api")
  polyp_target_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

polyp_add_gtest(libanim_tests LABEL unit
  SOURCES libanim/bend_test.cpp libanim/trajectory_test.cpp libanim/evaluate_test.cpp libanim/skin_test.cpp
    libanim/secondary_test.cpp libanim/mass_spring_test.cpp libanim/cycles_test.cpp
    libanim/sync_test.cpp libanim/edit_test.cpp libanim/loop_test.cpp
    libanim/group_test.cpp libanim/groups_test.cpp libanim/wave_test.cpp
    libanim/travel_test.cpp libanim/joint_motion_test.cpp libanim/liveliness_test.cpp libanim/collision_test.cpp
  LIBS polyp::model nlohmann_json::nlohmann_json)
polyp_add_gtest(libmodel_tests LABEL io
  SOURCES libmodel/anemone_test.cpp libmodel/project_file_test.cpp libmodel/stroke_file_test.cpp
    libmodel/mesh_repair_test.cpp libmodel/rig_test.cpp libmodel/implicit_test.cpp
    libmodel/paint_test.cpp libmodel/rig_edit_test.cpp libmodel/gltf_test.cpp libmodel/foreign_rig_test.cpp libmodel/stroke_rig_test.cpp
    libmodel/inner_part_test.cpp libmodel/stretch_test.cpp libmodel/swimmers_test.cpp
    libmodel/level_of_detail_test.cpp libmodel/prototype_test.cpp libmodel/motion_layers_test.cpp
    libmodel/project_layers_test.cpp libmodel/attachment_test.cpp libmodel/replay_fidelity_test.cpp
  LIBS polyp::model nlohmann_json::nlohmann_json)
polyp_add_gtest(cli_tests LABEL io
  SOURCES cli/cli_test.cpp cli/cli_group_test.cpp cli/cli_model_test.cpp cli/cli_export_test.cpp cli/cli_plugin_test.cpp
    cli/cli_assimp_test.cpp cli/cli_repaint_test.cpp cli/cli_prototype_test.cpp cli/cli_examples_test.cpp
    cli/cli_motion_kinds_test.cpp cli/cli_motion_layers_test.cpp
  LIBS polyp::model nlohmann_json::nlohmann_json)
add_dependencies(cli_tests polyp-cli polyp_csv_tracks polyp_delayed_model polyp_wrong_api)
polyp_add_gtest(plugin_tests LABEL io
  SOURCES plugins/contained_read_test.cpp
  LIBS polyp::plugin)

# A plugin built for another plugin API version, which the loader must refuse.
set(CMAKE_AUTOMOC ON)
add_library(polyp_wrong_api MODULE plugins/wrong_api/wrong_api.cpp)
target_link_libraries(polyp_wrong_api PRIVATE Qt6::Core)
set_target_properties(polyp_wrong_api PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests/plugins/wrong_api")

if(POLYP_BUILD_APP)
  add_subdirectory(app)
endif()
