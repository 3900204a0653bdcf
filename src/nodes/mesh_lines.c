/* IndexedLineSet (6.24) and PointSet (6.36): unlit (4.14), untextured,
 * no normals. Each polyline corner gets its own vertex, so a colour per
 * polyline never bleeds into the next one at a shared coordinate.
 *
 * A coordIndex entry outside the Coordinate node drops that corner (the
 * polyline joins its neighbours); a polyline left with fewer than two
 * corners draws nothing but keeps its number for per-polyline colours.
 * A Color node that does not cover every drawn vertex (or point) is
 * ignored as a whole (undefined in 6.24, 6.36). */
#include "mesh.h"

#include "catalog.h"

bool mesh_build_indexed_line_set(const Node *n, const MeshEnv *env, Mesh *out)
{
    (void)env;
    size_t point_count;
    const float *points = mesh_property(n, F_IndexedLineSet_coord, STANDARD_Coordinate, F_Coordinate_point,
                                        &point_count);
    IndexRuns runs = { .point_count = point_count };
    runs.index = mesh_ints(n, F_IndexedLineSet_coordIndex, &runs.count);
    IndexedAttribute color = indexed_attribute(n, &runs, 2, F_IndexedLineSet_color, STANDARD_Color, F_Color_color,
                                               F_IndexedLineSet_colorIndex, F_IndexedLineSet_colorPerVertex);
    MeshBuilder b;
    mesh_builder_init(&b, false, color.usable, false);
    size_t pos = 0, begin, end;
    for (size_t f = 0; index_runs_next(&runs, &pos, &begin, &end); f++) {
        if (index_runs_good_corners(&runs, begin, end) < 2)
            continue;
        bool first = true;
        for (size_t k = begin; k < end; k++) {
            if (!index_runs_corner_ok(&runs, k))
                continue;
            const float *c = color.usable ? color.values + 3 * indexed_attribute_at(&color, k, f) : NULL;
            uint32_t v = mesh_builder_vertex(&b, points + 3 * (size_t)runs.index[k], NULL, c, NULL);
            if (!first) {
                mesh_builder_index(&b, v - 1);
                mesh_builder_index(&b, v);
            }
            first = false;
        }
    }
    return mesh_builder_finish(&b, MESH_LINES, false, true, false, out);
}

bool mesh_build_point_set(const Node *n, const MeshEnv *env, Mesh *out)
{
    (void)env;
    size_t point_count, color_count;
    const float *points = mesh_property(n, F_PointSet_coord, STANDARD_Coordinate, F_Coordinate_point, &point_count);
    const float *colors = mesh_property(n, F_PointSet_color, STANDARD_Color, F_Color_color, &color_count);
    bool with_colors = colors && color_count >= point_count;
    MeshBuilder b;
    mesh_builder_init(&b, false, with_colors, false);
    for (size_t k = 0; k < point_count && !b.failed; k++) {
        uint32_t v = mesh_builder_vertex(&b, points + 3 * k, NULL, with_colors ? colors + 3 * k : NULL, NULL);
        mesh_builder_index(&b, v);
    }
    return mesh_builder_finish(&b, MESH_POINTS, false, true, false, out);
}
