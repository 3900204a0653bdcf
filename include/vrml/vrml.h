/* libvrml: a VRML97 (ISO/IEC 14772-1) runtime as a C library.
 *
 * A vrml_world is a world read from a file or URL and run on a simulated
 * clock, exactly as `vrml trace` runs it: events, cascades, Scripts,
 * TimeSensors, interpolators, sensors, Inlines. A vrml_view draws worlds
 * offscreen (OSMesa) into the pixels `vrml snap` writes.
 *
 * Errors: functions that can fail return NULL or -1, and those with a
 * `char **error` set it (when error is not NULL) to a malloc'd message in
 * the diagnostics format, "FILE:LINE:COL: error: MESSAGE" (a line each;
 * "FILE: error: MESSAGE" where no place in a file is meant), which the
 * caller frees with vrml_free (or free). Nothing crashes on bad
 * input: a bad file, node, field or value is an error.
 *
 * Threads: there is no global state; two worlds and two views in one
 * process are independent. A world, and a view, may be used from one
 * thread at a time (any thread, not at once). The vrml_view_* calls of
 * all views of a process must not run at the same time on two threads
 * (the GL library's functions are shared); vrml_world_* calls on
 * different worlds may.
 *
 * Strings are UTF-8; times are seconds on the world's own clock, which
 * starts at 0 when the world is opened. */
#ifndef VRML_VRML_H
#define VRML_VRML_H

#ifdef __cplusplus
extern "C" {
#endif

/* What the library exports (it is built with every other symbol hidden). */
#if defined(__GNUC__)
#define VRML_API __attribute__((visibility("default")))
#else
#define VRML_API
#endif

#define VRML_VERSION_MAJOR 0
#define VRML_VERSION_MINOR 13
#define VRML_VERSION_PATCH 0
#define VRML_VERSION_STRING "0.13.0"

/* The library's version as it was built, "MAJOR.MINOR.PATCH" (compare
 * with VRML_VERSION_STRING, the header's). */
VRML_API const char *vrml_version(void);

/* Frees what the library gave (error messages, vrml_world_get values,
 * vrml_world_warnings). */
VRML_API void vrml_free(void *p);

typedef struct vrml_world vrml_world;
typedef struct vrml_view vrml_view;

/* ---- Worlds ---- */

/* Opens a world from a file or URL (http, https, file, data), with its
 * Inlines read. NULL on failure, with *error set. Warnings (what the
 * world does that the runtime cannot, a missing texture) are kept for
 * vrml_world_warnings. */
VRML_API vrml_world *vrml_world_open(const char *file_or_url, char **error);
VRML_API void vrml_world_close(vrml_world *world);

/* Runs one tick of the event model at time t (seconds, >= 0 for the
 * first; greater than the last tick's), exactly as a tick of `vrml
 * trace`: the events queued by
 * vrml_world_send first, then the time-dependent nodes and sensors, each
 * cascade to its end. 0 on success, -1 when t is not after the last tick
 * (nothing runs). */
VRML_API int vrml_world_advance(vrml_world *world, double t);
/* The viewer's size in pixels, as `vrml trace --size` and `vrml snap
 * --size` give it (default 640x480): the pointer sensors and
 * VisibilitySensor see through it. Set it to the view's size before the
 * first tick for frames and events equal to snap's at that size. 0, or
 * -1 for a size outside 1 to 8192. */
VRML_API int vrml_world_set_size(vrml_world *world, int width, int height);

/* The time of the last tick; -1 before the first. */
VRML_API double vrml_world_time(const vrml_world *world);

/* Queues an event for the next tick, as a timeline `set` line does: into
 * the eventIn or exposedField "NODE.FIELD" ("Lamp.intensity",
 * "Lamp.set_intensity"), the value in the file syntax of the field's type
 * ("0.5", "1 0 0", "[ 0 0 1, 1 0 0 ]", "TRUE"). NODE is the node's label
 * as the trace prints it (its DEF name). 0 on success, -1 with *error
 * set. */
VRML_API int vrml_world_send(vrml_world *world, const char *node_field, const char *value, char **error);

/* The current value of an exposedField or eventOut (or field) "NODE.FIELD"
 * in the trace's value syntax; malloc'd, the caller frees it. NULL when
 * there is no such node or field. An eventOut never sent gives its
 * type's default. */
VRML_API char *vrml_world_get(vrml_world *world, const char *node_field);

/* fn is called for every routed event of every tick with the line
 * `vrml trace` prints for it (no newline), at the end of the tick that
 * delivered it, in order, and for those of Scripts' shutdown() in
 * vrml_world_close. NULL stops the calls (from inside fn too). fn must
 * not call vrml_world_advance or vrml_world_close. */
VRML_API void vrml_world_on_event(vrml_world *world, void (*fn)(void *user, const char *line), void *user);

/* The warnings given since the last call (the first call: since the
 * world was opened), in the diagnostics format, a line each, then what
 * the world's Scripts printed (print(), their errors); malloc'd (caller
 * frees); NULL when there are none. */
VRML_API char *vrml_world_warnings(vrml_world *world);

/* ---- Views ---- */

/* An offscreen renderer (OSMesa) of width x height pixels (1 to 8192 a
 * side). NULL on failure, with *error set. */
VRML_API vrml_view *vrml_view_new(int width, int height, char **error);
/* Renders the world as it stands (its bound Viewpoint, as the last tick
 * left it) into rgb: width*height*3 bytes, rows top to bottom; the same
 * bytes `vrml snap` writes for the same world and ticks at this size
 * (with vrml_world_set_size to it). 0 on success, -1 on failure or before
 * the world's first tick (warnings of the frame go to the world's). */
VRML_API int vrml_view_render(vrml_view *view, vrml_world *world, unsigned char *rgb);
VRML_API void vrml_view_free(vrml_view *view);

#ifdef __cplusplus
}
#endif

#endif
