add_executable(polyp-bench evaluate_bench.cpp model_bench.cpp frame_bench.cpp)
target_link_libraries(polyp-bench PRIVATE polyp::model polyp_render benchmark::benchmark OpenMP::OpenMP_CXX)
polyp_target_warnings(polyp-bench)
