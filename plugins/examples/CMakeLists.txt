# External example plugins, built as loadable modules into <build>/plugins/examples, the way a
# studio would build its own (docs/plugins.md).
set(POLYP_EXAMPLE_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins/examples" CACHE INTERNAL "")

add_library(polyp_csv_tracks MODULE csv_tracks/csv_tracks.cpp)
target_link_libraries(polyp_csv_tracks PRIVATE polyp::anim Qt6::Core)
# The API headers only (they name polyp::model's header-only Progress type).
target_include_directories(polyp_csv_tracks PRIVATE ${CMAKE_SOURCE_DIR}/plugins/api/include
  ${CMAKE_SOURCE_DIR}/libmodel/include)
set_target_properties(polyp_csv_tracks PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${POLYP_EXAMPLE_PLUGIN_DIR}"
  PREFIX "" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
polyp_target_warnings(polyp_csv_tracks)
