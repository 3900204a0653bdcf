/* The player's GL context: a window (GLFW over GLX) with a GL 3.3 core
 * context, the GL functions loaded through glad (glfwGetProcAddress),
 * beside the headless OSMesa one (context.h). A program that links this
 * never links OSMesa (DESIGN 7: OSMesa and libGL in one process give
 * black frames).
 *
 * Input arrives through window_poll into a small queue of WindowEvents,
 * in the order the window system gave it; consecutive pointer motions
 * are merged into the last one. The window's state reaches GLFW's
 * callbacks through the window's user pointer: nothing here is global
 * but what GLFW itself keeps (glfwInit, one window a process). */
#ifndef VRML_WINDOW_H
#define VRML_WINDOW_H

#include <stdbool.h>
#include <stddef.h>

typedef struct Window Window;

/* The keys the player uses (physical positions, US layout names);
 * WINDOW_KEY_OTHER for the rest. */
typedef enum {
    WINDOW_KEY_OTHER,
    WINDOW_KEY_UP, WINDOW_KEY_DOWN, WINDOW_KEY_LEFT, WINDOW_KEY_RIGHT,
    WINDOW_KEY_W, WINDOW_KEY_A, WINDOW_KEY_S, WINDOW_KEY_D,
    WINDOW_KEY_PAGE_UP, WINDOW_KEY_PAGE_DOWN, WINDOW_KEY_HOME, WINDOW_KEY_H,
    WINDOW_KEY_F12, WINDOW_KEY_ESCAPE, WINDOW_KEY_Q,
    WINDOW_KEY_COUNT
} WindowKey;

typedef enum {
    WINDOW_EVENT_MOTION,  /* the pointer moved to x, y */
    WINDOW_EVENT_BUTTON,  /* button (0 the primary) down or up, at x, y */
    WINDOW_EVENT_KEY      /* key down (first press) or up; repeats are not events */
} WindowEventKind;

typedef struct {
    WindowEventKind kind;
    bool down;
    int button;
    WindowKey key;
    double x, y;          /* framebuffer pixels, (0, 0) the top-left corner */
} WindowEvent;

#define WINDOW_QUEUE_MAX 256 /* past it the oldest events are dropped */

/* Opens a window of width x height pixels titled title, with a GL 3.3
 * core context made current and GL loaded; resizable or not. NULL with a
 * message in err (no display, no GL 3.3) when it cannot. */
Window *window_open(int width, int height, bool resizable, const char *title, char *err, size_t errn);
/* Closes the window and lets GLFW go; NULL does nothing. */
void window_close(Window *win);

void window_set_title(Window *win, const char *title);
/* 1: wait for the display's refresh at each swap; 0: do not. */
void window_set_swap_interval(Window *win, int interval);
/* The framebuffer's size in pixels, what GL draws into. */
void window_framebuffer_size(const Window *win, int *width, int *height);
/* Takes the window system's events into the queue, without waiting. */
void window_poll(Window *win);
/* The next queued event, in order; false when there is none. */
bool window_next_event(Window *win, WindowEvent *ev);
/* The pointer now, in framebuffer pixels. */
void window_pointer(const Window *win, double *x, double *y);
/* The user asked the window to close (its close button). */
bool window_should_close(const Window *win);
/* Shows what was drawn into framebuffer 0. */
void window_swap(Window *win);
/* The GL renderer's name (GL_RENDERER), for benchmarks. */
const char *window_gl_renderer(const Window *win);

#endif
