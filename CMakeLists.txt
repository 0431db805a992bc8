cmake_minimum_required(VERSION 3.18)
project(gtsom_nav VERSION 0.1.0 LANGUAGES CXX)

# ---- options ---------------------------------------------------------------
option(GTSOM_NAV_BUILD_TESTS "Build the C++ tests (ctest)" ${PROJECT_IS_TOP_LEVEL})
option(GTSOM_NAV_BUILD_BENCH "Build the C++ benchmarks in tools/bench" ${PROJECT_IS_TOP_LEVEL})
if(DEFINED SKBUILD)
  set(_gtsom_nav_python_default ON)
else()
  set(_gtsom_nav_python_default OFF)
endif()
option(GTSOM_NAV_BUILD_PYTHON "Build the pybind11 module gtsom_nav._core" ${_gtsom_nav_python_default})
option(GTSOM_NAV_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(GTSOM_NAV_WERROR "Treat warnings as errors (-Werror) in the core, bindings, tests and benchmarks" OFF)
option(GTSOM_NAV_NATIVE "Compile for this CPU (-march=native): faster, less portable" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# ---- dependencies: Debian packages (tools/install-deps.sh) -----------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-slam REQUIRED)

add_library(gtsom_nav_warnings INTERFACE)
target_compile_options(gtsom_nav_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(GTSOM_NAV_WERROR)
  target_compile_options(gtsom_nav_warnings INTERFACE -Werror)
endif()
if(GTSOM_NAV_SANITIZE)
  target_compile_options(gtsom_nav_warnings INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(gtsom_nav_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(GTSOM_NAV_NATIVE)
  target_compile_options(gtsom_nav_warnings INTERFACE -march=native)
endif()

add_subdirectory(cpp)

if(GTSOM_NAV_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()

if(GTSOM_NAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()

if(GTSOM_NAV_BUILD_BENCH)
  add_subdirectory(tools/bench)
endif()
