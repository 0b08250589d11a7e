# Every dependency is a Debian package found here; tools/setup installs them.
find_package(Boost 1.74 REQUIRED)            # Spirit X3 is header-only
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# LAPACK and BLAS as Debian links programs: -llapack -lblas, so the executable needs the sonames
# liblapack.so.3 and libblas.so.3, which update-alternatives points at OpenBLAS, the reference
# implementation or another. The suite's listings are OpenBLAS's (tools/setup installs it, the
# alternative of highest priority); src/numeric/gemm.cpp asks it for one thread when it is the
# library loaded.
set(BLA_VENDOR Generic)
find_package(LAPACK REQUIRED)

# dynalist_lapack: the one LAPACK every target links.
add_library(dynalist_lapack INTERFACE)
target_link_libraries(dynalist_lapack INTERFACE LAPACK::LAPACK)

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
  if(_srcs)
    add_library(dynalist_${name} STATIC ${_srcs})
    target_include_directories(dynalist_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(dynalist_${name} PUBLIC ${ARGN} PRIVATE dynalist_warnings)
  else()  # a module of headers only (so far)
    add_library(dynalist_${name} INTERFACE)
    target_include_directories(dynalist_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(dynalist_${name} INTERFACE ${ARGN})
  endif()
endfunction()
