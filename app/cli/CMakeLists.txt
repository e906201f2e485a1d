add_executable(polyp-cli main.cpp args.cpp commands.cpp export.cpp modeling.cpp render.cpp settings.cpp)
target_link_libraries(polyp-cli PRIVATE polyp::model polyp::plugin polyp_render nlohmann_json::nlohmann_json)
polyp_target_warnings(polyp-cli)
