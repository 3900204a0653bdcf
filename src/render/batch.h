/* Batching: many small lit shapes that share their lights and culling
 * (and are all opaque or all transparent) become one draw. Their vertices are moved to world space on the CPU and
 * carry their Material, so one draw call serves thousands of Shapes (in
 * llvmpipe a draw call costs about 10 us, more than a small mesh). */
#ifndef VRML_BATCH_H
#define VRML_BATCH_H

#include "../nodes/matrix.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define BATCH_FLOATS 18 /* position 3, normal 3, diffuse 3, specular 3,
                           emissive 3, ambientIntensity, shininess,
                           transparency */
#define BATCH_MAX_MESH_VERTICES 4096 /* bigger meshes draw on their own */
#define BATCH_MAX_VERTICES (1u << 20)  /* one batch's buffer: 76 MiB at most */

typedef struct {
    const float *positions, *normals; /* object space; normals may be NULL */
    const uint32_t *indices;
    uint32_t vertex_count, index_count;
    uint64_t mesh_key;                /* node_key of its geometry node */
    uint32_t mesh_signature;          /* changes when the mesh does */
    Mat4 model;
    float diffuse[3], specular[3], emissive[3];
    float ambient_intensity, shininess, transparency;
} BatchPart;

/* A digest of everything one part's merged vertices depend on; of the
 * whole batch, from its parts' (each part is hashed once a frame); and of
 * what the index list depends on: the parts' meshes in order (two batches
 * of one layout differ only in their parts' vertices, which
 * batch_write_part writes again in place). */
uint64_t batch_part_signature(const BatchPart *part);
uint64_t batch_signature(const uint64_t *part_signatures, size_t n);
uint64_t batch_layout(const BatchPart *parts, size_t n);
/* The merged batch's vertices and indices; false past 32 bits. */
bool batch_size(const BatchPart *parts, size_t n, uint32_t *vertices, uint32_t *indices);
/* Writes the merged vertices (BATCH_FLOATS each, world space) and
 * indices into arrays of batch_size's sizes. */
void batch_merge(const BatchPart *parts, size_t n, float *vertices, uint32_t *indices);
/* The part's vertex_count vertices, BATCH_FLOATS each, as batch_merge
 * writes them. */
void batch_write_part(const BatchPart *part, float *out);

#endif
