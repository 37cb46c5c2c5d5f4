cmake_minimum_required(VERSION 3.25)
project(shaker VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the physics runs are long and the benchmarks must measure optimised code.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHAKER_SANITIZE "Build with -fsanitize=address,undefined,float-cast-overflow" OFF)
option(SHAKER_FUZZ "Build the libFuzzer target of the spec path (clang; scripts/fuzz.sh)" OFF)
option(SHAKER_NATIVE_ARCH "Tune for the build machine (-march=native, with -ffp-contract=off: same numbers as a portable build)" ON)
option(SHAKER_OPENMP "Enable the OpenMP path of the native backend" ON)

# No -ffast-math anywhere: it removes the NaN/Inf checks the stability guard relies on.
add_compile_options(-Wall -Wextra)
# GCC 12 reports false -Warray-bounds positives inside libstdc++'s _Rb_tree for nlohmann::json
# initializer lists (GCC bug 107138 family) and false -Wrestrict for string concatenation (bug 105329); real out-of-bounds accesses are caught by the ASan CI pass.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-array-bounds -Wno-restrict)
endif()
if(SHAKER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()
if(SHAKER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SHAKER_FUZZ needs clang (CXX=clang++): libFuzzer is clang's")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()
# GCC 12 takes a Zen 4 for a Zen 3 and vectorises indexed loads (the native pair pass) as
# vgatherdpd, which on Zen 4 takes about twice as long as the same eight loads one by one
# (docs/performance.md): on an AMD build machine, loads instead of gathers. Changes no value.
set(SHAKER_NO_GATHER OFF)
if(SHAKER_NATIVE_ARCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND EXISTS /proc/cpuinfo)
  file(STRINGS /proc/cpuinfo _vendor LIMIT_COUNT 1 REGEX "^vendor_id")
  if(_vendor MATCHES "AuthenticAMD")
    set(SHAKER_NO_GATHER ON)
  endif()
endif()
if(SHAKER_NATIVE_ARCH)
  add_compile_options(-march=native -ffp-contract=off)
  if(SHAKER_NO_GATHER)
    add_compile_options(-mtune-ctrl=^use_gather)
  endif()
endif()
# sqrt of a negative number need not set errno: lets the compiler vectorise std::sqrt (the native
# pair pass). Changes no value: not one of -ffast-math's value-changing flags.
add_compile_options(-fno-math-errno)
# `#pragma omp simd` only (no OpenMP runtime): the native pair pass's per-contact loop, whose
# gathers the cost model would otherwise refuse. Also when SHAKER_OPENMP is off.
add_compile_options(-fopenmp-simd)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(box2d 2.4 REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED)
if(SHAKER_OPENMP)
  find_package(OpenMP REQUIRED)
endif()

# Build provenance recorded in every result.json: `git describe` at each build (see
# cmake/git_describe.cmake), and the compiler and flags.
set(SHAKER_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(shaker_git_describe
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${SHAKER_GENERATED_DIR}/shaker_git_describe.h
          -P ${CMAKE_SOURCE_DIR}/cmake/git_describe.cmake
  BYPRODUCTS ${SHAKER_GENERATED_DIR}/shaker_git_describe.h
  COMMENT "git describe")
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(SHAKER_BUILD_FLAGS "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}}")
if(SHAKER_SANITIZE)
  string(APPEND SHAKER_BUILD_FLAGS " -fsanitize=address,undefined,float-cast-overflow")
endif()
if(SHAKER_NATIVE_ARCH)
  string(APPEND SHAKER_BUILD_FLAGS " -march=native -ffp-contract=off")
  if(SHAKER_NO_GATHER)
    string(APPEND SHAKER_BUILD_FLAGS " -mtune-ctrl=^use_gather")
  endif()
endif()
string(APPEND SHAKER_BUILD_FLAGS " -fno-math-errno -fopenmp-simd")

add_subdirectory(src)
add_subdirectory(native_backend)
add_subdirectory(box2d_backend)
add_subdirectory(src/backends)
add_subdirectory(src/study)
add_subdirectory(src/report)
add_subdirectory(src/app)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(SHAKER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
