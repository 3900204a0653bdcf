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
vrml_unit_test(test_writer)
vrml_unit_test(test_events)
add_test(NAME worlds_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/worlds_check.sh
         $<TARGET_FILE:vrml> ${PROJECT_SOURCE_DIR}/worlds)
add_test(NAME golden_traces COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/events/run_golden.sh
         $<TARGET_FILE:vrml> ${CMAKE_CURRENT_SOURCE_DIR}/events)
add_test(NAME timeline_errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/events/timeline_errors.sh
         $<TARGET_FILE:vrml> ${CMAKE_CURRENT_SOURCE_DIR}/events)
add_test(NAME corpus_trace COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus_trace.sh
         $<TARGET_FILE:vrml> ${CORPUS} ${CORPUS_SECONDS}0)
add_executable(test_lighting test_lighting.c)
target_link_libraries(test_lighting PRIVATE vrml_render_math PkgConfig::CMOCKA)
add_test(NAME test_lighting COMMAND test_lighting)

if(VRML_FUZZ)
  add_subdirectory(fuzz)
endif()
