cmake_minimum_required(VERSION 3.25)
project(Rotorflow VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Plugins and the core share only what is marked RF_API (Boost.DLL FAQ).
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

set(ROTORFLOW_SANITIZE "" CACHE STRING "Sanitizers, e.g. address,undefined")
option(ROTORFLOW_BUILD_TESTS "Build the tests" ON)
option(ROTORFLOW_BUILD_BENCH "Build the benchmarks" ON)
# libFuzzer targets of the case-file, PLOT3D and C81 readers (fuzz/; clang only).
option(ROTORFLOW_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(ROTORFLOW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ROTORFLOW_FUZZ needs clang (e.g. CXX=clang++-14)")
  endif()
  # Everything instrumented for coverage and checked by ASan/UBSan; the fuzz
  # executables add libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ROTORFLOW_SANITIZE)
  add_compile_options(-fsanitize=${ROTORFLOW_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${ROTORFLOW_SANITIZE})
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(ROTORFLOW_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/rotorflow/plugins)
set(ROTORFLOW_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/rotorflow/plugins)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../..")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem program_options)
find_package(TBB REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
if(ROTORFLOW_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()
if(ROTORFLOW_BUILD_BENCH)
  find_package(benchmark QUIET)
endif()

# Reference data (../shared/data) used by tests and cases; CI lays shared/ beside the clone.
set(ROTORFLOW_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Folder holding data/ and reference/")

include(sdk/cmake/RotorflowPlugin.cmake)

# ROTORFLOW_ONLY: build a subset, e.g. "plugins/flux/roe;core/grid" (default: all
# plugins and core modules).
set(ROTORFLOW_ONLY "" CACHE STRING "Plugin/core-module folders to build (empty: all)")
function(rotorflow_selected rel out)
  set(${out} TRUE PARENT_SCOPE)
  if(ROTORFLOW_ONLY)
    list(FIND ROTORFLOW_ONLY ${rel} idx)
    if(idx EQUAL -1)
      set(${out} FALSE PARENT_SCOPE)
    endif()
  endif()
endfunction()

add_subdirectory(sdk)
add_subdirectory(core)

# Every plugin folder with a CMakeLists.txt is built: adding a model is adding a folder.
file(GLOB ROTORFLOW_PLUGIN_LISTS CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/plugins/*/*/CMakeLists.txt)
list(SORT ROTORFLOW_PLUGIN_LISTS)
foreach(list_file IN LISTS ROTORFLOW_PLUGIN_LISTS)
  get_filename_component(dir ${list_file} DIRECTORY)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${dir})
  rotorflow_selected(${rel} selected)
  if(selected)
    add_subdirectory(${dir})
  endif()
endforeach()

if(ROTORFLOW_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ROTORFLOW_FUZZ)
  add_subdirectory(fuzz)
endif()
# A subset build (ROTORFLOW_ONLY) lacks the plugins the benchmarks load.
if(ROTORFLOW_BUILD_BENCH AND benchmark_FOUND AND NOT ROTORFLOW_ONLY)
  add_subdirectory(bench)
endif()
