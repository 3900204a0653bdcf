/* Picking and collision queries. See pick.h. */
#include "pick.h"

#include "catalog.h"
#include "fonts.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void pick_cache_free(PickCache *c)
{
    for (size_t k = 0; k < c->cap; k++)
        if (c->slots[k].key) {
            mesh_free(&c->slots[k].mesh);
            mesh_bvh_free(c->slots[k].bvh);
        }
    free(c->slots);
    fonts_free(c->fonts);
    memset(c, 0, sizeof *c);
}

static size_t slot_of(const PickCache *c, uint64_t key)
{
    size_t k = (size_t)((key * 0x9E3779B97F4A7C15ull) >> 17) & (c->cap - 1);
    while (c->slots[k].key && c->slots[k].key != key)
        k = (k + 1) & (c->cap - 1);
    return k;
}

/* Before a frame's items are looked up: room for `want` more meshes,
 * made by a new table when the old one is over half full, which drops
 * the meshes no frame used since the last new table. True in *moved when
 * slots moved (pointers to them are stale); false when out of memory. */
static bool cache_begin(PickCache *c, size_t want, bool *moved)
{
    *moved = false;
    if ((c->count + want) * 2 + 2 <= c->cap)
        return true;
    size_t used = 0;
    for (size_t k = 0; k < c->cap; k++)
        used += c->slots[k].key && c->slots[k].used;
    want += used;
    size_t cap = 64;
    while (cap < want * 2 + 2)
        cap *= 2;
    PickMesh *old = c->slots;
    size_t old_cap = c->cap;
    PickMesh *slots = calloc(cap, sizeof *slots);
    if (!slots)
        return false;
    *moved = true;
    c->slots = slots;
    c->cap = cap;
    c->count = 0;
    for (size_t k = 0; k < old_cap; k++) {
        if (!old[k].key)
            continue;
        if (!old[k].used) {
            mesh_free(&old[k].mesh);
            mesh_bvh_free(old[k].bvh);
            continue;
        }
        size_t s = slot_of(c, old[k].key);
        c->slots[s] = old[k];
        c->slots[s].used = false;
        c->count++;
    }
    free(old);
    return true;
}

static PickMesh *cache_mesh(PickCache *c, const Node *geometry)
{
    uint64_t key = node_key(geometry);
    uint32_t sig = mesh_signature(geometry);
    PickMesh *m = &c->slots[slot_of(c, key)];
    if (m->key == key && m->signature == sig) {
        m->used = true;
        return m;
    }
    if (m->key == key) {
        mesh_free(&m->mesh);
        mesh_bvh_free(m->bvh);
    } else {
        c->count++;
    }
    memset(m, 0, sizeof *m);
    m->key = key;
    m->signature = sig;
    m->used = true;
    /* what cannot be meshed was warned of by the renderer or the loader */
    if (!c->fonts)
        c->fonts = fonts_new(); /* NULL (out of memory): no Text */
    if (mesh_build(geometry, c->fonts, &m->mesh, NULL, NULL) && m->mesh.primitive == MESH_TRIANGLES)
        m->bvh = mesh_bvh_build(&m->mesh);
    return m;
}

static void world_box(const Mat4 *model, const float lo[3], const float hi[3], double box[6])
{
    for (int k = 0; k < 3; k++) {
        box[k] = INFINITY;
        box[3 + k] = -INFINITY;
    }
    for (int c = 0; c < 8; c++) {
        double p[3] = { (c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1], (c & 4) ? hi[2] : lo[2] }, w[3];
        mat4_point(model, p, w);
        for (int k = 0; k < 3; k++) {
            box[k] = fmin(box[k], w[k]);
            box[3 + k] = fmax(box[3 + k], w[k]);
        }
    }
}

/* The item for geometry under model; taken from the last frame's item
 * at the same place when it is the same (most of a frame is), else
 * made. An item with nothing to pick has no mesh. */
static bool add_item(PickScene *ps, PickCache *c, const PickItem *was, const Node *geometry, const Mat4 *model,
                     size_t collision, bool collidable)
{
    PickItem *it = &ps->items[ps->count++];
    uint32_t sig = mesh_signature(geometry);
    if (was && was->geometry == geometry && was->signature == sig && memcmp(&was->model, model, sizeof *model) == 0) {
        *it = *was;
        if (it->mesh)
            it->mesh->used = true;
    } else {
        memset(it, 0, sizeof *it);
        it->geometry = geometry;
        it->signature = sig;
        it->model = *model;
        PickMesh *m = cache_mesh(c, geometry);
        if (m->bvh && mat4_invert(model, &it->inverse)) {
            it->mesh = m;
            world_box(model, m->mesh.bbox_min, m->mesh.bbox_max, it->box);
        }
    }
    it->collision = collision;
    it->collidable = collidable;
    if (!it->mesh)
        return true;
    for (int j = 0; j < 3; j++) {
        ps->box[j] = fmin(ps->box[j], it->box[j]);
        ps->box[3 + j] = fmax(ps->box[3 + j], it->box[3 + j]);
    }
    return true;
}

bool pick_prepare(PickScene *ps, PickCache *c, const Frame *f, const PickScene *last)
{
    memset(ps, 0, sizeof *ps);
    ps->frame = f;
    for (int k = 0; k < 3; k++) {
        ps->box[k] = INFINITY;
        ps->box[3 + k] = -INFINITY;
    }
    bool moved;
    ps->items = malloc((f->count + f->nproxies + 1) * sizeof *ps->items);
    if (!ps->items || !cache_begin(c, f->count + f->nproxies, &moved))
        return false;
    if (moved)
        last = NULL; /* its mesh pointers are stale */
    /* item k is frame item k; the proxies follow */
    for (size_t k = 0; k < f->count; k++) {
        const DrawItem *d = &f->items[k];
        const PickItem *was = last && k < last->drawn ? &last->items[k] : NULL;
        add_item(ps, c, was, d->geometry, &d->model, d->collision, d->collidable);
    }
    ps->drawn = ps->count;
    for (size_t k = 0; k < f->nproxies; k++) {
        const ProxyItem *p = &f->proxies[k];
        const PickItem *was = last && last->drawn + k < last->count ? &last->items[last->drawn + k] : NULL;
        /* 6.47.3: Text takes no part in collision, as a proxy either */
        add_item(ps, c, was, p->geometry, &p->model, p->collision, p->geometry->type->standard != STANDARD_Text);
    }
    return true;
}

void pick_scene_free(PickScene *ps)
{
    free(ps->items);
    memset(ps, 0, sizeof *ps);
}

/* The slab test: the ray meets the box within [0, tmax]. */
static bool ray_box(const double box[6], const double o[3], const double d[3], const double inv[3], double tmax)
{
    double t0 = 0.0, t1 = tmax;
    for (int k = 0; k < 3; k++) {
        if (d[k] == 0.0) { /* parallel to the slab: inside it or never */
            if (o[k] < box[k] || o[k] > box[3 + k])
                return false;
            continue;
        }
        double a = (box[k] - o[k]) * inv[k], b = (box[3 + k] - o[k]) * inv[k];
        t0 = fmax(t0, fmin(a, b));
        t1 = fmin(t1, fmax(a, b));
    }
    return t0 <= t1;
}

static void interpolate(const Mesh *m, const BvhHit *h, int width, const float *attr, double out[])
{
    const uint32_t *tri = &m->indices[3 * (size_t)h->triangle];
    double w0 = 1.0 - h->u - h->v;
    for (int k = 0; k < width; k++)
        out[k] = w0 * attr[tri[0] * width + k] + h->u * attr[tri[1] * width + k] + h->v * attr[tri[2] * width + k];
}

bool pick_ray(const PickScene *ps, const double o[3], const double d[3], double tmax, bool collidable_only,
              PickHit *hit)
{
    double inv[3];
    for (int k = 0; k < 3; k++)
        inv[k] = 1.0 / d[k];
    bool found = false;
    BvhHit best = { 0 };
    size_t best_item = 0;
    for (size_t k = 0; k < (collidable_only ? ps->count : ps->drawn); k++) {
        const PickItem *it = &ps->items[k];
        if (!it->mesh || (collidable_only && !it->collidable) || !ray_box(it->box, o, d, inv, found ? best.t : tmax))
            continue;
        double lo[3], ld[3];
        mat4_point(&it->inverse, o, lo);
        mat4_vector(&it->inverse, d, ld);
        BvhHit h;
        /* t stays a world distance: the direction is not normalised */
        if (mesh_bvh_ray(it->mesh->bvh, lo, ld, found ? best.t : tmax, &h) && (!found || h.t < best.t)) {
            best = h;
            best_item = k;
            found = true;
        }
    }
    if (!found)
        return false;
    const PickItem *it = &ps->items[best_item];
    const Mesh *m = &it->mesh->mesh;
    const Mat4 *model = &it->model;
    hit->t = best.t;
    hit->item = best_item;
    for (int k = 0; k < 3; k++)
        hit->point[k] = o[k] + best.t * d[k];
    double n[3] = { 0, 0, 1 }, wn[3];
    if (m->normals)
        interpolate(m, &best, 3, m->normals, n);
    Mat4 nm;
    mat4_normal_matrix(model, &nm);
    mat4_vector(&nm, n, wn);
    double len = sqrt(wn[0] * wn[0] + wn[1] * wn[1] + wn[2] * wn[2]);
    for (int k = 0; k < 3; k++)
        hit->normal[k] = len > 0.0 ? wn[k] / len : 0.0;
    hit->texcoord[0] = hit->texcoord[1] = 0.0;
    if (m->texcoords)
        interpolate(m, &best, 2, m->texcoords, hit->texcoord);
    return true;
}

double pick_sweep(const PickScene *ps, const double from[3], const double to[3], double r, size_t *item)
{
    double best = 2.0;
    double box[6];
    for (int k = 0; k < 3; k++) {
        box[k] = fmin(from[k], to[k]) - r;
        box[3 + k] = fmax(from[k], to[k]) + r;
    }
    for (size_t k = 0; k < ps->count; k++) {
        const PickItem *it = &ps->items[k];
        if (!it->mesh || !it->collidable)
            continue;
        bool apart = false;
        for (int j = 0; j < 3; j++)
            apart |= it->box[j] > box[3 + j] || it->box[3 + j] < box[j];
        if (apart)
            continue;
        double lf[3], lt[3];
        mat4_point(&it->inverse, from, lf);
        mat4_point(&it->inverse, to, lt);
        /* the radius in object units: scaled by the mean scale */
        double det = fabs(mat4_det3(&it->inverse));
        double s = det > 0.0 ? cbrt(det) : 1.0;
        double f = mesh_bvh_sweep(it->mesh->bvh, lf, lt, r * s);
        if (f <= 0.0) {
            /* touching already (a move stops at distance r): only a
             * move that comes closer is stopped, so the avatar can back
             * away or slide along */
            double dist, c[3];
            if (mesh_bvh_nearest(it->mesh->bvh, lf, r * s * (1.0 + 1e-9), &dist, c)) {
                double toward = 0.0;
                for (int j = 0; j < 3; j++)
                    toward += (lt[j] - lf[j]) * (c[j] - lf[j]);
                /* swept with the distance it is at (a hair less), the
                 * mesh's other parts still stop it */
                if (toward <= 0.0)
                    f = mesh_bvh_sweep(it->mesh->bvh, lf, lt, dist * (1.0 - 1e-6));
            }
        }
        if (f < best) {
            best = f;
            *item = k;
        }
    }
    return best;
}
