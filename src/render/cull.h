/* Triangles that cannot produce a fragment, dropped on the CPU before GL
 * sees them. llvmpipe runs the vertex shader, clipping and triangle setup
 * on one thread, about 100 ns a triangle, so a dense mesh (a CAD export
 * with more triangles than pixels) or thousands of small shapes spend
 * most of a frame on triangles that face away, lie outside the view, or
 * cover no pixel centre. Each test is conservative: a triangle near any
 * limit (an edge-on face, a bounding box just short of a pixel centre, a
 * vertex at or behind the eye) is kept for GL to decide, so the pixels
 * are the same with and without culling. It assumes one sample a pixel,
 * at its centre: how the renderer draws (--aa renders larger, still one
 * sample a pixel). */
#ifndef VRML_CULL_H
#define VRML_CULL_H

#include "../nodes/matrix.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* The transforms as the shader applies them (model, then view and
 * projection, each a float product), so that their rounding is bounded
 * as it happens: a large translation the view cancels costs precision. */
typedef struct {
    Mat4 model;           /* object to world */
    Mat4 view_projection; /* world to clip coordinates */
    int width, height; /* the viewport, from (0, 0) */
    bool cull_back;    /* glEnable(GL_CULL_FACE), glCullFace(GL_BACK) */
    bool front_cw;     /* glFrontFace(GL_CW) */
} CullView;

/* A digest of a view: the same digest, the same result. */
uint64_t cull_view_signature(const CullView *v);

/* Writes to out (room for index_count indices) the index triples of the
 * triangles that may produce a fragment, in their order; returns how many
 * indices it wrote, or SIZE_MAX when out of memory. The triangles use
 * the vertex_count vertices from first_vertex (only those are
 * projected); an index outside them keeps its triangle (GL's to judge).
 * Each triangle is judged on its own, so culling a list in pieces keeps
 * what culling it whole does. */
size_t cull_triangles(const CullView *v, const float *positions, uint32_t first_vertex, uint32_t vertex_count,
                      const uint32_t *indices, size_t index_count, uint32_t *out);

#endif
