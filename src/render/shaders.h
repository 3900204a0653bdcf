/* GLSL 330 sources. The fragment shader evaluates the lighting equations
 * of 4.14 per pixel, term by term as lighting.c does. */
#ifndef VRML_SHADERS_H
#define VRML_SHADERS_H

#define SHADER_MAX_LIGHTS 32 /* per shape; the issue asks for no limit below 8 */

#include <stddef.h>

/* The shape shaders' variants: a key of these bits, the fog kind
 * (FogKind) above them. A shader is the #version line, the variant's
 * #defines, lighting_functions for fragment shaders, then its source. */
enum {
    SHADER_LIT = 1,          /* a Material and triangles (4.14.3 lit) */
    SHADER_BATCHED = 2,      /* batch.h vertices */
    SHADER_VERTEX_COLOR = 4, /* a Color node */
    SHADER_TEXTURED = 8,
    SHADER_GBUFFER = 16,     /* writes the G-buffer (framebuffers.h) */
    SHADER_PEEL = 32,        /* behind the last layer (peel.h) */
    SHADER_PEEL_DEPTH = 64,  /* a layer's depth pass (peel.h) */
    SHADER_FOG_SHIFT = 7,
};
/* The #defines of a variant whose shapes have lights[0] directional,
 * lights[1] point and lights[2] spot lights. */
void shader_variant_defines(unsigned key, const int lights[3], char *buf, size_t n);

extern const char shape_vertex_shader[];
extern const char lighting_functions[];
extern const char shape_fragment_shader[];
extern const char full_screen_vertex_shader[]; /* the deferred and peel passes' */
extern const char deferred_fragment_shader[];
extern const char peel_composite_fragment_shader[];
extern const char peel_resolve_fragment_shader[];
extern const char background_vertex_shader[];
extern const char background_fragment_shader[];

#endif
