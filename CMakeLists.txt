cmake_minimum_required(VERSION 3.25)
# The one version: --version, the listing's banner, the man page and the package all take it
# from here (tests/install/version_test.py).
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

include(cmake/Warnings.cmake)
include(cmake/Dependencies.cmake)

add_subdirectory(src)
include(cmake/Install.cmake)
if(DYNALIST_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DYNALIST_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
