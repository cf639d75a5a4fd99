cmake_minimum_required(VERSION 3.25)
project(pendular VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries also go into the Python module (a shared object).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(PENDULAR_WERROR "Treat warnings as errors" OFF)
option(PENDULAR_BUILD_TESTS "Build the test suite" ON)
option(PENDULAR_BUILD_BENCH "Build the benchmarks" ON)
option(PENDULAR_BUILD_PYTHON "Build the Python module (pybind11, /usr/bin/python3)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenMP REQUIRED)

include(cmake/warnings.cmake)
# std::sqrt without errno: one instruction instead of a check and a library call after every
# square root, which serialised the contact pass. Nothing reads errno from math functions, and
# nothing traps floating-point exceptions: without -fno-trapping-math GCC keeps the selects of
# the contact kernel as branches unless AVX-512 masks are available (the loop stays scalar).
# Neither flag changes a result.
# No fused multiply-adds in any configuration: a fused a*b+c rounds once instead of twice,
# so results would depend on the instruction set the build targets.
add_compile_options(-fno-math-errno -fno-trapping-math -ffp-contract=off)
# The contact pass is written for SIMD over pairs; -march=native lets it use the machine's
# widest vectors (AVX2 / AVX-512). PENDULAR_MARCH names a target instead (x86-64-v3 for an
# AVX2 binary); PENDULAR_NATIVE=OFF without it builds for the compiler's baseline (portable).
option(PENDULAR_NATIVE "Optimise for the CPU of the building machine (-march=native)" ON)
set(PENDULAR_MARCH "" CACHE STRING "Target instruction set (-march=...), e.g. x86-64-v3")
if(PENDULAR_MARCH)
  add_compile_options(-march=${PENDULAR_MARCH})
elseif(PENDULAR_NATIVE)
  add_compile_options(-march=native)
endif()
if(PENDULAR_MARCH OR PENDULAR_NATIVE)
  # GCC 12 warns about its own AVX-512 intrinsics once Eigen's AVX-512 code is inlined
  # (false positive, GCC bug 105593, fixed in GCC 13).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
# AddressSanitizer + UndefinedBehaviorSanitizer (the "sanitize" preset): any finding stops
# the test that hit it.
option(PENDULAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(PENDULAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # The same GCC 12 false positive as above, reported as -Wuninitialized once the sanitizers
  # instrument the AVX-512 intrinsics.
  if((PENDULAR_MARCH OR PENDULAR_NATIVE) AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND
     CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-uninitialized)
  endif()
endif()

add_subdirectory(src)
add_subdirectory(apps/pendular)
if(PENDULAR_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/install.cmake)
if(PENDULAR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PENDULAR_BUILD_BENCH)
  add_subdirectory(bench)
endif()
