/* IndexedFaceSet (6.23): faces from coordIndex runs ended by -1 (the
 * last one need not be), colours, normals and texture coordinates chosen
 * per 6.23 items 4-7, the default texture mapping from the bounding box,
 * and generated normals by creaseAngle (4.6.3.5, in mesh.c).
 *
 * A coordIndex entry outside the Coordinate node (or below -1) drops
 * that corner; a face is every non-empty run between -1s, numbered in
 * order even when too few of its corners survive to draw it, so that
 * per-face colours and normals keep the numbering the author wrote. */
#include "mesh.h"

#include "catalog.h"

/* 6.23: S along the bounding box's longest side, T along the next
 * (ties: X, then Y, then Z), both scaled by the longest so that S runs
 * 0..1 and T 0..ratio. */
typedef struct {
    float min[3];
    float scale;
    int s_axis, t_axis;
} DefaultTexture;

static DefaultTexture default_texture(const IndexRuns *r, const float *points)
{
    float lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
    bool first = true;
    size_t pos = 0, begin, end;
    while (index_runs_next(r, &pos, &begin, &end)) {
        if (index_runs_good_corners(r, begin, end) < 3)
            continue;
        for (size_t k = begin; k < end; k++) {
            if (!index_runs_corner_ok(r, k))
                continue;
            const float *p = points + 3 * (size_t)r->index[k];
            for (int d = 0; d < 3; d++) {
                if (first || p[d] < lo[d])
                    lo[d] = p[d];
                if (first || p[d] > hi[d])
                    hi[d] = p[d];
            }
            first = false;
        }
    }
    int order[3] = { 0, 1, 2 };
    /* a stable sort by decreasing size keeps the X, Y, Z preference */
    for (int i = 1; i < 3; i++)
        for (int j = i; j > 0 && hi[order[j]] - lo[order[j]] > hi[order[j - 1]] - lo[order[j - 1]]; j--) {
            int t = order[j];
            order[j] = order[j - 1];
            order[j - 1] = t;
        }
    DefaultTexture t = { { lo[0], lo[1], lo[2] }, 0.0f, order[0], order[1] };
    float longest = hi[order[0]] - lo[order[0]];
    t.scale = longest > 0.0f ? 1.0f / longest : 0.0f;
    return t;
}

bool mesh_build_indexed_face_set(const Node *n, const MeshEnv *env, Mesh *out)
{
    (void)env;
    size_t point_count;
    const float *points = mesh_property(n, F_IndexedFaceSet_coord, STANDARD_Coordinate, F_Coordinate_point,
                                        &point_count);
    if (point_count > UINT32_MAX)
        return false;
    IndexRuns runs = { .point_count = point_count };
    runs.index = mesh_ints(n, F_IndexedFaceSet_coordIndex, &runs.count);
    IndexedAttribute color = indexed_attribute(n, &runs, 3, F_IndexedFaceSet_color, STANDARD_Color, F_Color_color,
                                               F_IndexedFaceSet_colorIndex, F_IndexedFaceSet_colorPerVertex);
    IndexedAttribute normal = indexed_attribute(n, &runs, 3, F_IndexedFaceSet_normal, STANDARD_Normal, F_Normal_vector,
                                                F_IndexedFaceSet_normalIndex, F_IndexedFaceSet_normalPerVertex);
    IndexedAttribute texcoord = indexed_attribute(n, &runs, 3, F_IndexedFaceSet_texCoord, STANDARD_TextureCoordinate,
                                                  F_TextureCoordinate_point, F_IndexedFaceSet_texCoordIndex, -1);
    DefaultTexture mapping = default_texture(&runs, points);

    FaceList fl;
    face_list_init(&fl, points, (uint32_t)point_count, normal.usable, color.usable, true);
    size_t pos = 0, begin, end;
    for (size_t f = 0; index_runs_next(&runs, &pos, &begin, &end); f++) {
        if (index_runs_good_corners(&runs, begin, end) < 3)
            continue; /* 6.23: a face needs three vertices */
        face_list_begin_face(&fl);
        for (size_t k = begin; k < end; k++) {
            if (!index_runs_corner_ok(&runs, k))
                continue;
            uint32_t p = (uint32_t)runs.index[k];
            const float *c = color.usable ? color.values + 3 * indexed_attribute_at(&color, k, f) : NULL;
            const float *nv = normal.usable ? normal.values + 3 * indexed_attribute_at(&normal, k, f) : NULL;
            float st[2];
            if (texcoord.usable) {
                const float *given = texcoord.values + 2 * indexed_attribute_at(&texcoord, k, f);
                st[0] = given[0];
                st[1] = given[1];
            } else {
                const float *q = points + 3 * (size_t)p;
                st[0] = (q[mapping.s_axis] - mapping.min[mapping.s_axis]) * mapping.scale;
                st[1] = (q[mapping.t_axis] - mapping.min[mapping.t_axis]) * mapping.scale;
            }
            face_list_corner(&fl, p, nv, c, st);
        }
    }
    FaceOptions opt = {
        .ccw = n->values[F_IndexedFaceSet_ccw].u.b,
        .solid = n->values[F_IndexedFaceSet_solid].u.b,
        .convex = n->values[F_IndexedFaceSet_convex].u.b,
        .crease_angle = n->values[F_IndexedFaceSet_creaseAngle].u.f,
        .lit_allowed = true,
    };
    bool ok = face_list_to_mesh(&fl, &opt, out);
    face_list_free(&fl);
    return ok;
}
