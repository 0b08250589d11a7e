# Google Benchmark targets: built by tools/setup, never run by tools/test.
# Run them with tools/bench (see docs/performance.md).
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_src ${_benches})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE dynalist_cli dynalist_test_support benchmark::benchmark
                                         dynalist_warnings)
  target_compile_definitions(${_name} PRIVATE DYNALIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
