/* The framebuffers the renderer draws into, before it copies the frame to
 * the context's own (OSMesa's buffer, a window). Drawing into our own
 * buffers makes the pixels independent of how a context stores its
 * buffer (Mesa flips rows for some, which moves the fill convention), and
 * gives deferred lighting what it needs:
 *
 * Opaque lit shapes can write the inputs of the lighting equations
 * (world position, normal, od, specular, emissive, ambientIntensity,
 * shininess) into a G-buffer; one full-screen pass per set of lights then
 * evaluates 4.14 once a pixel. llvmpipe shades every 2x2 quad a triangle
 * touches, so a frame of tiny triangles (a dense CAD mesh, thousands of
 * small shapes) would otherwise light each pixel many times over. The
 * G-buffer holds the float values the forward shader would light, so
 * both give the same pixels. */
#ifndef VRML_FRAMEBUFFERS_H
#define VRML_FRAMEBUFFERS_H

#include "gl.h"

#include <stdbool.h>

#define GBUFFER_TARGETS 5     /* RGBA32F: position, normal, od, specular, emissive */
#define GBUFFER_MAX_SETS 255  /* sets of lights, told apart by the stencil */

/* colour_fbo: the colour and the depth-stencil. gbuffer_fbo: the same
 * colour (attachment 0, for the shapes drawn forward in the same pass,
 * so the depth order stays the scene's) and the targets (1 ..). */
typedef struct {
    int width, height;
    GLuint colour, depth_stencil; /* renderbuffers */
    GLuint colour_fbo;
    GLuint gbuffer_fbo;           /* 0 until a frame defers */
    GLuint targets[GBUFFER_TARGETS];
    bool gbuffer_failed;          /* at this size: not tried again */
    int failed_width, failed_height; /* the size colour_fbo could not have */
} Framebuffers;

/* Makes colour_fbo width x height (keeping it when it is, dropping the
 * G-buffer when not); false when GL cannot, with nothing allocated and
 * GL's error taken, and at once for a size that failed before. */
bool framebuffers_size(Framebuffers *fb, int width, int height);
/* Adds the G-buffer at the current size; false when GL cannot (the same
 * way). */
bool framebuffers_gbuffer(Framebuffers *fb);
void framebuffers_release(Framebuffers *fb);
/* Takes the errors a failed allocation left (GL_OUT_OF_MEMORY), which
 * would fail the frame that goes on without those buffers. */
void framebuffers_take_errors(void);

#endif
