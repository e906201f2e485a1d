# polyp: the Qt6 Widgets app. VTK renders in the view's own offscreen Qt6 GL context, by hand (not a
# QOpenGLWidget, whose window Qt composes through GL each frame): Debian's VTK Qt module
# is built against Qt5 and must never be linked here (docs/architecture.md, build facts).
find_package(MPI COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel RenderingCore RenderingOpenGL2 InteractionStyle RenderingFreeType)

set(CMAKE_AUTOMOC ON)
add_library(polyp_app_lib STATIC
  autosave.cpp
  commands.cpp
  document.cpp
  file_actions.cpp
  frame_benchmark.cpp
  group_tools.cpp
  groups_panel.cpp
  main_window.cpp
  modes.cpp
  timeline.cpp
  motion_panel.cpp
  outliner.cpp
  preferences.cpp
  properties_panel.cpp
  quick_tour.cpp
  rig_job.cpp
  rig_menu.cpp
  secondary_panel.cpp
  selection.cpp
  viewport.cpp
  viewport_input.cpp
  window_files.cpp
  window_model.cpp
  window_motions.cpp
  window_menus.cpp
)
target_include_directories(polyp_app_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polyp_app_lib PUBLIC polyp::model polyp::plugin polyp_render Qt6::Widgets Qt6::OpenGL ${VTK_LIBRARIES})
target_compile_definitions(polyp_app_lib PUBLIC POLYP_VERSION="${PROJECT_VERSION}")
polyp_target_warnings(polyp_app_lib)
vtk_module_autoinit(TARGETS polyp_app_lib MODULES ${VTK_LIBRARIES})

add_executable(polyp main.cpp)
target_link_libraries(polyp PRIVATE polyp_app_lib)
polyp_target_warnings(polyp)
