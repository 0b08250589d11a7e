# Every dependency is a Debian package found here; tools/setup installs them.
find_package(Boost 1.74 REQUIRED)            # Spirit X3 is header-only
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
set(BLA_VENDOR OpenBLAS)
find_package(LAPACK QUIET)
if(NOT LAPACK_FOUND)
  unset(BLA_VENDOR)
  find_package(LAPACK REQUIRED)
endif()

# dynalist_lapack: LAPACK for every target, and for the `dynalist` executable, when it is
# linked statically (DYNALIST_STATIC_EXE, the target property DYNALIST_STATIC_LINK), the
# archive of the same OpenBLAS with the Fortran runtime it needs. Why static: a dynamically
# linked `dynalist` keeps about 5 MB more resident than a static one (the shared libraries'
# symbol tables and relocated data, the loader, whole blocks of library text around what it
# calls), half of a 20-car train's peak (docs/performance.md section 5). The 1-car train peaks
# at 4.8 MB statically linked and at 10.0 MB dynamically, with the same listing.
add_library(dynalist_lapack INTERFACE)
if(DYNALIST_STATIC_EXE)
  list(GET LAPACK_LIBRARIES 0 _lapack_first)
  get_filename_component(_lapack_real "${_lapack_first}" REALPATH)
  get_filename_component(_lapack_dir "${_lapack_real}" DIRECTORY)
  find_library(DYNALIST_OPENBLAS_ARCHIVE NAMES libopenblas.a
               HINTS "${_lapack_dir}" PATH_SUFFIXES openblas-pthread NO_DEFAULT_PATH)
  find_library(DYNALIST_OPENBLAS_ARCHIVE NAMES libopenblas.a PATH_SUFFIXES openblas-pthread)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libgfortran.a
                  OUTPUT_VARIABLE _gfortran_archive OUTPUT_STRIP_TRAILING_WHITESPACE)
  # Only the archive of the very OpenBLAS the tests link: another LAPACK found above would
  # give the executable other digits than the suite checks.
  if(NOT BLA_VENDOR STREQUAL "OpenBLAS" OR NOT DYNALIST_OPENBLAS_ARCHIVE
     OR NOT IS_ABSOLUTE "${_gfortran_archive}")
    message(FATAL_ERROR
      "DYNALIST_STATIC_EXE needs OpenBLAS as LAPACK and its static archive (libopenblas.a, "
      "Debian package libopenblas-pthread-dev) and libgfortran.a (libgfortran-12-dev); "
      "tools/setup installs both. Configure with -DDYNALIST_STATIC_EXE=OFF for a dynamically "
      "linked dynalist.")
  endif()
  set(_static "$<BOOL:$<TARGET_PROPERTY:DYNALIST_STATIC_LINK>>")
  target_link_libraries(dynalist_lapack INTERFACE
    "$<$<NOT:${_static}>:LAPACK::LAPACK>"
    "$<${_static}:${DYNALIST_OPENBLAS_ARCHIVE};${_gfortran_archive};quadmath;m>")
else()
  target_link_libraries(dynalist_lapack INTERFACE LAPACK::LAPACK)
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
