cmake_minimum_required(VERSION 3.20)
project(vrml C)

set(CMAKE_C_STANDARD 11)
# every library is also part of libvrml.so (the public API)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(VRML_WERROR "Treat warnings as errors" OFF)
option(VRML_SANITIZE "Build with ASan and UBSan" OFF)
option(VRML_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra)
# No fused multiply-adds: the same sums on every compiler and machine, so
# snap and trace stay byte-identical (DESIGN 8; clang contracts by
# default where the target has FMA).
add_compile_options(-ffp-contract=off)
if(VRML_WERROR)
  add_compile_options(-Werror)
endif()
if(VRML_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(ZLIB REQUIRED)

# Shared libraries the programs open themselves (the image reader,
# image_library.h) are found by the run path: the build folder here.
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set(CMAKE_BUILD_RPATH ${CMAKE_BINARY_DIR})

add_library(vrml_core STATIC
  src/core/alloc.c
  src/core/diag.c
  src/core/externproto.c
  src/core/folders.c
  src/core/lexer.c
  src/core/name_map.c
  src/core/number_scan.c
  src/core/number_text.c
  src/core/parse_proto.c
  src/core/parse_route.c
  src/core/parse_script.c
  src/core/parse_values.c
  src/core/parser.c
  src/core/plugin.c
  src/core/proto.c
  src/core/registry.c
  src/core/resource.c
  src/core/scene.c
  src/core/string_hash.c
  src/core/text_buffer.c
  src/core/url.c
  src/core/url_loader.c
  src/core/utf8.c
  src/core/value.c
  src/core/value_print.c
  src/core/writer.c)
find_package(Threads REQUIRED)
target_link_libraries(vrml_core PUBLIC ZLIB::ZLIB m ${CMAKE_DL_LIBS} Threads::Threads)
# where plugin.h looks last for the libraries it opens: where they are
# installed, and in a sanitizer build the build folder (the sanitizers'
# dlopen ignores the run path); no other build bakes its folder in
include(GNUInstallDirs)
target_compile_definitions(vrml_core PRIVATE VRML_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/vrml")
if(VRML_SANITIZE)
  target_compile_definitions(vrml_core PRIVATE VRML_PLUGIN_DIR="${CMAKE_BINARY_DIR}")
endif()

# The network fetcher (http, https through libcurl, and the disk cache),
# a shared library no program links: the URL loader opens it at a
# world's first network URL (src/net/net_fetch.h), so that runs on local
# files never load curl and its TLS libraries.
find_package(PkgConfig REQUIRED)
# 7.85: CURLOPT_PROTOCOLS_STR, the sandbox's protocol limit
pkg_check_modules(CURL REQUIRED IMPORTED_TARGET libcurl>=7.85)
add_library(vrml_net_curl SHARED src/net/curl_fetch.c src/net/http_cache.c src/core/folders.c
  src/core/string_hash.c)
set_target_properties(vrml_net_curl PROPERTIES C_VISIBILITY_PRESET hidden)
target_link_libraries(vrml_net_curl PRIVATE PkgConfig::CURL)
add_dependencies(vrml_core vrml_net_curl)

add_library(vrml_events STATIC
  src/events/bindable.c
  src/events/cascade.c
  src/events/clock.c
  src/events/input.c
  src/events/timeline.c
  src/events/trace.c
  src/events/world.c
  src/events/world_adopt.c
  src/events/world_load.c)
target_link_libraries(vrml_events PUBLIC vrml_core)

# Script nodes: the ECMAScript engine (Duktape, built from Debian's
# source) behind js_engine.h, and the Annex C binding above it.
include(cmake/duktape.cmake)
add_library(vrml_script STATIC
  src/script/js_duktape.c
  src/script/script_browser.c
  src/script/script_node.c
  src/script/scripting.c)
target_link_libraries(vrml_script PUBLIC vrml_events vrml_duktape vrml_objects_js)

add_library(vrml_nodes STATIC
  src/nodes/anchor.c
  src/nodes/bindables.c
  src/nodes/catalog.c
  src/nodes/geometry_events.c
  src/nodes/env_sensors.c
  src/nodes/fonts.c
  src/nodes/glyph_shape.c
  src/nodes/grouping.c
  src/nodes/inline.c
  src/nodes/interaction.c
  src/nodes/interpolators.c
  src/nodes/matrix.c
  src/nodes/media.c
  src/nodes/mesh.c
  src/nodes/mesh_builder.c
  src/nodes/mesh_bvh.c
  src/nodes/mesh_creases.c
  src/nodes/mesh_extrusion.c
  src/nodes/mesh_faces.c
  src/nodes/mesh_faceset.c
  src/nodes/mesh_grid.c
  src/nodes/mesh_indices.c
  src/nodes/mesh_lines.c
  src/nodes/mesh_primitives.c
  src/nodes/mesh_text.c
  src/nodes/mesh_weld.c
  src/nodes/media_nodes.c
  src/nodes/node_traits.c
  src/nodes/pick.c
  src/nodes/pointer_sensors.c
  src/nodes/unimplemented.c
  src/nodes/scene_walk.c
  src/nodes/sound_mix.c
  src/nodes/time_dependent.c
  src/nodes/time_sensor.c
  src/nodes/triangulate.c
  src/nodes/viewer.c)
# Text: fonts through fontconfig, outlines through FreeType, tessellated
# by GLU's tessellator. libGLU is linked from its archive: only the
# tessellator's objects come in, which call no GL, so no program gains
# the GLVND libOpenGL that libGLU.so needs (and OSMesa must not meet).
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
find_path(GLU_INCLUDE_DIR GL/glu.h REQUIRED)
find_library(GLU_ARCHIVE NAMES libGLU.a REQUIRED)
target_include_directories(vrml_nodes PRIVATE ${GLU_INCLUDE_DIR})
target_link_libraries(vrml_nodes PUBLIC vrml_events vrml_script PkgConfig::FREETYPE PkgConfig::FONTCONFIG
  ${GLU_ARCHIVE})

# The movie decoder (MovieTexture frames, a movie's sound) through
# FFmpeg, a shared library no program links: the media step opens it at a
# world's first movie (src/media/movie_decode.h), so that runs without
# movies never load FFmpeg's hundred libraries.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
add_library(vrml_movie_ffmpeg SHARED src/media/movie_ffmpeg.c)
set_target_properties(vrml_movie_ffmpeg PROPERTIES C_VISIBILITY_PRESET hidden)
target_link_libraries(vrml_movie_ffmpeg PRIVATE PkgConfig::FFMPEG)
add_dependencies(vrml_nodes vrml_movie_ffmpeg)

# The sound file reader (AudioClip) through libsndfile, opened likewise.
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
add_library(vrml_sound_sndfile SHARED src/media/sound_sndfile.c)
set_target_properties(vrml_sound_sndfile PROPERTIES C_VISIBILITY_PRESET hidden)
target_link_libraries(vrml_sound_sndfile PRIVATE PkgConfig::SNDFILE)
add_dependencies(vrml_nodes vrml_sound_sndfile)

# The lighting model's CPU reference: pure math, no GL.
add_library(vrml_render_math STATIC src/render/lighting.c)
target_link_libraries(vrml_render_math PUBLIC m)

add_executable(vrml src/app/main.c src/app/options.c src/app/trace_cmd.c)
target_link_libraries(vrml PRIVATE vrml_nodes)

# Rendering. The GL loader is generated at build time by glad (Debian's
# python3-glad works offline); OSMesa gives the headless context; libpng
# writes PNGs and the OpenImageIO shim, opened when needed, reads image
# files. `vrml snap` runs the vrml-snap program beside it, so
# check/trace/print never load OSMesa (DESIGN 7: OIIO alone costs ~0.45 s
# of process start, so no program links it).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
find_program(GLAD glad REQUIRED)
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD} --api gl:core=3.3 --out-path ${GLAD_DIR} --reproducible --quiet c
  COMMENT "Generating the GL 3.3 core loader with glad")
add_library(vrml_glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(vrml_glad PUBLIC ${GLAD_DIR}/include)
set_target_properties(vrml_glad PROPERTIES C_EXTENSIONS ON)
target_compile_options(vrml_glad PRIVATE -w)

enable_language(CXX)

# SHA-256 (FIPS 180-4) for the pixel digests in snapshot logs; no deps.
add_library(vrml_sha256 STATIC src/render/sha256.c src/render/sha256_x86.c)

# The OpenImageIO shim (C API over C++17), a shared library no program
# links: the image step opens it when a world first reads an image file
# (image_library.h), so that snapshots of other worlds never load OIIO's
# 260 libraries (issue 15). PNG snapshots are written through libpng.
add_library(vrml_image_oiio SHARED src/render/image_io.cpp)
set_target_properties(vrml_image_oiio PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(vrml_image_oiio PRIVATE PkgConfig::OIIO)
add_library(vrml_png STATIC src/render/png_write.c)
target_link_libraries(vrml_png PRIVATE PkgConfig::PNG)

# GL drawing: the renderer and what it draws with, the GL loader. It links
# no OSMesa, OpenImageIO or SHA-256, so a windowed player can use it.
add_library(vrml_gl STATIC
  src/render/appearance.c
  src/render/background.c
  src/render/batch.c
  src/render/camera.c
  src/render/cull.c
  src/render/framebuffers.c
  src/render/gpu_geometry.c
  src/render/light_lists.c
  src/render/light_params.c
  src/render/peel.c
  src/render/plan.c
  src/render/programs.c
  src/render/renderer.c
  src/render/shaders.c
  src/render/texture_images.c
  src/render/textures.c)
target_link_libraries(vrml_gl PUBLIC vrml_nodes vrml_render_math vrml_glad)

# Snapshots (PNG through libpng, SHA-256 digests) and image files for
# textures (OpenImageIO, opened when needed), with whatever GL context the
# program has: none is linked here.
add_library(vrml_snapshot STATIC
  src/render/headless.c
  src/render/image_library.c
  src/render/snapshot.c
  src/render/snapshot_log.c)
target_link_libraries(vrml_snapshot PUBLIC vrml_gl vrml_png vrml_sha256 ${CMAKE_DL_LIBS})
# the image reader is built with the programs that open it
add_dependencies(vrml_snapshot vrml_image_oiio)

# Headless: the OSMesa context, and snapshots read straight from it.
add_library(vrml_headless STATIC
  src/render/context_osmesa.c
  src/render/snapshot_osmesa.c)
target_link_libraries(vrml_headless PUBLIC vrml_snapshot PkgConfig::OSMESA)

# The player's window: GLFW (GLX) with a GL 3.3 core context. It never
# shares a program with OSMesa (DESIGN 7: both in one give black frames).
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
add_library(vrml_window STATIC src/render/context_glfw.c)
target_link_libraries(vrml_window PUBLIC vrml_glad PkgConfig::GLFW)

# libvrml: the public C API (include/vrml/vrml.h) over all of the above,
# as a shared library exporting only vrml_* (a version script hides the
# rest) and as one static archive. The plugins it opens are installed in
# lib/vrml, which its run path names.
set(VRML_VERSION 0.13.0)
add_library(vrml_shared SHARED src/lib/vrml_world.c src/lib/vrml_view.c)
set_target_properties(vrml_shared PROPERTIES OUTPUT_NAME vrml VERSION ${VRML_VERSION} SOVERSION 0
  C_VISIBILITY_PRESET hidden INSTALL_RPATH "$ORIGIN/vrml"
  LINK_DEPENDS ${PROJECT_SOURCE_DIR}/src/lib/libvrml.map)
target_include_directories(vrml_shared PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(vrml_shared PRIVATE vrml_headless)
target_link_options(vrml_shared PRIVATE -Wl,--version-script=${PROJECT_SOURCE_DIR}/src/lib/libvrml.map
  -Wl,--no-undefined)

add_executable(vrml-snap src/app/snap_main.c src/app/options.c src/app/snap_cmd.c src/app/soundtrack.c)
target_link_libraries(vrml-snap PRIVATE vrml_headless)

# `vrml play` runs vrml-play beside it, as snap runs vrml-snap.
# Its sound goes through OpenAL (opened at the first Sound node).
pkg_check_modules(OPENAL REQUIRED IMPORTED_TARGET openal)
add_executable(vrml-play src/app/play_main.c src/app/options.c src/app/play_cmd.c src/app/play_sound.c)
target_link_libraries(vrml-play PRIVATE vrml_snapshot vrml_window PkgConfig::OPENAL)

# ---- libvrml.a: the API and every library under it in one archive ----
set(VRML_ARCHIVES vrml_core vrml_events vrml_duktape vrml_objects_js vrml_script vrml_nodes vrml_render_math vrml_glad vrml_gl
  vrml_png vrml_sha256 vrml_snapshot vrml_headless vrml_api_objects)
add_library(vrml_api_objects STATIC src/lib/vrml_world.c src/lib/vrml_view.c)
target_include_directories(vrml_api_objects PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(vrml_api_objects PRIVATE vrml_headless)
set(VRML_MRI "CREATE ${CMAKE_BINARY_DIR}/libvrml.a\n")
foreach(a ${VRML_ARCHIVES})
  string(APPEND VRML_MRI "ADDLIB $<TARGET_FILE:${a}>\n")
endforeach()
# Text's tessellator, from GLU's archive, comes along (only its objects
# are ever taken from it)
string(APPEND VRML_MRI "ADDLIB ${GLU_ARCHIVE}\nSAVE\nEND\n")
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/libvrml.mri CONTENT "${VRML_MRI}")
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/libvrml.a
  COMMAND ${CMAKE_COMMAND} -E remove -f ${CMAKE_BINARY_DIR}/libvrml.a
  COMMAND ${CMAKE_AR} -M < ${CMAKE_BINARY_DIR}/libvrml.mri
  DEPENDS ${VRML_ARCHIVES} ${CMAKE_BINARY_DIR}/libvrml.mri
  COMMENT "Merging libvrml.a")
add_custom_target(vrml_static ALL DEPENDS ${CMAKE_BINARY_DIR}/libvrml.a)

# ---- Installation: cmake --install BUILD --prefix P ----
include(GNUInstallDirs)
set(VRML_PLUGINS vrml_image_oiio vrml_net_curl vrml_movie_ffmpeg vrml_sound_sndfile)
set_target_properties(vrml vrml-snap vrml-play PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}/vrml")
install(TARGETS vrml vrml-snap vrml-play RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS vrml_shared EXPORT vrmlTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set_target_properties(vrml_shared PROPERTIES EXPORT_NAME vrml)
install(FILES ${CMAKE_BINARY_DIR}/libvrml.a DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS ${VRML_PLUGINS} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/vrml)
install(FILES include/vrml/vrml.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vrml)
install(FILES doc/vrml.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# pkg-config: the shared library; --static lists what libvrml.a needs
set(VRML_PC_REQUIRES_PRIVATE "osmesa libpng fontconfig freetype2 zlib")
set(VRML_PC_PRIVATE "-lm -ldl -lpthread")
# its prefix found from where it lies, so --install --prefix P and the
# Debian package both give a right one
file(RELATIVE_PATH VRML_PC_UP "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(cmake/vrml.pc.in ${CMAKE_BINARY_DIR}/vrml.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/vrml.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
# CMake: find_package(vrml) gives vrml::vrml
include(CMakePackageConfigHelpers)
install(EXPORT vrmlTargets NAMESPACE vrml:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vrml)
configure_package_config_file(cmake/vrmlConfig.cmake.in ${CMAKE_BINARY_DIR}/vrmlConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vrml)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/vrmlConfigVersion.cmake VERSION ${VRML_VERSION}
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/vrmlConfig.cmake ${CMAKE_BINARY_DIR}/vrmlConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vrml)

# ---- A Debian package: cpack -G DEB in the build folder ----
set(CPACK_PACKAGE_NAME vrml)
set(CPACK_PACKAGE_VERSION ${VRML_VERSION})
set(CPACK_PACKAGE_CONTACT "vrml maintainers <vrml@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "VRML97 runtime: the vrml programs and libvrml")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# what every installed program, library and plugin links, as Debian sees it
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON) # shlibs and the ldconfig trigger
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, fontconfig")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
