/* coordIndex-style index runs and the attributes indexed along them
 * (6.23 items 4-7, 6.24 items 1-2; mesh.h). */
#include "mesh.h"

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
