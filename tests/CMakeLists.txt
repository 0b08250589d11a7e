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
    DYNALIST_BINARY="$<TARGET_FILE:dynalist>")
  gtest_discover_tests(test_${dir} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# The tests' own reference solutions (the directly coupled system), shared by several folders.
add_library(dynalist_test_support STATIC support/direct.cpp)
target_include_directories(dynalist_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(dynalist_test_support PUBLIC dynalist_numeric PRIVATE dynalist_warnings)

dynalist_test_dir(io dynalist_io)
dynalist_test_dir(diag dynalist_diag)
dynalist_test_dir(card dynalist_card)
dynalist_test_dir(namelist dynalist_namelist)
dynalist_test_dir(deck dynalist_deck)
dynalist_test_dir(numeric dynalist_numeric dynalist_deck dynalist_test_support nlohmann_json::nlohmann_json)
dynalist_test_dir(tape dynalist_tape)
dynalist_test_dir(listing dynalist_listing nlohmann_json::nlohmann_json)
dynalist_test_dir(json dynalist_json)
dynalist_test_dir(hunt dynalist_hunt dynalist_test_support)
dynalist_test_dir(cli dynalist_cli)
dynalist_test_dir(faults dynalist_cli dynalist_test_support nlohmann_json::nlohmann_json)
dynalist_test_dir(archive dynalist_archive nlohmann_json::nlohmann_json)

if(NOT DYNALIST_PYTHON)
  message(FATAL_ERROR "The test suite needs python3 (Debian's /usr/bin/python3 with "
                      "python3-jsonschema): tools/setup installs them")
endif()
add_subdirectory(install)

if(DYNALIST_BENCHMARKS AND benchmark_FOUND)
  add_subdirectory(bench)
endif()
