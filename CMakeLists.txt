cmake_minimum_required(VERSION 3.20)
project(vrml C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(VRML_WERROR "Treat warnings as errors" OFF)
option(VRML_SANITIZE "Build with ASan and UBSan" OFF)
option(VRML_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra)
if(VRML_WERROR)
  add_compile_options(-Werror)
endif()
if(VRML_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(ZLIB REQUIRED)

add_library(vrml_core STATIC
  src/core/diag.c
  src/core/externproto.c
  src/core/lexer.c
  src/core/name_map.c
  src/core/number_scan.c
  src/core/parse_values.c
  src/core/parser.c
  src/core/proto.c
  src/core/registry.c
  src/core/resource.c
  src/core/scene.c
  src/core/value.c
  src/core/writer.c)
target_link_libraries(vrml_core PUBLIC ZLIB::ZLIB m)

add_library(vrml_events STATIC
  src/events/cascade.c
  src/events/clock.c
  src/events/timeline.c
  src/events/trace.c
  src/events/world.c)
target_link_libraries(vrml_events PUBLIC vrml_core)

add_library(vrml_nodes STATIC
  src/nodes/behaviours.c
  src/nodes/catalog.c
  src/nodes/grouping.c
  src/nodes/interpolators.c
  src/nodes/time_sensor.c)
target_link_libraries(vrml_nodes PUBLIC vrml_events)

# The lighting model's CPU reference: pure math, no GL.
add_library(vrml_render_math STATIC src/render/lighting.c)
target_link_libraries(vrml_render_math PUBLIC m)

add_executable(vrml src/app/main.c src/app/trace_cmd.c)
target_link_libraries(vrml PRIVATE vrml_nodes)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
