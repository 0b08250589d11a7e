include(GoogleTest)

# One test executable per folder of tests/, linked against the module it tests.
# Tests find the repository's data through DYNALIST_SOURCE_DIR.
function(dynalist_test_dir dir)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT _srcs)
    return()
  endif()
  add_executable(test_${dir} ${_srcs})
  target_link_libraries(test_${dir} PRIVATE ${ARGN} GTest::gtest_main dynalist_warnings)
  target_compile_definitions(test_${dir} PRIVATE
    DYNALIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DYNALIST_BINARY="$<TARGET_FILE:dynalist>"
    DYNALIST_STATIC_EXE=$<BOOL:${DYNALIST_STATIC_EXE}>)
  gtest_discover_tests(test_${dir} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

dynalist_test_dir(io dynalist_io)
dynalist_test_dir(diag dynalist_diag)
dynalist_test_dir(card dynalist_card)
dynalist_test_dir(namelist dynalist_namelist)
dynalist_test_dir(deck dynalist_deck)
dynalist_test_dir(numeric dynalist_numeric nlohmann_json::nlohmann_json)
dynalist_test_dir(tape dynalist_tape)
dynalist_test_dir(listing dynalist_listing nlohmann_json::nlohmann_json)
dynalist_test_dir(json dynalist_json)
dynalist_test_dir(hunt dynalist_hunt)
dynalist_test_dir(cli dynalist_cli)
dynalist_test_dir(faults dynalist_cli nlohmann_json::nlohmann_json)

if(DYNALIST_BENCHMARKS AND benchmark_FOUND)
  add_subdirectory(bench)
endif()
