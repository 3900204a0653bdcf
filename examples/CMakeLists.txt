# The examples built against an installed libvrml through its CMake
# package (find_package), as a program of someone else's would be:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.20)
project(vrml_examples C)
find_package(vrml 0.13 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
add_executable(vrml_events events.c)
target_link_libraries(vrml_events PRIVATE vrml::vrml)
add_executable(vrml_render render.c)
target_link_libraries(vrml_render PRIVATE vrml::vrml PkgConfig::PNG)
