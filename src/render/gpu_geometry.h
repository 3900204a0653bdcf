/* Geometry on the GPU: a mesh for each geometry node drawn (built from the
 * node's fields, made again when they or its coord/normal/color/texCoord
 * nodes change), the batches the plan merges (batch.h), and for large
 * ones the culled index buffers of the last few views (cull.h). Meshes
 * are keyed by node_key, so a node of a new scene is never taken for one
 * of a freed scene; meshes and batches no frame drew are dropped when the
 * frame ends (but for meshes that could not be built). */
#ifndef VRML_GPU_GEOMETRY_H
#define VRML_GPU_GEOMETRY_H

#include "cull.h"
#include "gl.h"
#include "plan.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* The culled index buffers of a mesh or batch, one for each of the last
 * few views (a mesh USEd under several transforms has one each), kept
 * while the view is the same. A batch's view also keeps its indices on
 * the CPU, where each part's end among them, and which parts moved since
 * it was culled: only those are culled again (issue 15). */
#define CULLED_VIEWS 4
typedef struct {
    GLuint ebo;
    GLsizei count;
    uint64_t signature;
    bool valid;
    uint32_t *kept, *part_ends; /* batches only */
    unsigned char *dirty;
    bool any_dirty;
} CulledView;

typedef struct {
    CulledView views[CULLED_VIEWS];
    unsigned next; /* the one to make next */
} Culled;

typedef struct {
    MeshFacts facts;     /* first: a Draw points at it; facts.key is the
                            node_key of the geometry node */
    bool used;           /* drawn this frame (others are dropped) */
    bool failed;         /* it could not be built: kept so that it is not
                            tried every frame, only when the node changes */
    bool warned;         /* its failure was warned of: never again */
    GLuint vao, buffers[5];  /* 0 until drawn on its own, for one that may
                                be batched (gpu_mesh_on_gpu) */
    float *cpu_texcoords;    /* such a one's, till then */
    bool has_normals;
    Culled culled;
} GpuMesh;

/* Where a batch's part begins among its indices and vertices. */
typedef struct {
    uint32_t first_index, first_vertex;
} BatchRange;

typedef struct {
    uint64_t signature;
    uint64_t layout;       /* batch_layout: its parts' meshes in order */
    uint64_t *part_sigs;   /* batch_part_signature of each part */
    BatchRange *ranges;    /* nparts + 1 (the last: the totals); NULL when
                              the batch is culled whole */
    size_t nparts;
    bool used;
    GLuint vao, buffers[2];
    GLsizei index_count;
    float *positions; /* world space, and the indices: for culling */
    uint32_t *indices, vertex_count;
    Culled culled;
} GpuBatch;

typedef struct {
    GpuMesh *meshes;
    size_t nmeshes, meshes_cap;
    uint64_t *index_keys;  /* mesh key -> its slot, open addressing; */
    size_t *index_slots;   /* rebuilt when slots move */
    size_t index_cap;
    GpuBatch *batches;
    size_t nbatches, batches_cap;
    Fonts *fonts;          /* Text's glyphs (made at the first mesh) */
} GpuGeometry;

void gpu_geometry_init(GpuGeometry *g);
void gpu_geometry_free(GpuGeometry *g);
/* Drops every mesh and batch. */
void gpu_geometry_reset(GpuGeometry *g);

/* Marks everything unused: the frame begins. */
void gpu_geometry_begin_frame(GpuGeometry *g);
/* Drops what the frame did not use; false when out of memory. */
bool gpu_geometry_end_frame(GpuGeometry *g);

/* The slot of geometry node n's mesh, made when missing or out of date;
 * NO_INDEX when it cannot be built (warned of in diags once, at n's
 * statement in file). Slots stay valid for the frame; pointers into
 * g->meshes only until the next mesh is made. */
size_t gpu_mesh_for(GpuGeometry *g, const Node *n, DiagList *diags, const char *file);

/* Puts a mesh that waited (one that may be batched) into GL buffers,
 * from its CPU copies: before it is drawn on its own. */
void gpu_mesh_on_gpu(GpuMesh *gm);

/* The slot of the batch of draws[0 .. n), made again only when a part
 * changed; NO_INDEX when out of memory. */
size_t gpu_batch_for(GpuGeometry *g, const Draw *draws, size_t n);

/* The index buffer a triangle mesh or batch is drawn with, and its count:
 * the culled one when cull is set, made again when the view changed; the
 * whole one (*ebo and *n as given) otherwise or when memory runs out.
 * Adds the triangles culled to *culled. */
void gpu_culled_indices(Culled *c, bool cull, const CullView *view, const float *positions, uint32_t vertex_count,
                        const uint32_t *indices, GLsizei count, GLuint *ebo, GLsizei *n, size_t *culled);
/* The same for a batch (*ebo and *n: its whole index buffer unless
 * culled), the parts moved since a view was culled culled again. */
void gpu_culled_batch_indices(GpuBatch *b, bool cull, const CullView *view, GLuint *ebo, GLsizei *n,
                              size_t *culled);

#endif
