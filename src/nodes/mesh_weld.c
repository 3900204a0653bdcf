/* Welding: vertices whose attributes are bit for bit the same become one.
 * The builders emit a vertex per face corner; on a smooth surface most of
 * those are equal, and the GPU (llvmpipe here) pays per vertex. The first
 * occurrence is kept, so the result is the same on every run. */
#include "mesh.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const Mesh *m;
    int floats;       /* floats per vertex over all attributes */
} Layout;

static void vertex_key(const Mesh *m, uint32_t v, float *key)
{
    int k = 0;
    memcpy(key + k, m->positions + 3 * (size_t)v, 3 * sizeof(float)), k += 3;
    if (m->normals)
        memcpy(key + k, m->normals + 3 * (size_t)v, 3 * sizeof(float)), k += 3;
    if (m->colors)
        memcpy(key + k, m->colors + 3 * (size_t)v, 3 * sizeof(float)), k += 3;
    if (m->texcoords)
        memcpy(key + k, m->texcoords + 2 * (size_t)v, 2 * sizeof(float));
}

static uint64_t hash_key(const float *key, int n)
{
    uint64_t h = 1469598103934665603ull;
    const unsigned char *p = (const unsigned char *)key;
    for (size_t k = 0; k < (size_t)n * sizeof(float); k++)
        h = (h ^ p[k]) * 1099511628211ull;
    return h;
}

static void move_vertex(Mesh *m, uint32_t from, uint32_t to)
{
    memmove(m->positions + 3 * (size_t)to, m->positions + 3 * (size_t)from, 3 * sizeof(float));
    if (m->normals)
        memmove(m->normals + 3 * (size_t)to, m->normals + 3 * (size_t)from, 3 * sizeof(float));
    if (m->colors)
        memmove(m->colors + 3 * (size_t)to, m->colors + 3 * (size_t)from, 3 * sizeof(float));
    if (m->texcoords)
        memmove(m->texcoords + 2 * (size_t)to, m->texcoords + 2 * (size_t)from, 2 * sizeof(float));
}

void mesh_weld(Mesh *m)
{
    uint32_t n = m->vertex_count;
    if (n < 2)
        return;
    int floats = 3 + (m->normals ? 3 : 0) + (m->colors ? 3 : 0) + (m->texcoords ? 2 : 0);
    size_t cap = 1;
    while (cap < (size_t)n * 2)
        cap *= 2;
    uint32_t *table = malloc(cap * sizeof *table);    /* new index + 1, 0 empty */
    uint32_t *remap = malloc((size_t)n * sizeof *remap);
    if (!table || !remap) {
        free(table);
        free(remap);
        return; /* unwelded is still right */
    }
    memset(table, 0, cap * sizeof *table);
    float key[11], other[11];
    uint32_t kept = 0;
    for (uint32_t v = 0; v < n; v++) {
        vertex_key(m, v, key);
        size_t slot = (size_t)hash_key(key, floats) & (cap - 1);
        for (;;) {
            if (!table[slot]) {
                /* new: moves down to its place among the kept ones */
                move_vertex(m, v, kept);
                table[slot] = kept + 1;
                remap[v] = kept++;
                break;
            }
            vertex_key(m, table[slot] - 1, other);
            if (memcmp(key, other, (size_t)floats * sizeof(float)) == 0) {
                remap[v] = table[slot] - 1;
                break;
            }
            slot = (slot + 1) & (cap - 1);
        }
    }
    for (uint32_t k = 0; k < m->index_count; k++)
        m->indices[k] = remap[m->indices[k]];
    m->vertex_count = kept;
    free(table);
    free(remap);
}
