# GUI tests: the real widgets under Xvfb (`xvfb-run -a ctest -L gui`).
foreach(name main_window group_tools rig_job render file_actions workflow desktop frame_speed paint_edit examples
    motion_layers unsaved_work)
  add_executable(${name}_tests ${name}_test.cpp)
  target_link_libraries(${name}_tests PRIVATE polyp_app_lib Qt6::Test nlohmann_json::nlohmann_json)
  set_target_properties(${name}_tests PROPERTIES AUTOMOC ON)
  target_compile_definitions(${name}_tests PRIVATE POLYP_TEST_DATA="${POLYP_TEST_DATA}"
    POLYP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" POLYP_CLI="$<TARGET_FILE:polyp-cli>"
    POLYP_EXAMPLE_PLUGINS="${POLYP_EXAMPLE_PLUGIN_DIR}"
    POLYP_NODE_MODULES="${CMAKE_SOURCE_DIR}/build/npm/node_modules"
    POLYP_VALIDATE_GLTF="${CMAKE_SOURCE_DIR}/tests/tools/validate_gltf.js")
  polyp_target_warnings(${name}_tests)
  add_test(NAME ${name}_tests COMMAND ${name}_tests -o ${CMAKE_CURRENT_BINARY_DIR}/${name}_tests.txt,txt -o -,txt)
  set_tests_properties(${name}_tests PROPERTIES LABELS gui TIMEOUT 180
    ENVIRONMENT "POLYP_ARTIFACTS=${CMAKE_BINARY_DIR}/artifacts")
endforeach()
add_dependencies(render_tests polyp-cli)
add_dependencies(examples_tests examples)
add_dependencies(group_tools_tests polyp_csv_tracks polyp_delayed_model polyp_stagger_tool)
add_dependencies(motion_layers_tests polyp_stagger_tool)
# The real-input test moves the pointer of the one Xvfb that all the tests share (xvfb-run wraps
# ctest): no other test may show a window meanwhile, or that window takes the events.
set_tests_properties(workflow_tests PROPERTIES RUN_SERIAL TRUE)
