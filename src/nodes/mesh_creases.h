/* Generated normals by the crease angle rule (4.6.3.5), for the polygon
 * list (mesh_faces.c): a corner's normal averages the normals of the faces
 * on its point that meet its own face at less than the crease angle. */
#ifndef VRML_MESH_CREASES_H
#define VRML_MESH_CREASES_H

#include "mesh.h"

/* Faces by point: for each point p the faces with a corner on it, each
 * once: faces_at[first[p] .. first[p] + count[p] - 1]. */
typedef struct {
    uint32_t *first, *count, *faces_at;
} PointFaces;

/* What the rule needs: the faces on each point and, found when a point is
 * first asked about, whether all its faces lie within the crease angle of
 * one another, so that every corner there takes the plain average (a
 * smooth fan needs no pairwise test). */
typedef struct {
    PointFaces faces;
    const double *face_normal;   /* 3 per face, unit, front side */
    const bool *face_ok;
    double crease, cos_crease;
    uint8_t *point_state;        /* 0 not yet asked, 1 all within, 2 not */
    double *point_sum;           /* 3 per point: its faces' normals summed */
} Creaser;

/* For fl's faces with these normals (face_ok: the faces that count); a
 * crease angle of 0 or less makes every corner flat. False when out of
 * memory. */
bool creaser_init(Creaser *c, const FaceList *fl, const double *face_normal, const bool *face_ok, float crease_angle);
void creaser_free(Creaser *c);
/* The normal of face f's corner on point p. */
void crease_normal(Creaser *c, uint32_t f, uint32_t p, float out[3]);

/* v made unit length (left as it is when zero). */
void mesh_normalise(double v[3]);

#endif
