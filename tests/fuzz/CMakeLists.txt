# libFuzzer targets: the parser and the canonical writer (fuzz_parser.c);
# the event model and the geometry builders after a parse (fuzz_world.c);
# Script nodes running random code (fuzz_script.c, seeded from
# script_seeds/);
# and the ctests that run each for a bounded time (run_fuzz.sh).
#
# Added from tests/CMakeLists.txt when -DVRML_FUZZ=ON and the compiler is
# clang (clang ships libFuzzer and the sanitizers), e.g.
#   CC=clang-14 cmake -S . -B build-fuzz -DVRML_FUZZ=ON

if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(WARNING "VRML_FUZZ needs clang (libFuzzer); ${CMAKE_C_COMPILER_ID} has none: no fuzz targets")
  return()
endif()

set(VRML_FUZZ_CORPUS "${PROJECT_SOURCE_DIR}/../shared/corpus" CACHE PATH
    "Folder whose .wrl/.wrz/.gz files seed the fuzzer (read only)")
set(VRML_FUZZ_SECONDS 60 CACHE STRING "How long each fuzz ctest fuzzes")

# The library is compiled again, here, with the fuzzer's coverage
# instrumentation and the sanitizers: the vrml_core / vrml_events /
# vrml_nodes targets are built without them, and compile options do not
# travel through target_link_libraries. Every source of those three
# libraries' folders (src/core, src/events, src/nodes; not src/app or
# src/render, which the parser does not use) is taken, so the list follows
# the top level's as files are added.
file(GLOB VRML_FUZZ_LIB_SOURCES CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/src/core/*.c"
     "${PROJECT_SOURCE_DIR}/src/events/*.c"
     "${PROJECT_SOURCE_DIR}/src/nodes/*.c"
     "${PROJECT_SOURCE_DIR}/src/script/*.c")
set(VRML_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer -g)

# A tenth of the expansion bound: an exploding PROTO then fails in well
# under libFuzzer's 10 s timeout, even twice (the round trip) under ASan.
# Input is bounded to 8 MiB once inflated: a 64 KB gzip input (memory
# sources are inflated) could otherwise make 64 MB of world.
# fuzzing time, plus loading the seeds and libFuzzer's own shutdown
math(EXPR VRML_FUZZ_TEST_TIMEOUT "${VRML_FUZZ_SECONDS} + 120")
foreach(target fuzz_parser fuzz_world fuzz_script)
  add_executable(${target} ${target}.c ${VRML_FUZZ_LIB_SOURCES})
  target_compile_options(${target} PRIVATE ${VRML_FUZZ_FLAGS})
  target_compile_definitions(${target} PRIVATE SCENE_MAX_EXPANDED_NODES=100000 "PARSE_MAX_INPUT=(8LL << 20)")
  target_link_options(${target} PRIVATE ${VRML_FUZZ_FLAGS})
  # the engine itself (Duktape) and the Annex C objects, uninstrumented
  target_link_libraries(${target} PRIVATE vrml_duktape vrml_objects_js ZLIB::ZLIB m ${CMAKE_DL_LIBS} Threads::Threads)
  # Text's fonts and tessellator; the media plugins are opened as in the
  # programs (plugin.h)
  target_include_directories(${target} PRIVATE ${GLU_INCLUDE_DIR})
  target_link_libraries(${target} PRIVATE PkgConfig::FREETYPE PkgConfig::FONTCONFIG ${GLU_ARCHIVE})
  target_compile_definitions(${target} PRIVATE VRML_PLUGIN_DIR="${CMAKE_BINARY_DIR}")
  set(seeds ${VRML_FUZZ_CORPUS})
  if(target STREQUAL fuzz_script)
    set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/script_seeds)
  endif()
  add_test(NAME ${target}_${VRML_FUZZ_SECONDS}s
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh"
            "$<TARGET_FILE:${target}>" "${seeds}"
            "${CMAKE_CURRENT_SOURCE_DIR}/vrml.dict" "${VRML_FUZZ_SECONDS}")
  set_tests_properties(${target}_${VRML_FUZZ_SECONDS}s PROPERTIES
    TIMEOUT ${VRML_FUZZ_TEST_TIMEOUT}
    SKIP_RETURN_CODE 125   # run_fuzz.sh: the corpus folder is missing
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp"
    LABELS fuzz)
endforeach()
