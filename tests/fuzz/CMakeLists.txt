# libFuzzer targets (issue 8), built with clang by the `fuzz` preset and run for a bounded time by
# `make fuzz` (part of `make test`). Seeds: tests/fuzz/seeds/<target>/ and the test fixtures.
foreach(name project stroke mesh)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE polyp::model)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()

# The contained read of foreign files (Assimp in a child process), through the plugin library.
add_executable(fuzz_import fuzz_import.cpp)
target_link_libraries(fuzz_import PRIVATE polyp::plugin)
target_link_options(fuzz_import PRIVATE -fsanitize=fuzzer,address,undefined)
