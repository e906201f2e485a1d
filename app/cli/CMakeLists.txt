add_executable(polyp-cli main.cpp args.cpp collisions.cpp commands.cpp export.cpp modeling.cpp motion_kinds.cpp render.cpp
  settings.cpp)
target_link_libraries(polyp-cli PRIVATE polyp::model polyp::plugin polyp_render nlohmann_json::nlohmann_json)
polyp_target_warnings(polyp-cli)

# The example projects (data/examples: the report's figures), built by their own scripts with this
# polyp-cli into <build>/examples, where File → Open Example finds them.
set(POLYP_EXAMPLES current parent_skinning flowers mass_spring jiggle euglena jellyfish curl)
file(GLOB POLYP_EXAMPLE_STROKES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/examples/strokes/*.json)
set(POLYP_EXAMPLE_OUTPUTS)
foreach(example ${POLYP_EXAMPLES})
  set(script ${PROJECT_SOURCE_DIR}/data/examples/${example}/make.sh)
  set(output ${CMAKE_BINARY_DIR}/examples/${example}.polyp)
  set(preview ${PROJECT_SOURCE_DIR}/data/examples/${example}/preview.png)
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/examples
    COMMAND ${CMAKE_COMMAND} -E env POLYP_CLI=$<TARGET_FILE:polyp-cli> ASAN_OPTIONS=detect_leaks=0
            sh ${script} ${CMAKE_BINARY_DIR}/examples
    COMMAND ${CMAKE_COMMAND} -E copy ${preview} ${CMAKE_BINARY_DIR}/examples/${example}.png
    DEPENDS polyp-cli ${script} ${preview} ${POLYP_EXAMPLE_STROKES}
    COMMENT "Example ${example}"
    VERBATIM)
  list(APPEND POLYP_EXAMPLE_OUTPUTS ${output})
endforeach()
set(index ${PROJECT_SOURCE_DIR}/data/examples/examples.json)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/examples/examples.json
  COMMAND ${CMAKE_COMMAND} -E copy ${index} ${CMAKE_BINARY_DIR}/examples/examples.json
  DEPENDS ${index} ${POLYP_EXAMPLE_OUTPUTS})
add_custom_target(examples ALL DEPENDS ${POLYP_EXAMPLE_OUTPUTS} ${CMAKE_BINARY_DIR}/examples/examples.json)
