/* The growing mesh the builders append vertices and indices to
 * (mesh.h). */
#include "mesh.h"

#include "../core/alloc.h"

#include <stdlib.h>
#include <string.h>

void mesh_builder_init(MeshBuilder *b, bool normals, bool colors, bool texcoords)
{
    memset(b, 0, sizeof *b);
    b->with_normals = normals;
    b->with_colors = colors;
    b->with_texcoords = texcoords;
}

/* Room for one more vertex in every chosen array (they share a cap). */
static bool grow_vertices(MeshBuilder *b)
{
    size_t need = (size_t)b->vertex_count + 1, c;
    if (need > MESH_MAX_VERTICES)
        return false;
    c = b->vertex_cap;
    if (!grow_to(&b->positions, &c, need, 3 * sizeof(float), 64))
        return false;
    c = b->vertex_cap;
    if (b->with_normals && !grow_to(&b->normals, &c, need, 3 * sizeof(float), 64))
        return false;
    c = b->vertex_cap;
    if (b->with_colors && !grow_to(&b->colors, &c, need, 3 * sizeof(float), 64))
        return false;
    c = b->vertex_cap;
    if (b->with_texcoords && !grow_to(&b->texcoords, &c, need, 2 * sizeof(float), 64))
        return false;
    b->vertex_cap = c;
    return true;
}

bool mesh_builder_reserve(MeshBuilder *b, size_t vertices, size_t indices)
{
    if (b->failed || vertices > MESH_MAX_VERTICES || indices > UINT32_MAX) {
        b->failed = true;
        return false;
    }
    size_t c = b->vertex_cap;
    bool ok = grow_to(&b->positions, &c, vertices, 3 * sizeof(float), 64);
    c = b->vertex_cap;
    ok = ok && (!b->with_normals || grow_to(&b->normals, &c, vertices, 3 * sizeof(float), 64));
    c = b->vertex_cap;
    ok = ok && (!b->with_colors || grow_to(&b->colors, &c, vertices, 3 * sizeof(float), 64));
    c = b->vertex_cap;
    ok = ok && (!b->with_texcoords || grow_to(&b->texcoords, &c, vertices, 2 * sizeof(float), 64));
    if (ok)
        b->vertex_cap = c;
    ok = ok && GROW(b->indices, b->index_cap, indices, 64);
    b->failed = !ok;
    return ok;
}

uint32_t mesh_builder_vertex(MeshBuilder *b, const float p[3], const float n[3],
                             const float c[3], const float tc[2])
{
    if (b->failed || !grow_vertices(b)) {
        b->failed = true;
        return 0;
    }
    uint32_t v = b->vertex_count++;
    memcpy(b->positions + 3 * (size_t)v, p, 3 * sizeof(float));
    if (b->with_normals)
        memcpy(b->normals + 3 * (size_t)v, n, 3 * sizeof(float));
    if (b->with_colors)
        memcpy(b->colors + 3 * (size_t)v, c, 3 * sizeof(float));
    if (b->with_texcoords)
        memcpy(b->texcoords + 2 * (size_t)v, tc, 2 * sizeof(float));
    return v;
}

void mesh_builder_index(MeshBuilder *b, uint32_t i)
{
    if (b->failed || b->index_count == UINT32_MAX || !GROW(b->indices, b->index_cap, (size_t)b->index_count + 1, 64)) {
        b->failed = true;
        return;
    }
    b->indices[b->index_count++] = i;
}

void mesh_builder_triangle(MeshBuilder *b, uint32_t i, uint32_t j, uint32_t k)
{
    mesh_builder_index(b, i);
    mesh_builder_index(b, j);
    mesh_builder_index(b, k);
}

void mesh_builder_discard(MeshBuilder *b)
{
    free(b->positions);
    free(b->normals);
    free(b->colors);
    free(b->texcoords);
    free(b->indices);
    memset(b, 0, sizeof *b);
}

bool mesh_builder_finish(MeshBuilder *b, MeshPrimitive primitive, bool solid, bool ccw,
                         bool lit_allowed, Mesh *out)
{
    memset(out, 0, sizeof *out);
    if (b->failed) {
        mesh_builder_discard(b);
        return false;
    }
    out->primitive = primitive;
    out->positions = b->positions;
    out->normals = b->with_normals ? b->normals : NULL;
    out->colors = b->with_colors ? b->colors : NULL;
    out->texcoords = b->with_texcoords ? b->texcoords : NULL;
    out->vertex_count = b->vertex_count;
    out->indices = b->indices;
    out->index_count = b->index_count;
    out->solid = solid;
    out->ccw = ccw;
    out->lit_allowed = lit_allowed;
    for (uint32_t v = 0; v < b->vertex_count; v++)
        for (int d = 0; d < 3; d++) {
            float x = b->positions[3 * (size_t)v + d];
            if (v == 0 || x < out->bbox_min[d])
                out->bbox_min[d] = x;
            if (v == 0 || x > out->bbox_max[d])
                out->bbox_max[d] = x;
        }
    memset(b, 0, sizeof *b); /* the arrays now belong to out */
    return true;
}
