add_executable(polyp-bench evaluate_bench.cpp model_bench.cpp)
target_link_libraries(polyp-bench PRIVATE polyp::model benchmark::benchmark OpenMP::OpenMP_CXX)
polyp_target_warnings(polyp-bench)
