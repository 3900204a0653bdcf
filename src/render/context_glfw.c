/* The GLFW window and its GL 3.3 core context (window.h). */
#include "window.h"

#include "gl.h"

#define GLFW_INCLUDE_NONE /* glad gives the GL declarations */
#include <GLFW/glfw3.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct Window {
    GLFWwindow *glfw;
    WindowEvent queue[WINDOW_QUEUE_MAX]; /* a ring: head is the oldest */
    size_t head, count;
    char renderer[256];
};

/* GLFW's cursor positions are in screen coordinates; GL draws in
 * framebuffer pixels, which differ on scaled displays. */
static void to_pixels(GLFWwindow *g, double *x, double *y)
{
    int ww, wh, fw, fh;
    glfwGetWindowSize(g, &ww, &wh);
    glfwGetFramebufferSize(g, &fw, &fh);
    if (ww > 0 && wh > 0) {
        *x *= (double)fw / ww;
        *y *= (double)fh / wh;
    }
}

static void push(Window *win, const WindowEvent *ev)
{
    if (ev->kind == WINDOW_EVENT_MOTION && win->count > 0) {
        WindowEvent *last = &win->queue[(win->head + win->count - 1) % WINDOW_QUEUE_MAX];
        if (last->kind == WINDOW_EVENT_MOTION) {
            *last = *ev;
            return;
        }
    }
    if (win->count == WINDOW_QUEUE_MAX) { /* drop the oldest */
        win->head = (win->head + 1) % WINDOW_QUEUE_MAX;
        win->count--;
    }
    win->queue[(win->head + win->count) % WINDOW_QUEUE_MAX] = *ev;
    win->count++;
}

static WindowKey key_of(int key)
{
    switch (key) {
    case GLFW_KEY_UP: return WINDOW_KEY_UP;
    case GLFW_KEY_DOWN: return WINDOW_KEY_DOWN;
    case GLFW_KEY_LEFT: return WINDOW_KEY_LEFT;
    case GLFW_KEY_RIGHT: return WINDOW_KEY_RIGHT;
    case GLFW_KEY_W: return WINDOW_KEY_W;
    case GLFW_KEY_A: return WINDOW_KEY_A;
    case GLFW_KEY_S: return WINDOW_KEY_S;
    case GLFW_KEY_D: return WINDOW_KEY_D;
    case GLFW_KEY_PAGE_UP: return WINDOW_KEY_PAGE_UP;
    case GLFW_KEY_PAGE_DOWN: return WINDOW_KEY_PAGE_DOWN;
    case GLFW_KEY_HOME: return WINDOW_KEY_HOME;
    case GLFW_KEY_H: return WINDOW_KEY_H;
    case GLFW_KEY_F12: return WINDOW_KEY_F12;
    case GLFW_KEY_ESCAPE: return WINDOW_KEY_ESCAPE;
    case GLFW_KEY_Q: return WINDOW_KEY_Q;
    default: return WINDOW_KEY_OTHER;
    }
}

static void on_key(GLFWwindow *g, int key, int scancode, int action, int mods)
{
    (void)scancode;
    (void)mods;
    if (action == GLFW_REPEAT) /* the player times held keys itself */
        return;
    Window *win = glfwGetWindowUserPointer(g);
    WindowEvent ev = { .kind = WINDOW_EVENT_KEY, .down = action == GLFW_PRESS, .key = key_of(key) };
    window_pointer(win, &ev.x, &ev.y);
    push(win, &ev);
}

static void on_button(GLFWwindow *g, int button, int action, int mods)
{
    (void)mods;
    Window *win = glfwGetWindowUserPointer(g);
    WindowEvent ev = { .kind = WINDOW_EVENT_BUTTON, .down = action == GLFW_PRESS, .button = button - GLFW_MOUSE_BUTTON_1 };
    window_pointer(win, &ev.x, &ev.y);
    push(win, &ev);
}

static void on_motion(GLFWwindow *g, double x, double y)
{
    Window *win = glfwGetWindowUserPointer(g);
    WindowEvent ev = { .kind = WINDOW_EVENT_MOTION, .x = x, .y = y };
    to_pixels(g, &ev.x, &ev.y);
    push(win, &ev);
}

static void say_glfw_error(const char *what, char *err, size_t errn)
{
    const char *why = NULL;
    glfwGetError(&why);
    snprintf(err, errn, "%s%s%s", what, why ? ": " : "", why ? why : "");
}

Window *window_open(int width, int height, bool resizable, const char *title, char *err, size_t errn)
{
    Window *win = calloc(1, sizeof *win);
    if (!win) {
        snprintf(err, errn, "out of memory");
        return NULL;
    }
    if (!glfwInit()) {
        say_glfw_error("GLFW cannot start", err, errn);
        free(win);
        return NULL;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 8);
    glfwWindowHint(GLFW_SAMPLES, 0);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
    glfwWindowHint(GLFW_RESIZABLE, resizable ? GLFW_TRUE : GLFW_FALSE);
    win->glfw = glfwCreateWindow(width, height, title, NULL, NULL);
    if (!win->glfw) {
        say_glfw_error("no GL 3.3 core window", err, errn);
        glfwTerminate();
        free(win);
        return NULL;
    }
    glfwMakeContextCurrent(win->glfw);
    int version = gladLoadGL(glfwGetProcAddress);
    if (!version || GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
        snprintf(err, errn, "cannot load GL 3.3 core functions");
        window_close(win);
        return NULL;
    }
    const GLubyte *name = glGetString(GL_RENDERER);
    snprintf(win->renderer, sizeof win->renderer, "%s", name ? (const char *)name : "?");
    glfwSetWindowUserPointer(win->glfw, win);
    glfwSetKeyCallback(win->glfw, on_key);
    glfwSetMouseButtonCallback(win->glfw, on_button);
    glfwSetCursorPosCallback(win->glfw, on_motion);
    return win;
}

void window_close(Window *win)
{
    if (!win)
        return;
    if (win->glfw)
        glfwDestroyWindow(win->glfw);
    glfwTerminate();
    free(win);
}

void window_set_title(Window *win, const char *title) { glfwSetWindowTitle(win->glfw, title); }

void window_set_swap_interval(Window *win, int interval)
{
    (void)win; /* the current context's: the window's */
    glfwSwapInterval(interval);
}

void window_framebuffer_size(const Window *win, int *width, int *height)
{
    glfwGetFramebufferSize(win->glfw, width, height);
}

void window_poll(Window *win)
{
    (void)win;
    glfwPollEvents();
}

bool window_next_event(Window *win, WindowEvent *ev)
{
    if (win->count == 0)
        return false;
    *ev = win->queue[win->head];
    win->head = (win->head + 1) % WINDOW_QUEUE_MAX;
    win->count--;
    return true;
}

void window_pointer(const Window *win, double *x, double *y)
{
    glfwGetCursorPos(win->glfw, x, y);
    to_pixels(win->glfw, x, y);
}

bool window_should_close(const Window *win) { return glfwWindowShouldClose(win->glfw); }

void window_swap(Window *win) { glfwSwapBuffers(win->glfw); }

const char *window_gl_renderer(const Window *win) { return win->renderer; }
