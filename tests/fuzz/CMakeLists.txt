# libFuzzer targets (clang only): configure with
#   CXX=clang++ cmake -S . -B build/fuzz -DDYNALIST_FUZZ=ON -DDYNALIST_TESTS=OFF -DDYNALIST_BENCHMARKS=OFF
# tools/fuzz builds them and runs each for a bounded time, seeded from legacy/ and tests/data/.
foreach(_target fuzz_deck fuzz_json fuzz_tape fuzz_archive)
  add_executable(${_target} ${_target}.cpp)
  target_compile_options(${_target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${_target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${_target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
target_link_libraries(fuzz_deck PRIVATE dynalist_deck)
target_link_libraries(fuzz_json PRIVATE dynalist_json)
target_link_libraries(fuzz_tape PRIVATE dynalist_tape)
target_link_libraries(fuzz_archive PRIVATE dynalist_archive)
