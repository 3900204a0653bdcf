/* Normals by the crease angle (4.6.3.5; mesh_creases.h). */
#include "mesh_creases.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>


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
        for (uint32_t k = fl->face_start[f]; k < face_list_face_end(fl, f); k++) {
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

void mesh_normalise(double v[3])
{
    double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len > 0.0)
        for (int d = 0; d < 3; d++)
            v[d] /= len;
}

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
    mesh_normalise(mean);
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
void crease_normal(Creaser *c, uint32_t f, uint32_t p, float out[3])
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
        mesh_normalise(sum);
        if (sum[0] == 0.0 && sum[1] == 0.0 && sum[2] == 0.0)
            memcpy(sum, nf, sizeof sum); /* opposite faces cancelled out */
    }
    for (int d = 0; d < 3; d++)
        out[d] = (float)sum[d];
}

bool creaser_init(Creaser *c, const FaceList *fl, const double *face_normal,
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

void creaser_free(Creaser *c)
{
    point_faces_free(&c->faces);
    free(c->point_state);
    free(c->point_sum);
}
