/* Transparent surfaces blended in true depth order per pixel, by depth
 * peeling: sorting whole shapes by the depth of their box centre lets a
 * farther surface paint over a nearer one wherever shapes interleave
 * (a sphere inside a box, a surface folding toward the viewer), and the
 * result depends on how the surfaces are cut into nodes.
 *
 * Layer k holds, at each pixel, the nearest transparent fragment that
 * lies behind layer k - 1 and not behind the opaque surfaces. Each layer
 * draws the transparent shapes twice:
 *   1. depth (SHADER_PEEL_DEPTH, no lighting): fragments behind the
 *      opaque depth, not behind layer k - 1, or of alpha 0 are discarded;
 *      the depth test keeps the nearest of the others, whose
 *      gl_FragCoord.z is written too (so the next layer knows the same
 *      fragment exactly, without the depth buffer's rounding);
 *   2. colour (the shape's usual variant), depth test EQUAL: only that
 *      fragment is lit, once a pixel; the stencil marks the pixels that
 *      have a layer k, and only those are drawn in layer k + 1 and
 *      composited (llvmpipe tests depth and stencil before the shader
 *      runs).
 * The layers are composited front to back into a float accumulation
 * buffer, colour premultiplied by alpha and the product of the
 * (1 - alpha) of the layers above:
 *     accum.rgb += accum.a * alpha * colour;  accum.a *= 1 - alpha;
 * Peeling stops at the first empty layer, or after the renderer's bound on
 * layers; the fragments behind the last layer (depth test GREATER against
 * its depth, SHADER_PEEL discarding those behind the opaque surfaces) are
 * then blended over the opaque colour in shape order (farthest box centre
 * first), as without peeling, in its 8 bits. The frame is accum.rgb +
 * accum.a * that colour: the layers are composited in float, rounded once
 * into the frame.
 *
 * Fully transparent fragments (alpha 0) change nothing and are not given
 * a layer. Two transparent fragments at the same depth in one pixel are
 * one layer: the later drawn shows. */
#ifndef VRML_PEEL_H
#define VRML_PEEL_H

#include "gl.h"

#include <stdbool.h>

#define PEEL_OPAQUE_UNIT 6 /* texture units: the opaque depth, */
#define PEEL_Z_UNIT 7      /* the previous layer's gl_FragCoord.z */

typedef struct {
    int width, height;
    GLuint opaque, opaque_fbo; /* a copy of the opaque depth (texture) */
    GLuint depth;              /* renderbuffer: a layer's depth test, stencil */
    GLuint colour;             /* RGBA32F: a layer's fragments, not premultiplied */
    GLuint z[2];               /* R32F: layer k's gl_FragCoord.z in z[k % 2] */
    GLuint layer_fbo[2];       /* colour, z[k % 2], depth */
    GLuint accum, accum_fbo;   /* RGBA32F: the layers so far */
    GLuint under, under_fbo;   /* RGBA8: a copy of the colour under the layers */
    GLuint behind_fbo;         /* the frame's colour with depth */
    GLuint query;
    GLuint vao;                /* empty, for the full-screen passes */
    GLuint composite, resolve; /* programs, from the renderer */
    bool programs_failed;      /* to link: not tried again */
    bool failed;               /* at this size: not tried again */
} Peel;

/* Makes the buffers width x height (keeping them when they are); false
 * when GL cannot, with nothing allocated and GL's error taken. Leaves
 * framebuffer 0 bound. */
bool peel_size(Peel *p, int width, int height);
void peel_release(Peel *p); /* the buffers; the programs stay */

/* Starts peeling over the opaque surfaces of colour_fbo: no layer yet;
 * their depth is copied and bound on PEEL_OPAQUE_UNIT. */
void peel_begin(Peel *p, GLuint colour_fbo);
/* Layer k's depth pass: binds its framebuffer, cleared, the depth of
 * layer k - 1 on PEEL_Z_UNIT, writes to its z only, the depth test LEQUAL
 * with writes, only where layer k - 1 was; counts the fragments kept. */
void peel_layer_depth(Peel *p, int k);
/* Layer k's colour pass: false when the depth pass kept nothing (peeling
 * is done); else writes to its colour only, depth test EQUAL, no depth
 * writes, and marks its pixels. */
bool peel_layer_colour(Peel *p, int k);
/* Composites layer k under the layers before it. */
void peel_layer_end(Peel *p, int k);
/* For what lies behind the last layer: binds the frame's colour
 * renderbuffer colour_rb (attached anew: the frame's buffers may have been
 * made again since) with that layer's depth, depth test GREATER without
 * writes. */
void peel_behind(Peel *p, GLuint colour_rb);
/* colour_fbo's colour becomes accum.rgb + accum.a * colour; leaves
 * colour_fbo bound, the peel units unbound, blending off, the depth test
 * on with writes. */
void peel_resolve(Peel *p, GLuint colour_fbo);

#endif
