/* OSMesa offscreen context. */
#include "context.h"

#include "gl.h"

#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

struct OffscreenContext {
    OSMesaContext ctx;
    unsigned char *pixels;
    int width, height;
};

static GLADapiproc load(const char *name) { return (GLADapiproc)OSMesaGetProcAddress(name); }

OffscreenContext *offscreen_new(int width, int height, DiagList *diags)
{
    OffscreenContext *c = calloc(1, sizeof *c);
    if (!c) {
        diag_add(diags, DIAG_ERROR, "(OSMesa)", 0, 0, "out of memory");
        return NULL;
    }
    const int attribs[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0 };
    c->ctx = OSMesaCreateContextAttribs(attribs, NULL);
    c->pixels = malloc((size_t)width * (size_t)height * 4);
    c->width = width;
    c->height = height;
    if (!c->ctx || !c->pixels) {
        diag_add(diags, DIAG_ERROR, "(OSMesa)", 0, 0, "cannot create an OSMesa GL 3.3 core context");
        offscreen_free(c);
        return NULL;
    }
    if (!OSMesaMakeCurrent(c->ctx, c->pixels, GL_UNSIGNED_BYTE, width, height) || !gladLoadGL(load)) {
        diag_add(diags, DIAG_ERROR, "(OSMesa)", 0, 0, "cannot make the OSMesa context current or load GL");
        offscreen_free(c);
        return NULL;
    }
    return c;
}

void offscreen_free(OffscreenContext *c)
{
    if (!c)
        return;
    if (c->ctx)
        OSMesaDestroyContext(c->ctx);
    free(c->pixels);
    free(c);
}

bool offscreen_make_current(OffscreenContext *c)
{
    return OSMesaMakeCurrent(c->ctx, c->pixels, GL_UNSIGNED_BYTE, c->width, c->height);
}

const unsigned char *offscreen_pixels(const OffscreenContext *c) { return c->pixels; }
