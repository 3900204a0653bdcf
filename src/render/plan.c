/* The frame plan (plan.h). */
#include "plan.h"

#include "../nodes/catalog.h"
#include "shaders.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

bool plan_same_scope(const Frame *f, const DrawItem *a, const DrawItem *b)
{
    return a->scope_count == b->scope_count &&
           (a->scope_count == 0 || memcmp(f->scope_ids + a->scope_first, f->scope_ids + b->scope_first,
                                          a->scope_count * sizeof *f->scope_ids) == 0);
}

/* Opaque shapes in scene order, then transparent ones farthest first; a
 * total order, so the result does not depend on qsort's stability. */
static int back_to_front(const void *a, const void *b)
{
    const Draw *x = a, *y = b;
    if (x->transparent != y->transparent)
        return x->transparent ? 1 : -1;
    if (x->transparent && x->depth != y->depth)
        return x->depth < y->depth ? 1 : -1;
    return (x->order > y->order) - (x->order < y->order);
}

void plan_order(const Frame *f, Draw *draws, size_t n)
{
    for (size_t k = 0; k < n; k++) {
        const MeshFacts *m = draws[k].mesh;
        double c[3] = { (m->bbox_min[0] + m->bbox_max[0]) / 2, (m->bbox_min[1] + m->bbox_max[1]) / 2,
                        (m->bbox_min[2] + m->bbox_max[2]) / 2 }, w[3], e[3];
        mat4_point(&draws[k].item->model, c, w);
        mat4_point(&f->view, w, e);
        draws[k].depth = -e[2];
        draws[k].order = k;
    }
    qsort(draws, n, sizeof *draws, back_to_front);
}

static bool batchable(const Draw *d)
{
    const MeshFacts *m = d->mesh;
    const Node *app = d->item->appearance;
    if (!m->cpu_positions || m->cpu_vertices > BATCH_MAX_MESH_VERTICES || m->has_colors ||
        m->primitive != MESH_TRIANGLES || !app || !node_typed_in_field(app, WF_material, STANDARD_Material))
        return false;
    return !node_known(app, WF_texture)->u.node;
}

static bool same_batch(const Frame *f, const Draw *a, const Draw *b)
{
    return a->transparent == b->transparent && a->mesh->solid == b->mesh->solid &&
           (mat4_det3(&a->item->model) < 0.0) == (mat4_det3(&b->item->model) < 0.0) &&
           plan_same_scope(f, a->item, b->item);
}

size_t plan_batch_run(const Frame *f, const Draw *draws, size_t n, size_t k)
{
    size_t run = 1, vertices = draws[k].mesh->cpu_vertices;
    if (batchable(&draws[k]))
        while (k + run < n && batchable(&draws[k + run]) && same_batch(f, &draws[k], &draws[k + run]) &&
               vertices + draws[k + run].mesh->cpu_vertices <= BATCH_MAX_VERTICES)
            vertices += draws[k + run++].mesh->cpu_vertices;
    return run;
}

void plan_batch_part(const Draw *d, BatchPart *b)
{
    const MeshFacts *m = d->mesh;
    memset(b, 0, sizeof *b);
    b->positions = m->cpu_positions;
    b->normals = m->cpu_normals;
    b->indices = m->cpu_indices;
    b->vertex_count = m->cpu_vertices;
    b->index_count = m->index_count;
    b->mesh_key = m->key;
    b->mesh_signature = m->signature;
    b->model = d->item->model;
    const Node *mat = node_typed_in_field(d->item->appearance, WF_material, STANDARD_Material);
    memcpy(b->diffuse, node_known(mat, WF_diffuseColor)->u.v, sizeof b->diffuse);
    memcpy(b->specular, node_known(mat, WF_specularColor)->u.v, sizeof b->specular);
    memcpy(b->emissive, node_known(mat, WF_emissiveColor)->u.v, sizeof b->emissive);
    b->ambient_intensity = node_known(mat, WF_ambientIntensity)->u.f;
    b->shininess = node_known(mat, WF_shininess)->u.f;
    b->transparency = node_known(mat, WF_transparency)->u.f;
}

int plan_light_sets(const Frame *f, const Draw *draws, Drawable *drs, size_t nd, const DrawItem **sets,
                    int max_sets)
{
    int nsets = 0, last = 0;
    for (size_t k = 0; k < nd; k++) {
        Drawable *dr = &drs[k];
        if (!(dr->key & SHADER_LIT) || dr->transparent)
            continue;
        const DrawItem *d = draws[dr->first].item;
        int set = 0;
        for (int j = 0; j < nsets && !set; j++) {
            int c = (last + j) % nsets; /* neighbours mostly share theirs */
            if (plan_same_scope(f, sets[c], d))
                set = c + 1;
        }
        if (!set && nsets < max_sets) {
            sets[nsets++] = d;
            set = nsets;
        }
        dr->light_set = set;
        last = set ? set - 1 : last;
    }
    return nsets;
}

double plan_far_plane(const Frame *f, const Draw *draws, size_t n, double near)
{
    double far = near * 2.0;
    for (size_t k = 0; k < n; k++) {
        const MeshFacts *m = draws[k].mesh;
        for (int c = 0; c < 8; c++) {
            double p[3] = { c & 1 ? m->bbox_max[0] : m->bbox_min[0], c & 2 ? m->bbox_max[1] : m->bbox_min[1],
                            c & 4 ? m->bbox_max[2] : m->bbox_min[2] }, w[3], e[3];
            mat4_point(&draws[k].item->model, p, w);
            mat4_point(&f->view, w, e);
            double d = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
            if (d * 1.01 + near > far)
                far = d * 1.01 + near;
        }
    }
    return far;
}
