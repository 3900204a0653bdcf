/* Polygon triangulation for the convex FALSE faces of IndexedFaceSet and
 * Extrusion caps (4.6.3.4): ear clipping of a planar, possibly concave,
 * simple polygon, projected onto the dominant plane of its Newell normal.
 * Degenerate input (collinear runs, repeated points, self-intersection:
 * undefined in the spec) still gives triangles inside the corner list and
 * always terminates. */
#ifndef VRML_TRIANGULATE_H
#define VRML_TRIANGULATE_H

#include <stddef.h>
#include <stdint.h>

/* The Newell normal (not normalised; zero for a degenerate polygon) of
 * the polygon whose k-th corner is points[3*corner_points[k]]. Its sense
 * follows the right hand rule over the corners in order. */
void polygon_newell_normal(const float *points, const uint32_t *corner_points, size_t n,
                           double normal[3]);

/* Triangulates the polygon of n corners (as above) into at most n-2
 * triangles, written to tris as corner numbers (0..n-1), three per
 * triangle, each wound like the polygon (counter-clockwise about its
 * Newell normal). Zero-area triangles are left out. Returns the number of
 * triangles, or -1 when memory runs out. */
long triangulate_polygon(const float *points, const uint32_t *corner_points, size_t n,
                         uint32_t *tris);

#endif
