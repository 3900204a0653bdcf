/* The polygon list of IndexedFaceSet, ElevationGrid and Extrusion, made
 * into triangles with per-corner vertices (mesh.h); the normals it does
 * not have come from the crease angle (mesh_creases.c). */
#include "mesh.h"

#include "../core/alloc.h"
#include "mesh_creases.h"
#include "triangulate.h"

#include <stdlib.h>
#include <string.h>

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
        !GROW(fl->face_start, fl->face_cap, (size_t)fl->face_count + 1, 64)) {
        fl->failed = true;
        return;
    }
    fl->face_start[fl->face_count++] = fl->corner_count;
}

/* Room for one more corner in every chosen per-corner array. */
static bool grow_corners(FaceList *fl)
{
    size_t need = (size_t)fl->corner_count + 1, cap;
    if (need > MESH_MAX_VERTICES)
        return false;
    cap = fl->corner_cap;
    if (!grow_to(&fl->corner_point, &cap, need, sizeof(uint32_t), 64))
        return false;
    cap = fl->corner_cap;
    if (fl->with_normals && !grow_to(&fl->corner_normal, &cap, need, 3 * sizeof(float), 64))
        return false;
    cap = fl->corner_cap;
    if (fl->with_colors && !grow_to(&fl->corner_color, &cap, need, 3 * sizeof(float), 64))
        return false;
    cap = fl->corner_cap;
    if (fl->with_texcoords && !grow_to(&fl->corner_texcoord, &cap, need, 2 * sizeof(float), 64))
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

uint32_t face_list_face_end(const FaceList *fl, uint32_t f)
{
    return f + 1 < fl->face_count ? fl->face_start[f + 1] : fl->corner_count;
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
    uint32_t start = fl->face_start[f], n = face_list_face_end(fl, f) - start;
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
        uint32_t n = face_list_face_end(fl, f) - fl->face_start[f];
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
        uint32_t start = fl->face_start[f], n = face_list_face_end(fl, f) - start;
        polygon_newell_normal(fl->points, fl->corner_point + start, n, nf);
        mesh_normalise(nf);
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
        uint32_t start = fl->face_start[f], n = face_list_face_end(fl, f) - start;
        uint32_t base = b.vertex_count;
        for (uint32_t k = start; k < start + n; k++) {
            uint32_t p = fl->corner_point[k];
            float normal[3];
            if (given_normals) {
                double g[3] = { fl->corner_normal[3 * (size_t)k], fl->corner_normal[3 * (size_t)k + 1],
                                fl->corner_normal[3 * (size_t)k + 2] };
                mesh_normalise(g);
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
