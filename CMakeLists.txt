cmake_minimum_required(VERSION 3.25)
project(dynalist VERSION 0.1.0 LANGUAGES CXX)

# The 1974 DYNALIST program on a modern machine: card reader, NAMELIST grammar,
# component mode synthesis, CDC listing. See README.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DYNALIST_WERROR "Treat warnings as errors (CI)" OFF)
option(DYNALIST_SANITIZE "Build with ASan + UBSan" OFF)
option(DYNALIST_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(DYNALIST_BENCHMARKS "Build Google Benchmark targets" ON)
option(DYNALIST_TESTS "Build the test suite" ON)
# The sanitizers' runtimes cannot be linked into a static executable.
if(DYNALIST_SANITIZE OR DYNALIST_FUZZ)
  set(_static_default OFF)
else()
  set(_static_default ON)
endif()
option(DYNALIST_STATIC_EXE "Link the dynalist executable statically (libc, libstdc++, OpenBLAS)"
       ${_static_default})
if(DYNALIST_STATIC_EXE AND (DYNALIST_SANITIZE OR DYNALIST_FUZZ))
  message(FATAL_ERROR "DYNALIST_STATIC_EXE cannot be combined with the sanitizer or fuzzing builds")
endif()

include(cmake/Warnings.cmake)
include(cmake/Dependencies.cmake)

add_subdirectory(src)
if(DYNALIST_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DYNALIST_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
