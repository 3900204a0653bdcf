find_package(PkgConfig REQUIRED)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

set(CORPUS ${PROJECT_SOURCE_DIR}/../shared/corpus)
set(SPEC ${PROJECT_SOURCE_DIR}/../shared/spec)

function(vrml_unit_test name)
  add_executable(${name} ${name}.c)
  target_link_libraries(${name} PRIVATE vrml_nodes PkgConfig::CMOCKA)
  add_test(NAME ${name} COMMAND ${name} ${ARGN})
endfunction()

vrml_unit_test(test_catalog_spec ${SPEC}/nodesRef.md)
vrml_unit_test(test_parser)
vrml_unit_test(test_roundtrip ${CORPUS})

# Per-world time limit: 1 s as the issue asks; sanitizer builds run slower.
if(VRML_SANITIZE)
  set(CORPUS_SECONDS 10)
else()
  set(CORPUS_SECONDS 1)
endif()
add_test(NAME corpus_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus_check.sh
         $<TARGET_FILE:vrml> ${CORPUS} ${CMAKE_CURRENT_SOURCE_DIR}/corpus_errors.tsv ${CORPUS_SECONDS})
add_test(NAME openvrml_parser_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/openvrml_check.sh
         $<TARGET_FILE:vrml> ${CORPUS}/openvrml-tests)
vrml_unit_test(test_numbers)
vrml_unit_test(test_number_text)
vrml_unit_test(test_url)
vrml_unit_test(test_inline)
vrml_unit_test(test_writer)
vrml_unit_test(test_events)
vrml_unit_test(test_mesh)
vrml_unit_test(test_text)
vrml_unit_test(test_mesh_bvh)
vrml_unit_test(test_viewer)
vrml_unit_test(test_small_stack)
vrml_unit_test(test_unimplemented)
vrml_unit_test(test_world_changes)
vrml_unit_test(test_scripts)
find_package(Threads REQUIRED)
target_link_libraries(test_small_stack PRIVATE Threads::Threads)
add_test(NAME worlds_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/worlds_check.sh
         $<TARGET_FILE:vrml> ${PROJECT_SOURCE_DIR}/worlds)
add_test(NAME golden_traces COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/events/run_golden.sh
         $<TARGET_FILE:vrml> ${CMAKE_CURRENT_SOURCE_DIR}/events)
add_test(NAME timeline_errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/events/timeline_errors.sh
         $<TARGET_FILE:vrml> ${CMAKE_CURRENT_SOURCE_DIR}/events)
add_test(NAME corpus_trace COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus_trace.sh
         $<TARGET_FILE:vrml> ${CORPUS} ${CORPUS_SECONDS}0)
add_test(NAME corpus_scripts COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus_scripts.sh
         $<TARGET_FILE:vrml> ${CORPUS} ${CMAKE_CURRENT_SOURCE_DIR}/corpus_script_errors.tsv ${CORPUS_SECONDS}0)
add_test(NAME corpus_sensors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus_sensors.sh
         $<TARGET_FILE:vrml> ${CORPUS} ${CORPUS_SECONDS}0)
# The frame plan: the GL library's CPU part, run without a context.
add_executable(test_plan test_plan.c)
target_link_libraries(test_plan PRIVATE vrml_gl PkgConfig::CMOCKA)
add_test(NAME test_plan COMMAND test_plan)

add_executable(test_lighting test_lighting.c)
target_link_libraries(test_lighting PRIVATE vrml_render_math PkgConfig::CMOCKA)
add_test(NAME test_lighting COMMAND test_lighting)

add_executable(test_sha256 test_sha256.c)
target_link_libraries(test_sha256 PRIVATE vrml_sha256 PkgConfig::CMOCKA)
add_test(NAME test_sha256 COMMAND test_sha256)
add_executable(test_image_io test_image_io.c)
target_link_libraries(test_image_io PRIVATE vrml_png vrml_image_oiio PkgConfig::CMOCKA ZLIB::ZLIB)
add_test(NAME test_image_io COMMAND test_image_io)

# Render tests (OSMesa, headless). Mesa's own leaks are suppressed for
# LeakSanitizer in the sanitizer build (render/lsan.supp).
foreach(t test_cull test_render test_render_nodes test_animated test_corpus_snap test_geometry_events
  test_transparency test_render_warnings)
  add_executable(${t} ${t}.c)
  target_link_libraries(${t} PRIVATE vrml_headless PkgConfig::CMOCKA)
endforeach()
add_test(NAME test_cull COMMAND test_cull)
add_test(NAME test_render COMMAND test_render)
add_test(NAME test_render_nodes COMMAND test_render_nodes)
add_test(NAME test_animated COMMAND test_animated)
add_test(NAME test_geometry_events COMMAND test_geometry_events)
add_test(NAME test_transparency COMMAND test_transparency)
add_test(NAME test_render_warnings COMMAND test_render_warnings)
add_test(NAME test_corpus_snap COMMAND test_corpus_snap ${CORPUS})
add_test(NAME snap_determinism COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/snap_determinism.sh
         $<TARGET_FILE:vrml-snap> ${PROJECT_SOURCE_DIR}/worlds/animated_lights.wrl)
add_test(NAME snap_out_folders COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/snap_out_folders.sh
         $<TARGET_FILE:vrml-snap> ${PROJECT_SOURCE_DIR}/worlds/animated_lights.wrl)
# vrml-snap does not link OpenImageIO (issue 15: it is opened when a
# world first reads an image file)
add_test(NAME snap_links_no_oiio COMMAND sh -c "! ldd \"$0\" | grep -i openimageio" $<TARGET_FILE:vrml-snap>)
# no program links libcurl (issue 11: the URL loader opens libvrml_net_curl
# at a world's first network URL)
add_test(NAME programs_link_no_curl COMMAND sh -c "! ldd \"$0\" \"$1\" \"$2\" | grep -i libcurl"
         $<TARGET_FILE:vrml> $<TARGET_FILE:vrml-snap> $<TARGET_FILE:vrml-play>)
add_test(NAME snap_fields COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/snap_fields.sh $<TARGET_FILE:vrml-snap>)
# Background panorama faces from six directions (issue 12, 6.5)
add_test(NAME background_panorama COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/panorama.py $<TARGET_FILE:vrml-snap>)
# Text placement measured on images (issue 12, 6.47, 6.20.3)
add_test(NAME text_placement COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/text_placement.py $<TARGET_FILE:vrml-snap>)
# The public API (issue 13), through the shared library and its header
add_executable(test_api test_api.c)
target_link_libraries(test_api PRIVATE vrml_shared vrml_sha256 PkgConfig::CMOCKA)
add_test(NAME test_api COMMAND test_api $<TARGET_FILE:vrml> $<TARGET_FILE:vrml-snap> ${PROJECT_SOURCE_DIR}/worlds)
set_tests_properties(test_api PROPERTIES
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/render/lsan.supp")
# libvrml installed into a temporary prefix, the examples built from it
# (issue 13). Not in the sanitizer build: programs built against an ASan
# library need the sanitizer too.
if(NOT VRML_SANITIZE)
  add_test(NAME install_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh ${CMAKE_BINARY_DIR}
           ${PROJECT_SOURCE_DIR})
endif()
# AudioClip and Sound: the soundtrack of snap --audio on a tone (issue 12, 6.4, 6.42)
add_test(NAME soundtrack COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/soundtrack.py $<TARGET_FILE:vrml>
         $<TARGET_FILE:vrml-snap>)
# MovieTexture frames by time on an MPEG-1 file made by ffmpeg (issue 12, 6.28)
add_test(NAME movie_texture COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/movie_texture.py $<TARGET_FILE:vrml>
         $<TARGET_FILE:vrml-snap>)
# a world a Script animates, Math.random included (issue 9)
add_test(NAME snap_determinism_script COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/snap_determinism.sh
         $<TARGET_FILE:vrml-snap> ${PROJECT_SOURCE_DIR}/worlds/script_orbit.wrl)
set_tests_properties(test_render test_render_nodes test_animated test_geometry_events test_transparency
  test_render_warnings test_corpus_snap
  snap_determinism snap_determinism_script snap_out_folders snap_fields background_panorama text_placement movie_texture soundtrack PROPERTIES
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/render/lsan.supp")

# Worlds over http from a server the test starts (issue 11): Inlines,
# EXTERNPROTO, textures, redirects, timeouts, caps, the sandbox, the cache.
add_test(NAME net_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/net/net_check.sh
         $<TARGET_FILE:vrml> $<TARGET_FILE:vrml-snap>)
set_tests_properties(net_check PROPERTIES
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/render/lsan.supp")

add_test(NAME corpus_inlines COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus_inlines.sh $<TARGET_FILE:vrml> ${CORPUS})
# Corpus worlds with Text, Sound, AudioClip or MovieTexture snapped with
# their soundtrack (issue 12)
add_test(NAME corpus_media COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus_media.sh $<TARGET_FILE:vrml> ${CORPUS})
# In the sanitizer build this one looks for crashes and memory errors, not
# leaks: LeakSanitizer's tracer itself crashes at the exit of some worlds
# there (it reads a bogus dynamic-TLS range of a library OpenImageIO
# dlopens; glibc 2.36). The media code's leaks are checked by
# movie_texture, soundtrack and test_text under LeakSanitizer.
set_tests_properties(corpus_media PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# The player (vrml-play) in a window under Xvfb: its --timeline snapshots
# against snap's, byte for byte; a session driven by xdotool, recorded and
# replayed (skipped without xdotool); its refusals. One Xvfb at a time;
# label "window" (ctest -L window). In the sanitizer build the scripts
# keep Mesa's DRI driver loaded for LeakSanitizer (see them); OSMesa's
# leaks, for the snap runs, are suppressed as above.
add_test(NAME play_timeline COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/play_timeline.sh
         $<TARGET_FILE:vrml-play> $<TARGET_FILE:vrml-snap> ${PROJECT_SOURCE_DIR}/worlds)
add_test(NAME play_record COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/play_record.sh
         $<TARGET_FILE:vrml-play> $<TARGET_FILE:vrml-snap> $<TARGET_FILE:vrml>)
add_test(NAME play_errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/play_errors.sh
         $<TARGET_FILE:vrml> $<TARGET_FILE:vrml-play> ${PROJECT_SOURCE_DIR}/worlds/animated_lights.wrl)
add_test(NAME play_inlines COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/net/play_inlines.sh $<TARGET_FILE:vrml-play>)
add_test(NAME play_sound COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/play_sound.sh $<TARGET_FILE:vrml-play>)
set_tests_properties(play_timeline play_record play_errors play_inlines play_sound PROPERTIES
  LABELS window RESOURCE_LOCK xvfb SKIP_RETURN_CODE 77
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/render/lsan.supp")

if(VRML_FUZZ)
  add_subdirectory(fuzz)
endif()

# `ctest -L fast`: the unit tests and golden traces, a few seconds, for
# the edit loop (no corpus, no GL). CI runs everything.
set_tests_properties(test_catalog_spec test_parser test_numbers test_number_text test_url test_inline test_writer test_events test_mesh test_text test_mesh_bvh test_viewer test_small_stack test_unimplemented
  test_world_changes test_scripts
  worlds_check golden_traces timeline_errors test_lighting test_sha256 test_cull test_plan
  PROPERTIES LABELS fast)
