/* The frame plan: what the renderer will draw and in what order, worked
 * out on the CPU (no GL, so it is unit-tested on its own):
 *   - the order: opaque shapes in scene order, then transparent ones
 *     farthest box centre first (the order peel.h falls back to);
 *   - runs of small opaque or transparent lit shapes that share their
 *     lights, culling and winding, each merged into one draw (batch.h);
 *   - the sets of lights of the opaque lit draws (the same DirectionalLights
 *     in scope, 4.6.6), for the deferred pass;
 *   - the far plane when visibilityLimit is 0: beyond every drawn box. */
#ifndef VRML_PLAN_H
#define VRML_PLAN_H

#include "../nodes/mesh.h"
#include "../nodes/scene_walk.h"
#include "batch.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* What the plan needs to know of a mesh (gpu_geometry.h keeps one per
 * geometry node). */
typedef struct {
    uint64_t key;                       /* node_key of the geometry node */
    MeshPrimitive primitive;
    bool solid, has_colors, has_normals;
    float bbox_min[3], bbox_max[3];
    uint32_t index_count;
    uint32_t signature;                 /* changes when the mesh does */
    float *cpu_positions, *cpu_normals; /* triangle meshes keep a CPU copy */
    uint32_t *cpu_indices;              /* for culling (normals: small ones, */
    uint32_t cpu_vertices;              /* for batching) */
} MeshFacts;

/* Batches and textures are named by their index in the renderer's
 * caches, which may grow while a frame's draws are made. */
#define NO_INDEX SIZE_MAX

typedef struct {
    const DrawItem *item;
    const MeshFacts *mesh;
    double depth;      /* view-space distance of the bbox centre */
    size_t order;      /* scene order, the tie-break */
    bool transparent;
    size_t texture;    /* in the texture cache, or NO_INDEX */
} Draw;

/* One draw call: a shape, or a batch of draws[first .. first + count). */
typedef struct {
    size_t first, count;
    size_t batch, texture; /* in the caches, or NO_INDEX */
    unsigned key;          /* its forward variant (shaders.h) */
    bool transparent;
    int light_set;         /* 1 ..: drawn into the G-buffer; 0: forward */
} Drawable;

/* Whether two shapes of a frame have the same DirectionalLights in scope
 * (4.6.6), so the same lights. */
bool plan_same_scope(const Frame *f, const DrawItem *a, const DrawItem *b);

/* Sets each draw's depth and order (its place in draws) and sorts them. */
void plan_order(const Frame *f, Draw *draws, size_t n);

/* How many draws from draws[k] go into one batch (1: none): batchable ones
 * (lit triangles without texture or Color, small enough to keep a CPU
 * copy) in a row with the same pass, culling, winding and lights, up to
 * BATCH_MAX_VERTICES. */
size_t plan_batch_run(const Frame *f, const Draw *draws, size_t n, size_t k);
/* The batch.h part of a batchable draw. */
void plan_batch_part(const Draw *d, BatchPart *b);

/* Gives each opaque lit drawable the number of its set of lights:
 * sets[k - 1] is a shape of set k. Past max_sets sets, shapes are drawn
 * forward (0). Returns the number of sets. */
int plan_light_sets(const Frame *f, const Draw *draws, Drawable *drs, size_t nd, const DrawItem **sets,
                    int max_sets);

/* The far plane when visibilityLimit is 0: beyond every drawn box. */
double plan_far_plane(const Frame *f, const Draw *draws, size_t n, double near);

#endif
