/* Picking and collision queries on the CPU (4.6.7.5, 6.8), over the
 * triangle meshes the renderer draws (mesh_build), each with its
 * bounding-volume hierarchy (mesh_bvh.h), for the items of a Frame.
 * Appearance plays no part: transparent geometry picks as opaque
 * (4.6.7.3). Lines and points are not picked. */
#ifndef VRML_PICK_H
#define VRML_PICK_H

#include "mesh.h"
#include "mesh_bvh.h"
#include "scene_walk.h"

#include <stddef.h>
#include <stdint.h>

/* The meshes of geometry nodes, made again when the node or its
 * coord/normal/texCoord nodes change (mesh_signature); those no frame
 * used are dropped by pick_prepare. */
typedef struct {
    uint64_t key;        /* node_key; 0: a free slot */
    uint32_t signature;
    bool used;
    Mesh mesh;
    MeshBvh *bvh;        /* NULL: nothing to pick (lines, points, empty) */
} PickMesh;

typedef struct {
    PickMesh *slots;     /* open addressing by key */
    size_t cap, count;
    Fonts *fonts;        /* Text's glyphs (made at the first mesh) */
} PickCache;

void pick_cache_free(PickCache *c);

/* A frame made ready for queries: per item its mesh, world box and
 * inverse transform. The frame must outlive it. */
typedef struct {
    const Node *geometry;
    uint32_t signature;  /* its mesh_signature then */
    Mat4 model, inverse; /* object -> world, world -> object */
    PickMesh *mesh;      /* NULL: nothing to pick there */
    double box[6];       /* world min xyz, max xyz */
    size_t collision;    /* as DrawItem's */
    bool collidable;
} PickItem;

typedef struct {
    const Frame *frame;
    PickItem *items;     /* the frame's items, then its proxies */
    size_t count, drawn; /* drawn: how many are frame items */
    double box[6];       /* of everything drawn; empty: min > max */
} PickScene;

/* False when out of memory. last: the scene prepared for the frame
 * before (or NULL), whose items are taken where nothing changed. */
bool pick_prepare(PickScene *ps, PickCache *c, const Frame *f, const PickScene *last);
void pick_scene_free(PickScene *ps);

typedef struct {
    double t;            /* along the bearing, world units */
    double point[3];     /* world coordinates */
    double normal[3];    /* unit, world: the surface's (its front side's) */
    double texcoord[2];
    size_t item;         /* in PickScene.items */
} PickHit;

/* The nearest drawn geometry the ray origin + t*dir (dir unit) meets with
 * 0 <= t <= tmax; collidable_only: collidable geometry and proxies
 * instead (for terrain following). False when none. */
bool pick_ray(const PickScene *ps, const double origin[3], const double dir[3], double tmax, bool collidable_only,
              PickHit *hit);

/* The avatar, a sphere of radius r, moving from `from` to `to` (6.29,
 * 6.8): the fraction of the way (0..1) where it first comes within r of
 * collidable geometry, with the item it meets, or a value > 1 when it
 * meets none. Transforms that are not uniform scales give an
 * approximation (the radius scaled by the mean). */
double pick_sweep(const PickScene *ps, const double from[3], const double to[3], double r, size_t *item);

#endif
