cmake_minimum_required(VERSION 3.25)
project(phong_editor VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# ccache, where it is installed (third_party/install-deps.sh installs it), so a second build of
# any preset, and CI rerun on the same machine, reuse the objects a first one compiled. A launcher
# given on the command line (even an empty one) wins.
find_program(PHONG_CCACHE ccache)
if(PHONG_CCACHE AND NOT DEFINED CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${PHONG_CCACHE}")
endif()

include(CTest)

# Warnings are applied PRIVATE to the project's own targets through this.
add_library(phong_warnings INTERFACE)
target_compile_options(phong_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
add_library(phong::warnings ALIAS phong_warnings)

# PHONG_FUZZ builds the core and its libFuzzer targets only (the fuzz preset, with clang).
option(PHONG_FUZZ "Build the core and the libFuzzer targets in tests/fuzz, nothing else" OFF)
if(PHONG_FUZZ)
  find_package(glm REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(tinyobjloader REQUIRED)
  find_package(meshoptimizer REQUIRED)
  find_package(draco REQUIRED)
  find_package(ZLIB REQUIRED)
  include(third_party/stb.cmake) # stb_image decodes texture maps in the core
  include(third_party/tinygltf.cmake) # tinygltf parses glTF models in the core
  add_subdirectory(data)
  add_subdirectory(core)
  add_subdirectory(tests/fuzz)
  return()
endif()

include(third_party/dependencies.cmake) # imported targets, visible to every folder below
add_subdirectory(data)
add_subdirectory(core)
add_subdirectory(shaders)
add_subdirectory(app)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
