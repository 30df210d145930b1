cmake_minimum_required(VERSION 3.25)
project(wvbi VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WVBI_WERROR "Treat compiler warnings as errors (CI builds)" OFF)
option(WVBI_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(WVBI_BUILD_TESTS "Build the Boost.Test suites" ON)
option(WVBI_BUILD_BENCH "Build the benchmarks under bench/" ON)
option(WVBI_NATIVE_ARCH "Optimise for this machine's CPU (-march=native): ~20 % faster modal solves; \
turn OFF for binaries that must run on older CPUs (e.g. Slurm nodes unlike the build host)" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
if(WVBI_NATIVE_ARCH)
  # For every target of the project alike: Eigen's data layout depends on the vector ISA, so
  # objects built with and without it must never be mixed. The sanitizer presets turn it off:
  # GCC 12's AVX-512 intrinsics trip its own -Wuninitialized at -O1 (GCC bug 105593).
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native WVBI_COMPILER_HAS_MARCH_NATIVE)
  if(WVBI_COMPILER_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()
include(WvbiWarnings)
include(WvbiFuzz)
include(WvbiDependencies)
include(WvbiVersion)

add_subdirectory(meshio)
add_subdirectory(modal)
add_subdirectory(wvbi)
add_subdirectory(workflows)

if(WVBI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WVBI_BUILD_BENCH)
  add_subdirectory(bench)
endif()
