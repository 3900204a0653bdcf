/* Geometry meshing: the triangles, lines or points of a geometry node
 * (spec 4.6.3; 6.7 Box, 6.11 Cone, 6.14 Cylinder, 6.17 ElevationGrid,
 * 6.18 Extrusion, 6.23 IndexedFaceSet, 6.24 IndexedLineSet, 6.36
 * PointSet, 6.43 Sphere), in the node's object space, ready for a GL
 * renderer: one index list over per-vertex attribute arrays.
 *
 * Ownership: a Mesh owns its arrays; mesh_free releases them. A Mesh is
 * built from the node's current field values and never points into the
 * scene, so the renderer may cache it and rebuild it when a field that it
 * depends on changes (DESIGN 7).
 *
 * Decisions where the spec leaves results undefined (documented in the
 * files that make them): an index out of range in coordIndex drops that
 * corner (a face left with fewer than three corners is skipped); a colour,
 * normal or texture coordinate source whose indices do not all fit its
 * node is ignored as a whole, as if its field were NULL (normals are then
 * generated, texture coordinates get the default mapping). */
#ifndef VRML_MESH_H
#define VRML_MESH_H

#include "../core/scene.h"

#include <stdbool.h>
#include <stdint.h>

typedef enum { MESH_TRIANGLES, MESH_LINES, MESH_POINTS } MeshPrimitive;

typedef struct {
    MeshPrimitive primitive;
    float *positions;      /* 3 floats per vertex, object space */
    float *normals;        /* 3 per vertex, unit length; NULL for lines/points */
    float *colors;         /* 3 per vertex (RGB from a Color node), NULL when none */
    float *texcoords;      /* 2 per vertex; NULL for lines/points */
    uint32_t vertex_count;
    uint32_t *indices;     /* 3 per triangle, 2 per line segment, 1 per point */
    uint32_t index_count;
    bool solid;            /* back faces may be culled (4.6.3.4) */
    bool ccw;              /* the node's ccw field, kept for the renderer;
                              triangles are ALWAYS emitted counter-clockwise
                              seen from the front (winding and generated
                              normals are flipped here when ccw is FALSE),
                              so the renderer treats every mesh as ccw */
    bool lit_allowed;      /* FALSE for IndexedLineSet/PointSet (unlit, 4.14) */
    float bbox_min[3], bbox_max[3]; /* over positions; all 0 when empty */
} Mesh;

/* Tessellation of the round primitives. Each circle (Cone, Cylinder, a
 * Sphere's latitude ring) has MESH_CIRCLE_SEGMENTS segments; a Sphere has
 * MESH_SPHERE_STACKS bands from pole to pole. Vertex layout, seams
 * duplicated so texture coordinates can jump from 1 back to 0:
 *   Cylinder side: 2 x (SEGMENTS+1) vertices, 2 x SEGMENTS triangles;
 *            each cap: 1 centre + SEGMENTS rim vertices, SEGMENTS triangles.
 *   Cone side: (SEGMENTS+1) rim + SEGMENTS apex vertices (one per segment,
 *            so each apex corner has its own normal), SEGMENTS triangles;
 *            bottom: as a Cylinder cap.
 *   Sphere: (SEGMENTS+1) x (STACKS+1) vertices, 2 x SEGMENTS x (STACKS-1)
 *            triangles (one per segment in the two polar bands). */
#define MESH_CIRCLE_SEGMENTS 32
#define MESH_SPHERE_STACKS 16

/* No mesh grows past this many vertices (bounds memory on hostile input:
 * an Extrusion's vertex count is the product of two field lengths). */
#define MESH_MAX_VERTICES (1u << 24)

#define MESH_PI 3.14159265358979323846

typedef struct Fonts Fonts; /* fonts.h */

/* Builds the mesh of a geometry node (Box, Cone, Cylinder, Sphere,
 * IndexedFaceSet, ElevationGrid, Extrusion, IndexedLineSet, PointSet,
 * Text; a PROTO instance stands for its first body node, 4.8.2). Text
 * takes its glyphs from fonts (NULL: Text is empty), which the caller
 * keeps for as long as it builds meshes. Returns false and *out empty for
 * other types, and with a warning in diags (when not NULL) at the node's
 * statement in file, out of memory or a mesh over MESH_MAX_VERTICES;
 * what a builder finds wrong in its fields (an unknown font) is warned
 * of there too. A node that describes nothing (no coord, too few
 * heights, no string) gives true and an empty mesh. Bad indices are
 * skipped, never read out of bounds. */
bool mesh_build(const Node *geometry, Fonts *fonts, Mesh *out, DiagList *diags, const char *file);
void mesh_free(Mesh *m);
/* What a mesh depends on: the geometry node and its coord, normal, color
 * and texCoord nodes; the number changes when one of them does
 * (Node.changes), so caches know when to build again. */
uint32_t mesh_signature(const Node *geometry);
/* Merges vertices whose attributes are bit-identical (mesh_build does it
 * before it returns); indices are rewritten, order is kept. */
void mesh_weld(Mesh *m);

/* ---- For the builders in mesh_*.c only (shared helpers, mesh.c) ---- */

/* The node that stands for n: a PROTO instance's first body node,
 * followed through nested instances (4.8.2). NULL when there is none
 * (an EXTERNPROTO without a body). */
const Node *mesh_resolve(const Node *n);

/* Field values by index (F_*, catalog.h) in n, which is of the standard
 * type the index is of: the floats of an MF float field, the ints of an
 * MFInt32 one (NULL when empty). */
const float *mesh_floats(const Node *n, int field, size_t *count);
const int32_t *mesh_ints(const Node *n, int field, size_t *count);
/* The MF values (field `values`) of the node in n's SFNode field `field`
 * (Coordinate.point, Color.color...) when it is of standard type `type`;
 * count 0 and NULL otherwise. */
const float *mesh_property(const Node *n, int field, int type, int values, size_t *count);

/* coordIndex-style lists (6.23, 6.24): runs of indices ended by -1 (the
 * last run need not be). A run is a face or polyline; runs are numbered
 * in order, empty ones (two -1 in a row) not counted. An index outside
 * 0..point_count-1 (or below -1) is a bad corner, to be skipped. */
typedef struct {
    const int32_t *index;
    size_t count;
    size_t point_count;
} IndexRuns;

/* The next run from *pos: index[*begin .. *end-1]. False at the end. */
bool index_runs_next(const IndexRuns *r, size_t *pos, size_t *begin, size_t *end);
bool index_runs_corner_ok(const IndexRuns *r, size_t k);
size_t index_runs_good_corners(const IndexRuns *r, size_t begin, size_t end);

/* Where an attribute's values come from (6.23 items 4-7, 6.24 items 1-2):
 * per vertex by its own index list or else by coordIndex; per face (or
 * polyline) by its own index list or else in order. */
typedef struct {
    const float *values;     /* width floats per value; NULL when absent */
    size_t value_count;
    bool per_vertex;
    const int32_t *index;    /* the attribute's own index field */
    size_t index_count;
    const IndexRuns *runs;
    bool usable;             /* every corner to be drawn finds a value */
} IndexedAttribute;

/* Reads the attribute from n's fields: the values of the node of type
 * node_type in node_field (per_vertex_field -1: always per vertex;
 * index_field -1: none). Corners count as drawn in runs with at least
 * min_corners good corners. */
IndexedAttribute indexed_attribute(const Node *n, const IndexRuns *runs, size_t min_corners, int node_field,
                                   int node_type, int values, int index_field, int per_vertex_field);
/* The value number for the corner at runs position k in run f; -1 when
 * missing or out of range. */
long indexed_attribute_at(const IndexedAttribute *a, size_t k, size_t f);

/* A growing mesh: vertices with the attributes chosen at init. */
typedef struct {
    float *positions, *normals, *colors, *texcoords;
    uint32_t vertex_count;
    size_t vertex_cap;
    uint32_t *indices;
    uint32_t index_count;
    size_t index_cap;
    bool with_normals, with_colors, with_texcoords;
    bool failed;           /* out of memory or over MESH_MAX_VERTICES */
} MeshBuilder;

void mesh_builder_init(MeshBuilder *b, bool normals, bool colors, bool texcoords);
/* Room for this many vertices and indices in all, made at once (for a
 * builder that knows its size); false, and failed set, when out of memory
 * or over MESH_MAX_VERTICES. */
bool mesh_builder_reserve(MeshBuilder *b, size_t vertices, size_t indices);
/* Appends a vertex; attributes not chosen at init are ignored (may be
 * NULL). Returns its index (garbage once failed is set). */
uint32_t mesh_builder_vertex(MeshBuilder *b, const float p[3], const float n[3],
                             const float c[3], const float tc[2]);
void mesh_builder_index(MeshBuilder *b, uint32_t i);
void mesh_builder_triangle(MeshBuilder *b, uint32_t i, uint32_t j, uint32_t k);
/* Moves the arrays into out with the bounding box; false (and everything
 * freed, *out empty) if the builder failed. */
bool mesh_builder_finish(MeshBuilder *b, MeshPrimitive primitive, bool solid, bool ccw,
                         bool lit_allowed, Mesh *out);
void mesh_builder_discard(MeshBuilder *b);

/* Polygons over a shared point array, for IndexedFaceSet, ElevationGrid
 * and Extrusion: corners carry the point they stand on and, optionally,
 * a given normal, colour and texture coordinate. face_list_to_mesh turns
 * them into triangles with per-corner vertices, generating normals by
 * the crease angle (4.6.3.5) where none are given. */
typedef struct {
    const float *points;       /* 3 per point; borrowed */
    uint32_t point_count;
    uint32_t *corner_point;    /* per corner: its point */
    float *corner_normal;      /* 3 per corner, when normals are given */
    float *corner_color;       /* 3 per corner, when colours are given */
    float *corner_texcoord;    /* 2 per corner, when texcoords are given */
    uint32_t corner_count;
    size_t corner_cap;
    bool with_normals, with_colors, with_texcoords;
    uint32_t *face_start;      /* face f's first corner; it runs to the next
                                  face's first (the last face: corner_count) */
    uint32_t face_count;
    size_t face_cap;
    bool failed;
} FaceList;

typedef struct {
    bool ccw, solid, convex;
    float crease_angle;
    bool lit_allowed;
} FaceOptions;

void face_list_init(FaceList *fl, const float *points, uint32_t point_count,
                    bool normals, bool colors, bool texcoords);
void face_list_begin_face(FaceList *fl);
/* A corner on point p (p < point_count, checked by the caller); n, c, tc
 * as chosen at init (unused ones may be NULL). */
void face_list_corner(FaceList *fl, uint32_t p, const float n[3], const float c[3],
                      const float tc[2]);
/* False (and *out empty) when out of memory or over MESH_MAX_VERTICES. */
bool face_list_to_mesh(FaceList *fl, const FaceOptions *opt, Mesh *out);
void face_list_free(FaceList *fl);
/* One past face f's last corner. */
uint32_t face_list_face_end(const FaceList *fl, uint32_t f);

/* What a builder has beside its node: where Text finds glyphs, and
 * where warnings go (diags may be NULL), about statement (the geometry
 * node as named, before mesh_resolve) in file. */
typedef struct {
    Fonts *fonts;
    DiagList *diags;
    const char *file;
    const Node *statement;
} MeshEnv;

/* The builders, one per node type (mesh_primitives.c, mesh_faceset.c,
 * mesh_grid.c, mesh_extrusion.c, mesh_lines.c, mesh_text.c). n is
 * already resolved. */
bool mesh_build_box(const Node *n, const MeshEnv *env, Mesh *out);
bool mesh_build_sphere(const Node *n, const MeshEnv *env, Mesh *out);
bool mesh_build_cone(const Node *n, const MeshEnv *env, Mesh *out);
bool mesh_build_cylinder(const Node *n, const MeshEnv *env, Mesh *out);
bool mesh_build_indexed_face_set(const Node *n, const MeshEnv *env, Mesh *out);
bool mesh_build_elevation_grid(const Node *n, const MeshEnv *env, Mesh *out);
bool mesh_build_extrusion(const Node *n, const MeshEnv *env, Mesh *out);
bool mesh_build_indexed_line_set(const Node *n, const MeshEnv *env, Mesh *out);
bool mesh_build_point_set(const Node *n, const MeshEnv *env, Mesh *out);
bool mesh_build_text(const Node *n, const MeshEnv *env, Mesh *out);

#endif
