# Every dependency is a Debian package found here; tools/setup installs them.
find_package(Boost 1.74 REQUIRED)            # Spirit X3 is header-only
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
set(BLA_VENDOR OpenBLAS)
find_package(LAPACK QUIET)
if(NOT LAPACK_FOUND)
  unset(BLA_VENDOR)
  find_package(LAPACK REQUIRED)
endif()
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
if(DYNALIST_TESTS)
  find_package(GTest REQUIRED)
endif()
if(DYNALIST_BENCHMARKS)
  find_package(benchmark QUIET)
endif()

# dynalist_module(NAME DEPS...): one library per folder of src/, sources globbed
# so that a module's owner adds files without touching the build.
function(dynalist_module name)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(dynalist_${name} STATIC ${_srcs})
  target_include_directories(dynalist_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(dynalist_${name} PUBLIC ${ARGN} PRIVATE dynalist_warnings)
endfunction()
