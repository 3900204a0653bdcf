# Duktape (ECMAScript for Script nodes), compiled from the source Debian's
# duktape-dev installs, with these changes to its duk_config.h (DESIGN 9):
# the execution-timeout check on (the prebuilt library has it compiled
# out), so a script that never returns is stopped; Date.now() reading the
# world's clock (src/script/js_duktape.c) and local time as UTC, so
# traces stay byte-identical. (Finalizers cannot be compiled out of the
# prepared source; js_duktape.c removes the Duktape object, their way in.)
find_path(DUKTAPE_SOURCE_DIR duktape.c PATHS /usr/share/duktape NO_DEFAULT_PATH REQUIRED)
file(READ ${DUKTAPE_SOURCE_DIR}/duk_config.h DUK_CONFIG)
foreach(option EXEC_TIMEOUT_CHECK INTERRUPT_COUNTER DATE_GET_NOW DATE_GET_LOCAL_TZOFFSET)
  string(FIND "${DUK_CONFIG}" "#undef DUK_USE_${option}\n" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "duk_config.h has no '#undef DUK_USE_${option}' to replace")
  endif()
endforeach()
string(REPLACE "#undef DUK_USE_EXEC_TIMEOUT_CHECK\n"
  "struct duk_hthread;\nextern int vrml_js_timed_out(void *udata);\nextern double vrml_js_date_now(struct duk_hthread *ctx);\n#define DUK_USE_EXEC_TIMEOUT_CHECK(udata) vrml_js_timed_out(udata)\n"
  DUK_CONFIG "${DUK_CONFIG}")
string(REPLACE "#undef DUK_USE_INTERRUPT_COUNTER\n" "#define DUK_USE_INTERRUPT_COUNTER\n" DUK_CONFIG "${DUK_CONFIG}")
# Local time is UTC, so that a Date's text is the same on every machine.
string(REPLACE "#undef DUK_USE_DATE_GET_LOCAL_TZOFFSET\n" "#define DUK_USE_DATE_GET_LOCAL_TZOFFSET(d) 0\n"
  DUK_CONFIG "${DUK_CONFIG}")
string(REPLACE "#undef DUK_USE_DATE_GET_NOW\n" "#define DUK_USE_DATE_GET_NOW(ctx) vrml_js_date_now(ctx)\n"
  DUK_CONFIG "${DUK_CONFIG}")
set(DUKTAPE_DIR ${CMAKE_BINARY_DIR}/duktape)
file(WRITE ${DUKTAPE_DIR}/duk_config.h.new "${DUK_CONFIG}")
configure_file(${DUKTAPE_DIR}/duk_config.h.new ${DUKTAPE_DIR}/duk_config.h COPYONLY)
configure_file(${DUKTAPE_SOURCE_DIR}/duktape.h ${DUKTAPE_DIR}/duktape.h COPYONLY)
# The timeout is checked every 4096 bytecode instructions rather than
# Duktape's 262144: a loop around slow built-ins (a long join) would
# otherwise run minutes past its deadline.
file(READ ${DUKTAPE_SOURCE_DIR}/duktape.c DUK_SOURCE)
set(intctr "#define DUK_HTHREAD_INTCTR_DEFAULT (256L * 1024L)")
string(FIND "${DUK_SOURCE}" "${intctr}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "duktape.c has no '${intctr}' to replace")
endif()
string(REPLACE "${intctr}" "#define DUK_HTHREAD_INTCTR_DEFAULT (4L * 1024L)" DUK_SOURCE "${DUK_SOURCE}")
file(WRITE ${DUKTAPE_DIR}/duktape.c.new "${DUK_SOURCE}")
configure_file(${DUKTAPE_DIR}/duktape.c.new ${DUKTAPE_DIR}/duktape.c COPYONLY)
add_library(vrml_duktape STATIC ${DUKTAPE_DIR}/duktape.c)
target_include_directories(vrml_duktape PUBLIC ${DUKTAPE_DIR})
target_compile_options(vrml_duktape PRIVATE -w)
set_target_properties(vrml_duktape PROPERTIES C_STANDARD 99 POSITION_INDEPENDENT_CODE ON)
target_link_libraries(vrml_duktape PUBLIC m)

# The Annex C objects (src/script/vrml_objects.js) as a C string.
if(NOT VRML_OBJECTS_JS) # (a test build may name another)
  set(VRML_OBJECTS_JS ${PROJECT_SOURCE_DIR}/src/script/vrml_objects.js)
endif()
set(VRML_OBJECTS_C ${CMAKE_BINARY_DIR}/generated/vrml_objects_js.c)
add_custom_command(
  OUTPUT ${VRML_OBJECTS_C}
  COMMAND ${CMAKE_COMMAND} -DIN=${VRML_OBJECTS_JS} -DOUT=${VRML_OBJECTS_C} -DNAME=vrml_objects_js
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${VRML_OBJECTS_JS} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding vrml_objects.js")
add_library(vrml_objects_js STATIC ${VRML_OBJECTS_C})
