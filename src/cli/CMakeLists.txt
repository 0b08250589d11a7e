dynalist_module(cli dynalist_tape dynalist_listing dynalist_json dynalist_hunt dynalist_archive
                CLI11::CLI11)
add_executable(dynalist main/main.cpp)
target_link_libraries(dynalist PRIVATE dynalist_cli dynalist_warnings)
set_target_properties(dynalist PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(dynalist_cli PRIVATE DYNALIST_VERSION_STRING="${PROJECT_VERSION}")
