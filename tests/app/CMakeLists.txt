# GUI tests: the real widgets under Xvfb (`xvfb-run -a ctest -L gui`).
add_executable(app_tests main_window_test.cpp)
target_link_libraries(app_tests PRIVATE polyp_app_lib Qt6::Test)
set_target_properties(app_tests PROPERTIES AUTOMOC ON)
polyp_target_warnings(app_tests)
add_test(NAME app_tests COMMAND app_tests -o ${CMAKE_CURRENT_BINARY_DIR}/app_tests.txt,txt -o -,txt)
set_tests_properties(app_tests PROPERTIES LABELS gui TIMEOUT 120
  ENVIRONMENT "POLYP_ARTIFACTS=${CMAKE_BINARY_DIR}/artifacts")
