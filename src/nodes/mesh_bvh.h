/* A bounding-volume hierarchy over the triangles of a Mesh, for picking
 * and collision on the CPU (issue 10: "Picking runs on the CPU against
 * the same meshes the renderer draws (a bounding-volume hierarchy for
 * large meshes)"; DESIGN 12: never by GL readback, so `trace` can drive
 * sensors without a GL context).
 *
 * Everything is in the mesh's object space; the caller transforms rays
 * and points into it (an inverse model matrix) and the results back.
 * The queries compute in double over the mesh's float positions,
 * converted once at build. A triangle of zero area (in double) or with
 * an index past vertex_count or a non-finite corner is left out: it is
 * never hit, never nearest, never touched by a sweep.
 *
 * Ownership: a MeshBvh owns copies of everything it uses and never points
 * into the Mesh, so the mesh may be freed or rebuilt after the build. It
 * holds no global state; queries only read it, so one tree may be queried
 * from several threads at once. Every query takes NULL for b (no hit). */
#ifndef VRML_MESH_BVH_H
#define VRML_MESH_BVH_H

#include "mesh.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef struct MeshBvh MeshBvh;

/* Builds the hierarchy over m's triangles (MESH_TRIANGLES only; NULL for
 * other primitives, an empty mesh, a mesh with no triangle left after the
 * exclusions above, or out of memory). It copies what it needs: the mesh
 * may be freed after. Deterministic (same tree every run). */
MeshBvh *mesh_bvh_build(const Mesh *m);
void mesh_bvh_free(MeshBvh *b);
/* Memory held, for benchmarks. */
size_t mesh_bvh_bytes(const MeshBvh *b);
/* Triangles in the tree (the mesh's, less the ones left out). */
uint32_t mesh_bvh_triangle_count(const MeshBvh *b);

typedef struct {
    double t;           /* along the ray: hit = origin + t*dir */
    uint32_t triangle;  /* index of the triangle (indices[3*triangle..]) */
    double u, v;        /* barycentric: hit = (1-u-v)*A + u*B + v*C */
    bool front;         /* the ray meets the triangle's front (counter-clockwise) side */
} BvhHit;

/* The nearest triangle the ray origin + t*dir meets with 0 <= t <= tmax
 * (tmax may be INFINITY), from either side (dir need not be unit length).
 * Edges and corners count as inside, and a ray through an edge shared by
 * two triangles meets at least one of them (watertight). Ties: the lowest
 * triangle index, so results never depend on tree layout. False: none,
 * also for a zero or non-finite dir, a non-finite origin, a NaN or
 * negative tmax, or a ray lying in a triangle's plane. */
bool mesh_bvh_ray(const MeshBvh *b, const double origin[3], const double dir[3], double tmax, BvhHit *hit);

/* The closest point of the mesh to p within distance radius (inclusive;
 * INFINITY for any distance): true with *distance and closest[] set
 * (either may be NULL); false when nothing is that near or an input is
 * NaN, p is not finite or radius is negative. Of points at the same
 * distance, the one on the lowest-numbered triangle. */
bool mesh_bvh_nearest(const MeshBvh *b, const double p[3], double radius, double *distance, double closest[3]);

/* A sphere of radius r moving from `from` to `to`: the first fraction
 * s in [0,1] of the way at which it comes within distance r of the mesh
 * (0 when it is already that near at from), or a value > 1 (INFINITY)
 * when it never does, or when an input is not finite or r is negative.
 * Exact or conservative to 1e-9 of the segment length: the contact is
 * solved in closed form against each triangle's faces, edges and corners. */
double mesh_bvh_sweep(const MeshBvh *b, const double from[3], const double to[3], double r);

#endif
