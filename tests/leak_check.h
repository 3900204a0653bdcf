/* The sanitizer build's leak check, run before exit. A test that read
 * image files has OpenImageIO's libraries loaded, whose threads end
 * while the process exits; LeakSanitizer's own check at exit can race
 * them and crash ("Tracer caught signal 11", seen once in three runs
 * under load). Checked here, while every thread still stands, the leaks
 * are found the same and the check at exit is not made again. */
#ifndef VRML_TEST_LEAK_CHECK_H
#define VRML_TEST_LEAK_CHECK_H

#if defined(__SANITIZE_ADDRESS__)
#define VRML_LEAK_CHECK 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VRML_LEAK_CHECK 1
#endif
#endif

#ifdef VRML_LEAK_CHECK
#include <sanitizer/lsan_interface.h>
static inline int leak_check_now(int rc)
{
    __lsan_do_leak_check(); /* exits with LeakSanitizer's code on a leak */
    return rc;
}
#else
static inline int leak_check_now(int rc) { return rc; }
#endif

#endif
