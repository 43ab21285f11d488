cmake_minimum_required(VERSION 3.22)
project(intusph VERSION 0.1.0 LANGUAGES CXX)

# One build for the whole toolkit; every executable lands in build/bin.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(Catch2 3 REQUIRED)
find_package(Python3 COMPONENTS Interpreter)

# yaml-cpp 0.7 on Debian exports the plain target name.
if(TARGET yaml-cpp::yaml-cpp)
  set(INTUSPH_YAML yaml-cpp::yaml-cpp)
else()
  set(INTUSPH_YAML yaml-cpp)
endif()

add_subdirectory(sph)
add_subdirectory(gen)
add_subdirectory(analytic)
add_subdirectory(postprocess)

enable_testing()
add_subdirectory(tests)
