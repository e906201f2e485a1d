# polyp_render: the scene's VTK actors and offscreen frames, without Qt (the app's viewport and
# polyp-cli render share them).
find_package(MPI COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel RenderingCore RenderingOpenGL2 InteractionStyle RenderingFreeType IOImage)
add_library(polyp_render STATIC aids.cpp creature_actor.cpp scene_actors.cpp scene_style.cpp offscreen.cpp steady_index_mapper.cpp)
target_include_directories(polyp_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polyp_render PUBLIC polyp::model ${VTK_LIBRARIES})
polyp_target_warnings(polyp_render)
vtk_module_autoinit(TARGETS polyp_render MODULES ${VTK_LIBRARIES})
