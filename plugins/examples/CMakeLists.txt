# External example plugins, built as loadable modules into <build>/plugins/examples, the way a
# studio would build its own (docs/plugins.md).
set(POLYP_EXAMPLE_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins/examples" CACHE INTERNAL "")

# polyp_example_plugin(<target> <source>): a module linking libanim and QtCore, with the API
# headers (they name polyp::model's header-only Progress type), into the example folder.
function(polyp_example_plugin target source)
  add_library(${target} MODULE ${source})
  target_link_libraries(${target} PRIVATE polyp::anim Qt6::Core)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/plugins/api/include
    ${CMAKE_SOURCE_DIR}/libmodel/include)
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${POLYP_EXAMPLE_PLUGIN_DIR}"
    PREFIX "" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  polyp_target_warnings(${target})
endfunction()

polyp_example_plugin(polyp_csv_tracks csv_tracks/csv_tracks.cpp)
polyp_example_plugin(polyp_delayed_model delayed_model/delayed_model.cpp)
polyp_example_plugin(polyp_stagger_tool stagger_tool/stagger_tool.cpp)
