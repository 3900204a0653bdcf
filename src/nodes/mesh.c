/* mesh_build's dispatch and what the builders share: field access that
 * follows PROTO instances, the growing vertex/index arrays, and the
 * polygon list that IndexedFaceSet, ElevationGrid and Extrusion turn into
 * triangles with crease-angle normals (4.6.3.4, 4.6.3.5). */
#include "mesh.h"

#include "node_traits.h"
#include "triangulate.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- Dispatch ---- */

bool mesh_build(const Node *geometry, Mesh *out)
{
    memset(out, 0, sizeof *out);
    const Node *n = mesh_resolve(geometry);
    MeshBuildFn build = n ? node_traits(n->type->standard)->mesh : NULL;
    if (!build)
        return false;
    if (build(n, out)) {
        mesh_weld(out);
        return true;
    }
    mesh_free(out);
    return false;
}

void mesh_free(Mesh *m)
{
    free(m->positions);
    free(m->normals);
    free(m->colors);
    free(m->texcoords);
    free(m->indices);
    memset(m, 0, sizeof *m);
}

/* ---- Field access ---- */

const Node *mesh_resolve(const Node *n)
{
    /* 4.8.2: an instance is its first body node; the depth bound of
     * instantiation bounds this walk too */
    for (int depth = 0; n && depth <= SCENE_MAX_PROTO_DEPTH; depth++) {
        if (!n->type->proto)
            return n;
        if (!n->instance || n->instance->root_count == 0)
            return NULL;
        n = n->instance->roots[0];
    }
    return NULL;
}

const float *mesh_floats(const Node *n, int field, size_t *count)
{
    const Value *v = &n->values[field];
    *count = v->u.mf.count;
    return *count ? v->u.mf.data : NULL;
}

const int32_t *mesh_ints(const Node *n, int field, size_t *count)
{
    const Value *v = &n->values[field];
    *count = v->u.mf.count;
    return *count ? v->u.mf.data : NULL;
}

const float *mesh_property(const Node *n, int field, int type, int values, size_t *count)
{
    *count = 0;
    const Node *p = mesh_resolve(n->values[field].u.node);
    /* a node of another kind there is a warning when read: as if NULL */
    if (!p || p->type->standard != type)
        return NULL;
    return mesh_floats(p, values, count);
}

/* ---- Index runs and indexed attributes ---- */

bool index_runs_next(const IndexRuns *r, size_t *pos, size_t *begin, size_t *end)
{
    while (*pos < r->count && r->index[*pos] == -1)
        (*pos)++;
    if (*pos >= r->count)
        return false;
    *begin = *pos;
    while (*pos < r->count && r->index[*pos] != -1)
        (*pos)++;
    *end = *pos;
    return true;
}

bool index_runs_corner_ok(const IndexRuns *r, size_t k)
{
    return r->index[k] >= 0 && (size_t)r->index[k] < r->point_count;
}

size_t index_runs_good_corners(const IndexRuns *r, size_t begin, size_t end)
{
    size_t n = 0;
    for (size_t k = begin; k < end; k++)
        n += index_runs_corner_ok(r, k);
    return n;
}

long indexed_attribute_at(const IndexedAttribute *a, size_t k, size_t f)
{
    long i;
    if (a->per_vertex)
        i = a->index_count ? (k < a->index_count ? a->index[k] : -1) : a->runs->index[k];
    else
        i = a->index_count ? (f < a->index_count ? a->index[f] : -1) : (long)f;
    return i >= 0 && (size_t)i < a->value_count ? i : -1;
}

IndexedAttribute indexed_attribute(const Node *n, const IndexRuns *runs, size_t min_corners, int node_field,
                                   int node_type, int values, int index_field, int per_vertex_field)
{
    IndexedAttribute a = { .runs = runs };
    a.values = mesh_property(n, node_field, node_type, values, &a.value_count);
    a.index = index_field >= 0 ? mesh_ints(n, index_field, &a.index_count) : NULL;
    a.per_vertex = per_vertex_field >= 0 ? n->values[per_vertex_field].u.b : true;
    /* an attribute some drawn corner cannot find a value for is left out
     * as a whole: its results are undefined (6.23, 6.24) */
    a.usable = a.values != NULL;
    size_t pos = 0, begin, end;
    for (size_t f = 0; a.usable && index_runs_next(runs, &pos, &begin, &end); f++) {
        if (index_runs_good_corners(runs, begin, end) < min_corners)
            continue;
        for (size_t k = begin; k < end && a.usable; k++)
            if (index_runs_corner_ok(runs, k) && indexed_attribute_at(&a, k, f) < 0)
                a.usable = false;
    }
    return a;
}

/* ---- MeshBuilder ---- */

void mesh_builder_init(MeshBuilder *b, bool normals, bool colors, bool texcoords)
{
    memset(b, 0, sizeof *b);
    b->with_normals = normals;
    b->with_colors = colors;
    b->with_texcoords = texcoords;
}

static bool grow(void **array, size_t element, uint32_t need, uint32_t *cap)
{
    if (need <= *cap)
        return true;
    uint32_t next = *cap ? *cap : 64;
    while (next < need)
        next = next > UINT32_MAX / 2 ? UINT32_MAX : next * 2;
    void *p = realloc(*array, (size_t)next * element);
    if (!p)
        return false;
    *array = p;
    *cap = next;
    return true;
}

static bool grow_vertices(MeshBuilder *b)
{
    uint32_t need = b->vertex_count + 1, cap = b->vertex_cap, c;
    if (need > MESH_MAX_VERTICES)
        return false;
    c = cap;
    if (!grow((void **)&b->positions, 3 * sizeof(float), need, &c))
        return false;
    c = cap;
    if (b->with_normals && !grow((void **)&b->normals, 3 * sizeof(float), need, &c))
        return false;
    c = cap;
    if (b->with_colors && !grow((void **)&b->colors, 3 * sizeof(float), need, &c))
        return false;
    c = cap;
    if (b->with_texcoords && !grow((void **)&b->texcoords, 2 * sizeof(float), need, &c))
        return false;
    b->vertex_cap = c;
    return true;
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
    if (b->failed || b->index_count == UINT32_MAX ||
        !grow((void **)&b->indices, sizeof(uint32_t), b->index_count + 1, &b->index_cap)) {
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

/* ---- FaceList ---- */

void face_list_init(FaceList *fl, const float *points, uint32_t point_count,
                    bool normals, bool colors, bool texcoords)
{
    memset(fl, 0, sizeof *fl);
    fl->points = points;
    fl->point_count = point_count;
    fl->with_normals = normals;
    fl->with_colors = colors;
    fl->with_texcoords = texcoords;
}

void face_list_begin_face(FaceList *fl)
{
    if (fl->failed || fl->face_count == UINT32_MAX ||
        !grow((void **)&fl->face_start, sizeof(uint32_t), fl->face_count + 1, &fl->face_cap)) {
        fl->failed = true;
        return;
    }
    fl->face_start[fl->face_count++] = fl->corner_count;
}

/* Room for one more corner in every chosen per-corner array. */
static bool grow_corners(FaceList *fl)
{
    uint32_t need = fl->corner_count + 1, cap, old = fl->corner_cap;
    if (need > MESH_MAX_VERTICES)
        return false;
    cap = old;
    if (!grow((void **)&fl->corner_point, sizeof(uint32_t), need, &cap))
        return false;
    cap = old;
    if (fl->with_normals && !grow((void **)&fl->corner_normal, 3 * sizeof(float), need, &cap))
        return false;
    cap = old;
    if (fl->with_colors && !grow((void **)&fl->corner_color, 3 * sizeof(float), need, &cap))
        return false;
    cap = old;
    if (fl->with_texcoords && !grow((void **)&fl->corner_texcoord, 2 * sizeof(float), need, &cap))
        return false;
    fl->corner_cap = cap;
    return true;
}

void face_list_corner(FaceList *fl, uint32_t p, const float n[3], const float c[3],
                      const float tc[2])
{
    if (fl->failed || fl->face_count == 0 || !grow_corners(fl)) {
        fl->failed = true;
        return;
    }
    uint32_t k = fl->corner_count++;
    fl->corner_point[k] = p;
    if (fl->with_normals)
        memcpy(fl->corner_normal + 3 * (size_t)k, n, 3 * sizeof(float));
    if (fl->with_colors)
        memcpy(fl->corner_color + 3 * (size_t)k, c, 3 * sizeof(float));
    if (fl->with_texcoords)
        memcpy(fl->corner_texcoord + 2 * (size_t)k, tc, 2 * sizeof(float));
}

void face_list_free(FaceList *fl)
{
    free(fl->corner_normal);
    free(fl->corner_color);
    free(fl->corner_texcoord);
    free(fl->corner_point);
    free(fl->face_start);
    memset(fl, 0, sizeof *fl);
}

static uint32_t face_end(const FaceList *fl, uint32_t f)
{
    return f + 1 < fl->face_count ? fl->face_start[f + 1] : fl->corner_count;
}

/* Faces by point: for each point p the faces with a corner on it, each
 * once: faces_at[first[p] .. first[p] + count[p] - 1]. */
typedef struct {
    uint32_t *first, *count, *faces_at;
} PointFaces;

static bool point_faces_build(const FaceList *fl, PointFaces *pf)
{
    pf->first = calloc((size_t)fl->point_count + 1, sizeof *pf->first);
    pf->count = calloc((size_t)fl->point_count + 1, sizeof *pf->count);
    pf->faces_at = malloc(((size_t)fl->corner_count + 1) * sizeof *pf->faces_at);
    if (!pf->first || !pf->count || !pf->faces_at)
        return false;
    /* room for every corner; a point repeated within a face uses less */
    for (uint32_t k = 0; k < fl->corner_count; k++)
        pf->first[fl->corner_point[k] + 1]++;
    for (uint32_t p = 0; p < fl->point_count; p++)
        pf->first[p + 1] += pf->first[p];
    for (uint32_t f = 0; f < fl->face_count; f++)
        for (uint32_t k = fl->face_start[f]; k < face_end(fl, f); k++) {
            uint32_t p = fl->corner_point[k];
            uint32_t *row = pf->faces_at + pf->first[p];
            /* a face's corners come together, so a repeat is the last one */
            if (pf->count[p] == 0 || row[pf->count[p] - 1] != f)
                row[pf->count[p]++] = f;
        }
    return true;
}

static void point_faces_free(PointFaces *pf)
{
    free(pf->first);
    free(pf->count);
    free(pf->faces_at);
}

static void normalise(double v[3])
{
    double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len > 0.0)
        for (int d = 0; d < 3; d++)
            v[d] /= len;
}

/* What the crease angle rule (4.6.3.5) needs: the faces on each point
 * and, found when a point is first asked about, whether all its faces lie
 * within the crease angle of one another, so that every corner there
 * takes the plain average (a smooth fan needs no pairwise test). */
typedef struct {
    PointFaces faces;
    const double *face_normal;   /* 3 per face, unit, front side */
    const bool *face_ok;
    double crease, cos_crease;
    uint8_t *point_state;        /* 0 not yet asked, 1 all within, 2 not */
    double *point_sum;           /* 3 per point: its faces' normals summed */
} Creaser;

static void analyse_point(Creaser *c, uint32_t p)
{
    const PointFaces *pf = &c->faces;
    double *sum = c->point_sum + 3 * (size_t)p;
    sum[0] = sum[1] = sum[2] = 0.0;
    for (uint32_t k = 0; k < pf->count[p]; k++) {
        uint32_t g = pf->faces_at[pf->first[p] + k];
        if (c->face_ok[g])
            for (int d = 0; d < 3; d++)
                sum[d] += c->face_normal[3 * (size_t)g + d];
    }
    double mean[3] = { sum[0], sum[1], sum[2] }, min_cos = 1.0;
    normalise(mean);
    for (uint32_t k = 0; k < pf->count[p]; k++) {
        uint32_t g = pf->faces_at[pf->first[p] + k];
        if (!c->face_ok[g])
            continue;
        const double *ng = c->face_normal + 3 * (size_t)g;
        min_cos = fmin(min_cos, mean[0] * ng[0] + mean[1] * ng[1] + mean[2] * ng[2]);
    }
    /* any two normals within t of the mean are within 2t of each other */
    double spread = acos(fmax(-1.0, fmin(1.0, min_cos)));
    bool zero = mean[0] == 0.0 && mean[1] == 0.0 && mean[2] == 0.0;
    c->point_state[p] = !zero && (c->crease > MESH_PI || 2.0 * spread < c->crease) ? 1 : 2;
}

/* 4.6.3.5: the corner's normal averages the normals of the faces on its
 * point that meet the corner's own face at less than the crease angle
 * (the face itself always counts; angles are at most pi). */
static void crease_normal(Creaser *c, uint32_t f, uint32_t p, float out[3])
{
    const double *nf = c->face_normal + 3 * (size_t)f;
    double sum[3] = { 0, 0, 0 };
    if (c->crease <= 0.0) {
        memcpy(sum, nf, sizeof sum); /* no angle is less than 0: flat */
    } else {
        if (c->point_state[p] == 0)
            analyse_point(c, p);
        if (c->point_state[p] == 1) {
            memcpy(sum, c->point_sum + 3 * (size_t)p, sizeof sum);
        } else {
            const PointFaces *pf = &c->faces;
            for (uint32_t k = 0; k < pf->count[p]; k++) {
                uint32_t g = pf->faces_at[pf->first[p] + k];
                if (!c->face_ok[g])
                    continue;
                const double *ng = c->face_normal + 3 * (size_t)g;
                double cosine = nf[0] * ng[0] + nf[1] * ng[1] + nf[2] * ng[2];
                if (g == f || c->crease > MESH_PI || cosine > c->cos_crease)
                    for (int d = 0; d < 3; d++)
                        sum[d] += ng[d];
            }
        }
        normalise(sum);
        if (sum[0] == 0.0 && sum[1] == 0.0 && sum[2] == 0.0)
            memcpy(sum, nf, sizeof sum); /* opposite faces cancelled out */
    }
    for (int d = 0; d < 3; d++)
        out[d] = (float)sum[d];
}

static bool creaser_init(Creaser *c, const FaceList *fl, const double *face_normal,
                         const bool *face_ok, float crease_angle)
{
    memset(c, 0, sizeof *c);
    c->face_normal = face_normal;
    c->face_ok = face_ok;
    c->crease = crease_angle > 0.0f ? crease_angle : 0.0;
    c->cos_crease = cos(c->crease);
    if (c->crease <= 0.0)
        return true; /* flat: no neighbours needed */
    c->point_state = calloc((size_t)fl->point_count + 1, 1);
    c->point_sum = malloc(((size_t)fl->point_count * 3 + 1) * sizeof *c->point_sum);
    return c->point_state && c->point_sum && point_faces_build(fl, &c->faces);
}

static void creaser_free(Creaser *c)
{
    point_faces_free(&c->faces);
    free(c->point_state);
    free(c->point_sum);
}

static bool same_place(const FaceList *fl, uint32_t p, uint32_t q)
{
    const float *a = fl->points + 3 * (size_t)p, *b = fl->points + 3 * (size_t)q;
    return p == q || (a[0] == b[0] && a[1] == b[1] && a[2] == b[2]);
}

/* The corners of face f as triangles (corner numbers within the face),
 * wound like the face. Returns the count, -1 when out of memory. */
static long face_triangles(const FaceList *fl, uint32_t f, bool convex, uint32_t *tris)
{
    uint32_t start = fl->face_start[f], n = face_end(fl, f) - start;
    const uint32_t *cp = fl->corner_point + start;
    if (!convex)
        return triangulate_polygon(fl->points, cp, n, tris);
    long count = 0;
    for (uint32_t k = 1; k + 1 < n; k++) {
        /* two corners at one place (a quad collapsed at an Extrusion's
         * zero-scale tip, a repeated index) make no area */
        if (same_place(fl, cp[0], cp[k]) || same_place(fl, cp[k], cp[k + 1]) ||
            same_place(fl, cp[0], cp[k + 1]))
            continue;
        tris[3 * count] = 0;
        tris[3 * count + 1] = k;
        tris[3 * count + 2] = k + 1;
        count++;
    }
    return count;
}

bool face_list_to_mesh(FaceList *fl, const FaceOptions *opt, Mesh *out)
{
    memset(out, 0, sizeof *out);
    if (fl->failed)
        return false;
    bool given_normals = fl->with_normals;
    MeshBuilder b;
    mesh_builder_init(&b, true, fl->with_colors, fl->with_texcoords);
    double *face_normal = malloc(((size_t)fl->face_count * 3 + 1) * sizeof *face_normal);
    bool *face_ok = malloc((size_t)fl->face_count + 1);
    uint32_t max_corners = 0;
    for (uint32_t f = 0; f < fl->face_count; f++) {
        uint32_t n = face_end(fl, f) - fl->face_start[f];
        if (n > max_corners)
            max_corners = n;
    }
    uint32_t *tris = malloc(((size_t)max_corners * 3 + 3) * sizeof *tris);
    bool ok = face_normal && face_ok && tris;

    /* 4.6.3.4: with ccw FALSE the front is the other side; the geometric
     * normal turns over and so does every triangle below */
    double sense = opt->ccw ? 1.0 : -1.0;
    for (uint32_t f = 0; ok && f < fl->face_count; f++) {
        double *nf = face_normal + 3 * (size_t)f;
        uint32_t start = fl->face_start[f], n = face_end(fl, f) - start;
        polygon_newell_normal(fl->points, fl->corner_point + start, n, nf);
        normalise(nf);
        for (int d = 0; d < 3; d++)
            nf[d] *= sense;
        face_ok[f] = n >= 3 && (nf[0] != 0.0 || nf[1] != 0.0 || nf[2] != 0.0);
    }
    Creaser creaser;
    ok = creaser_init(&creaser, fl, face_normal, face_ok, given_normals ? 0.0f : opt->crease_angle) && ok;

    for (uint32_t f = 0; ok && f < fl->face_count; f++) {
        if (!face_ok[f])
            continue; /* fewer than 3 corners or no area: 6.23 undefined */
        long count = face_triangles(fl, f, opt->convex, tris);
        if (count < 0) {
            ok = false;
            break;
        }
        if (count == 0)
            continue;
        uint32_t start = fl->face_start[f], n = face_end(fl, f) - start;
        uint32_t base = b.vertex_count;
        for (uint32_t k = start; k < start + n; k++) {
            uint32_t p = fl->corner_point[k];
            float normal[3];
            if (given_normals) {
                double g[3] = { fl->corner_normal[3 * (size_t)k], fl->corner_normal[3 * (size_t)k + 1],
                                fl->corner_normal[3 * (size_t)k + 2] };
                normalise(g);
                if (g[0] == 0.0 && g[1] == 0.0 && g[2] == 0.0)
                    memcpy(g, face_normal + 3 * (size_t)f, sizeof g);
                for (int d = 0; d < 3; d++)
                    normal[d] = (float)g[d];
            } else {
                crease_normal(&creaser, f, p, normal);
            }
            mesh_builder_vertex(&b, fl->points + 3 * (size_t)p, normal,
                                fl->with_colors ? fl->corner_color + 3 * (size_t)k : NULL,
                                fl->with_texcoords ? fl->corner_texcoord + 2 * (size_t)k : NULL);
        }
        for (long t = 0; t < count; t++) {
            uint32_t a = base + tris[3 * t], c1 = base + tris[3 * t + 1], c2 = base + tris[3 * t + 2];
            if (opt->ccw)
                mesh_builder_triangle(&b, a, c1, c2);
            else
                mesh_builder_triangle(&b, a, c2, c1);
        }
    }
    free(face_normal);
    free(face_ok);
    free(tris);
    creaser_free(&creaser);
    if (!ok) {
        mesh_builder_discard(&b);
        return false;
    }
    return mesh_builder_finish(&b, MESH_TRIANGLES, opt->solid, opt->ccw, opt->lit_allowed, out);
}
