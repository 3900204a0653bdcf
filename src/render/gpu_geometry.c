/* Meshes, batches and culled index buffers on the GPU (gpu_geometry.h). */
#include "gpu_geometry.h"

#include "../nodes/fonts.h"

#include "../core/alloc.h"

#include <stdlib.h>
#include <string.h>

static void drop_culled(Culled *c)
{
    for (int k = 0; k < CULLED_VIEWS; k++) {
        glDeleteBuffers(1, &c->views[k].ebo);
        free(c->views[k].kept);
        free(c->views[k].part_ends);
        free(c->views[k].dirty);
    }
}

static void drop_mesh(GpuMesh *m)
{
    if (m->failed)
        return; /* nothing on the GPU */
    glDeleteVertexArrays(1, &m->vao);
    glDeleteBuffers(5, m->buffers);
    drop_culled(&m->culled);
    free(m->facts.cpu_positions);
    free(m->facts.cpu_normals);
    free(m->facts.cpu_indices);
    free(m->cpu_texcoords);
}

static void drop_batch(GpuBatch *b)
{
    glDeleteVertexArrays(1, &b->vao);
    glDeleteBuffers(2, b->buffers);
    drop_culled(&b->culled);
    free(b->positions);
    free(b->indices);
    free(b->part_sigs);
    free(b->ranges);
}

void gpu_geometry_init(GpuGeometry *g) { memset(g, 0, sizeof *g); }

void gpu_geometry_reset(GpuGeometry *g)
{
    for (size_t k = 0; k < g->nmeshes; k++)
        drop_mesh(&g->meshes[k]);
    for (size_t k = 0; k < g->nbatches; k++)
        drop_batch(&g->batches[k]);
    g->nmeshes = g->nbatches = 0;
    if (g->index_cap)
        memset(g->index_keys, 0, g->index_cap * sizeof *g->index_keys);
}

void gpu_geometry_free(GpuGeometry *g)
{
    gpu_geometry_reset(g);
    free(g->meshes);
    free(g->batches);
    free(g->index_keys);
    free(g->index_slots);
    fonts_free(g->fonts);
    memset(g, 0, sizeof *g);
}

/* The mesh index: thousands of shapes must not search the cache. Key 0
 * (scene serials start at 1) marks a free slot. The map is internal; its
 * order reaches nothing. */
static size_t index_pos(const GpuGeometry *g, uint64_t key)
{
    size_t k = (size_t)(key * 0x9E3779B97F4A7C15ull >> 17) & (g->index_cap - 1);
    while (g->index_keys[k] && g->index_keys[k] != key)
        k = (k + 1) & (g->index_cap - 1);
    return k;
}

/* Fills the map again after slots moved or it grew. A map big enough is
 * refilled in place, so that after meshes were dropped (the map never
 * needs to grow then) it cannot fail and be left naming old slots. */
static bool index_rebuild(GpuGeometry *g)
{
    size_t cap = 64;
    while (cap < g->nmeshes * 2 + 2)
        cap *= 2;
    if (g->index_cap >= cap) {
        memset(g->index_keys, 0, g->index_cap * sizeof *g->index_keys);
    } else {
        uint64_t *keys = calloc(cap, sizeof *keys);
        size_t *slots = calloc(cap, sizeof *slots);
        if (!keys || !slots) {
            free(keys);
            free(slots);
            return false;
        }
        free(g->index_keys);
        free(g->index_slots);
        g->index_keys = keys;
        g->index_slots = slots;
        g->index_cap = cap;
    }
    for (size_t k = 0; k < g->nmeshes; k++) {
        size_t p = index_pos(g, g->meshes[k].facts.key);
        g->index_keys[p] = g->meshes[k].facts.key;
        g->index_slots[p] = k;
    }
    return true;
}

void gpu_geometry_begin_frame(GpuGeometry *g)
{
    for (size_t k = 0; k < g->nmeshes; k++)
        g->meshes[k].used = false;
    for (size_t k = 0; k < g->nbatches; k++)
        g->batches[k].used = false;
}

bool gpu_geometry_end_frame(GpuGeometry *g)
{
    for (size_t k = 0; k < g->nbatches;) {
        if (!g->batches[k].used) {
            drop_batch(&g->batches[k]);
            g->batches[k] = g->batches[--g->nbatches];
        } else {
            k++;
        }
    }
    /* meshes of geometry no longer drawn are dropped */
    bool moved = false;
    for (size_t k = 0; k < g->nmeshes;) {
        if (!g->meshes[k].used && !g->meshes[k].failed) {
            drop_mesh(&g->meshes[k]);
            g->meshes[k] = g->meshes[--g->nmeshes];
            moved = true;
        } else {
            k++;
        }
    }
    return !moved || index_rebuild(g);
}

/* The mesh's GL buffers, from its arrays (colors may be NULL). */
static void upload_gl(GpuMesh *slot, const float *positions, const float *normals, const float *colors,
                      const float *texcoords, uint32_t vertex_count, const uint32_t *indices, uint32_t index_count)
{
    glGenVertexArrays(1, &slot->vao);
    glBindVertexArray(slot->vao);
    glGenBuffers(5, slot->buffers);
    const float *arrays[4] = { positions, normals, colors, texcoords };
    const int widths[4] = { 3, 3, 3, 2 };
    for (int a = 0; a < 4; a++) {
        if (!arrays[a]) {
            glDisableVertexAttribArray((GLuint)a);
            continue;
        }
        glBindBuffer(GL_ARRAY_BUFFER, slot->buffers[a]);
        glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(vertex_count * (size_t)widths[a] * sizeof(float)), arrays[a],
                     GL_STATIC_DRAW);
        glVertexAttribPointer((GLuint)a, widths[a], GL_FLOAT, GL_FALSE, 0, NULL);
        glEnableVertexAttribArray((GLuint)a);
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, slot->buffers[4]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(index_count * sizeof(uint32_t)), indices, GL_STATIC_DRAW);
    glBindVertexArray(0);
}

/* The mesh's facts, and for triangles a CPU copy (positions and indices
 * for culling; normals too for batching). A mesh that may be batched
 * (small, triangles, no colours) goes to GL only when it is first drawn
 * on its own (gpu_mesh_on_gpu): the 10,000 boxes of a batch would
 * otherwise hold 10,000 vertex arrays and 50,000 buffers no draw reads
 * (issue 15); its texture coordinates wait on the CPU till then. */
static void upload(GpuMesh *slot, const Mesh *m)
{
    MeshFacts *f = &slot->facts;
    f->primitive = m->primitive;
    f->solid = m->solid;
    f->index_count = m->index_count;
    f->has_colors = m->colors != NULL;
    f->has_normals = slot->has_normals = m->normals != NULL;
    memcpy(f->bbox_min, m->bbox_min, sizeof f->bbox_min);
    memcpy(f->bbox_max, m->bbox_max, sizeof f->bbox_max);
    bool batchable = m->primitive == MESH_TRIANGLES && !m->colors && m->vertex_count <= BATCH_MAX_MESH_VERTICES;
    if (m->primitive == MESH_TRIANGLES) {
        size_t pv = (size_t)m->vertex_count * 3 * sizeof(float), pt = (size_t)m->vertex_count * 2 * sizeof(float);
        f->cpu_positions = malloc(pv ? pv : 1);
        f->cpu_normals = m->normals && batchable ? malloc(pv ? pv : 1) : NULL;
        f->cpu_indices = malloc(m->index_count ? m->index_count * sizeof(uint32_t) : 1);
        slot->cpu_texcoords = m->texcoords && batchable ? malloc(pt ? pt : 1) : NULL;
        if (f->cpu_positions && f->cpu_indices && (!m->normals || !batchable || f->cpu_normals) &&
            (!m->texcoords || !batchable || slot->cpu_texcoords)) {
            if (pv) {
                memcpy(f->cpu_positions, m->positions, pv);
                if (f->cpu_normals)
                    memcpy(f->cpu_normals, m->normals, pv);
                if (slot->cpu_texcoords)
                    memcpy(slot->cpu_texcoords, m->texcoords, pt);
            }
            if (m->index_count)
                memcpy(f->cpu_indices, m->indices, m->index_count * sizeof(uint32_t));
            f->cpu_vertices = m->vertex_count;
        } else {
            free(f->cpu_positions);
            free(f->cpu_normals);
            free(f->cpu_indices);
            free(slot->cpu_texcoords);
            f->cpu_positions = f->cpu_normals = slot->cpu_texcoords = NULL;
            f->cpu_indices = NULL;
            batchable = false;
        }
    }
    if (!batchable)
        upload_gl(slot, m->positions, m->normals, m->colors, m->texcoords, m->vertex_count, m->indices,
                  m->index_count);
}

void gpu_mesh_on_gpu(GpuMesh *gm)
{
    if (gm->vao || gm->failed)
        return;
    const MeshFacts *f = &gm->facts;
    upload_gl(gm, f->cpu_positions, f->cpu_normals, NULL, gm->cpu_texcoords, f->cpu_vertices, f->cpu_indices,
              f->index_count);
    free(gm->cpu_texcoords);
    gm->cpu_texcoords = NULL;
}

size_t gpu_mesh_for(GpuGeometry *g, const Node *n, DiagList *diags, const char *file)
{
    uint64_t key = node_key(n);
    uint32_t sig = mesh_signature(n);
    size_t slot = NO_INDEX;
    if (g->index_cap) {
        size_t p = index_pos(g, key);
        if (g->index_keys[p])
            slot = g->index_slots[p];
    }
    if (slot != NO_INDEX && g->meshes[slot].facts.signature == sig) {
        g->meshes[slot].used = true;
        return g->meshes[slot].failed ? NO_INDEX : slot;
    }
    /* a failure warned of is not warned of again as the node changes */
    bool warned = slot != NO_INDEX && g->meshes[slot].warned;
    if (!g->fonts)
        g->fonts = fonts_new(); /* NULL (out of memory): no Text */
    Mesh m;
    bool built = mesh_build(n, g->fonts, &m, warned ? NULL : diags, file);
    if (slot == NO_INDEX) {
        if (!GROW(g->meshes, g->meshes_cap, g->nmeshes + 1, 64)) {
            mesh_free(&m);
            return NO_INDEX;
        }
        slot = g->nmeshes++;
        g->meshes[slot].facts.key = key;
        if (g->nmeshes * 2 + 2 > g->index_cap) {
            if (!index_rebuild(g)) {
                g->nmeshes--;
                mesh_free(&m);
                return NO_INDEX;
            }
        } else {
            size_t p = index_pos(g, key);
            g->index_keys[p] = key;
            g->index_slots[p] = slot;
        }
    } else {
        drop_mesh(&g->meshes[slot]);
    }
    GpuMesh *s = &g->meshes[slot];
    memset(s, 0, sizeof *s);
    s->facts.key = key;
    s->facts.signature = sig;
    s->used = true;
    s->failed = !built;
    s->warned = warned || (!built && diags);
    if (!built)
        return NO_INDEX;
    upload(s, &m);
    mesh_free(&m);
    return slot;
}

/* Writes again the vertices of the parts that changed, in runs of
 * neighbours, into the GPU buffer and the CPU positions (which culling
 * reads: its index lists are made again). False when out of memory (the
 * batch is as it was, and a new one is merged). */
static bool batch_update(GpuBatch *b, const BatchPart *parts, const uint64_t *sigs, size_t n)
{
    size_t vertices = 0;
    for (size_t k = 0; k < n; k++)
        vertices += parts[k].vertex_count;
    if (!b->positions || vertices != b->vertex_count)
        return false;
    float *run = NULL;
    size_t run_cap = 0;
    bool ok = true;
    glBindBuffer(GL_ARRAY_BUFFER, b->buffers[0]);
    size_t base = 0;
    for (size_t k = 0; k < n && ok;) {
        if (sigs[k] == b->part_sigs[k]) {
            base += parts[k++].vertex_count;
            continue;
        }
        /* a run of changed parts from k, one upload */
        size_t end = k, count = 0;
        while (end < n && (end == k || sigs[end] != b->part_sigs[end]))
            count += parts[end++].vertex_count;
        size_t floats = count * BATCH_FLOATS;
        if (floats > run_cap) {
            float *grown = realloc(run, floats * sizeof *run);
            if (!grown) {
                ok = false;
                break;
            }
            run = grown;
            run_cap = floats;
        }
        size_t at = 0;
        for (size_t j = k; j < end; j++) {
            batch_write_part(&parts[j], run + at * BATCH_FLOATS);
            at += parts[j].vertex_count;
        }
        glBufferSubData(GL_ARRAY_BUFFER, (GLintptr)(base * BATCH_FLOATS * sizeof(float)),
                        (GLsizeiptr)(floats * sizeof(float)), run);
        for (size_t v = 0; v < count; v++)
            memcpy(b->positions + 3 * (base + v), run + v * BATCH_FLOATS, 3 * sizeof(float));
        base += count;
        k = end;
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    free(run);
    /* the views culled before: the parts that moved are culled again */
    for (int v = 0; v < CULLED_VIEWS; v++) {
        CulledView *cv = &b->culled.views[v];
        if (!ok || !cv->dirty) {
            cv->valid = false;
            continue;
        }
        for (size_t k = 0; k < n; k++)
            if (sigs[k] != b->part_sigs[k])
                cv->dirty[k] = cv->any_dirty = true;
    }
    if (ok)
        memcpy(b->part_sigs, sigs, n * sizeof *sigs);
    else /* half written: it matches nothing now, and goes at the frame's end */
        b->signature = b->layout = 0;
    return ok;
}

/* The batch being made cannot be (no memory): it goes, and its shapes
 * draw on their own. */
static size_t abandon_last_batch(GpuGeometry *g, uint32_t *indices, BatchPart *parts)
{
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    drop_batch(&g->batches[--g->nbatches]);
    free(indices);
    free(parts);
    return NO_INDEX;
}

size_t gpu_batch_for(GpuGeometry *g, const Draw *draws, size_t n)
{
    BatchPart *parts = malloc(n * sizeof *parts);
    uint64_t *sigs = malloc(n * sizeof *sigs);
    if (!parts || !sigs) {
        free(parts);
        free(sigs);
        return NO_INDEX;
    }
    for (size_t k = 0; k < n; k++) {
        plan_batch_part(&draws[k], &parts[k]);
        sigs[k] = batch_part_signature(&parts[k]);
    }
    uint64_t sig = batch_signature(sigs, n);
    size_t found = NO_INDEX;
    for (size_t k = 0; k < g->nbatches && found == NO_INDEX; k++)
        if (g->batches[k].signature == sig && !g->batches[k].used)
            found = k;
    /* the same shapes, some moved or recoloured: only their vertices are
     * written again (issue 15: a batch of 10,000 shapes of which 1,000
     * move is not merged anew every frame) */
    uint64_t shape = batch_layout(parts, n);
    for (size_t k = 0; k < g->nbatches && found == NO_INDEX; k++)
        if (g->batches[k].layout == shape && g->batches[k].nparts == n && !g->batches[k].used &&
            batch_update(&g->batches[k], parts, sigs, n)) {
            g->batches[k].signature = sig;
            found = k;
        }
    uint32_t nv = 0, ni = 0;
    uint32_t *indices = found == NO_INDEX && batch_size(parts, n, &nv, &ni) && nv ? malloc(ni * sizeof *indices + 1)
                                                                                    : NULL;
    if (found != NO_INDEX || !indices || !GROW(g->batches, g->batches_cap, g->nbatches + 1, 8)) {
        if (found != NO_INDEX)
            g->batches[found].used = true;
        free(indices);
        free(parts);
        free(sigs);
        return found;
    }
    GpuBatch *b = &g->batches[g->nbatches++];
    memset(b, 0, sizeof *b);
    b->signature = sig;
    b->layout = shape;
    b->used = true;
    b->part_sigs = sigs;
    b->nparts = n;
    /* the parts' ranges, when each holds whole triangles (else it is
     * culled whole) */
    b->ranges = malloc((n + 1) * sizeof *b->ranges);
    BatchRange at = { 0, 0 };
    for (size_t k = 0; k < n && b->ranges; k++) {
        b->ranges[k] = at;
        at.first_index += parts[k].index_count;
        at.first_vertex += parts[k].vertex_count;
        if (parts[k].index_count % 3) {
            free(b->ranges);
            b->ranges = NULL;
        }
    }
    if (b->ranges)
        b->ranges[n] = at;
    b->index_count = (GLsizei)ni;
    glGenVertexArrays(1, &b->vao);
    glBindVertexArray(b->vao);
    glGenBuffers(2, b->buffers);
    glBindBuffer(GL_ARRAY_BUFFER, b->buffers[0]);
    /* (merging into a mapped buffer instead costs llvmpipe 2x on every
     * later glBufferSubData of it: measured, issue 15) */
    size_t bytes = (size_t)nv * BATCH_FLOATS * sizeof(float);
    float *vertices = malloc(bytes);
    if (!vertices)
        return abandon_last_batch(g, indices, parts);
    batch_merge(parts, n, vertices, indices);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)bytes, vertices, GL_STATIC_DRAW);
    /* the positions and indices stay for culling (none: it draws all) */
    b->positions = malloc((size_t)nv * 3 * sizeof(float));
    for (uint32_t v = 0; b->positions && v < nv; v++)
        memcpy(b->positions + 3 * (size_t)v, vertices + (size_t)v * BATCH_FLOATS, 3 * sizeof(float));
    free(vertices);
    static const struct { GLuint attr; int width, offset; } layout[] = {
        { 0, 3, 0 }, { 1, 3, 3 }, { 4, 3, 6 }, { 5, 3, 9 }, { 6, 3, 12 }, { 7, 3, 15 },
    };
    for (size_t k = 0; k < sizeof layout / sizeof layout[0]; k++) {
        glVertexAttribPointer(layout[k].attr, layout[k].width, GL_FLOAT, GL_FALSE, BATCH_FLOATS * sizeof(float),
                              (const void *)(uintptr_t)(layout[k].offset * sizeof(float)));
        glEnableVertexAttribArray(layout[k].attr);
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b->buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(ni * sizeof(uint32_t)), indices, GL_STATIC_DRAW);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    if (b->positions) {
        b->indices = indices;
        b->vertex_count = nv;
    } else {
        free(indices);
    }
    free(parts);
    return g->nbatches - 1;
}

/* The slot of view sig's culled indices: a valid one kept for it, else
 * the next to make again (*fresh; marked invalid until made). */
static CulledView *view_slot(Culled *c, uint64_t sig, bool *fresh)
{
    for (int k = 0; k < CULLED_VIEWS; k++)
        if (c->views[k].valid && c->views[k].signature == sig) {
            *fresh = false;
            return &c->views[k];
        }
    CulledView *cv = &c->views[c->next++ % CULLED_VIEWS];
    cv->valid = false;
    cv->signature = sig;
    *fresh = true;
    return cv;
}

/* The kept indices into the view's own index buffer. */
static void upload_kept(CulledView *cv, const uint32_t *kept, size_t n)
{
    if (!cv->ebo)
        glGenBuffers(1, &cv->ebo);
    /* not through GL_ELEMENT_ARRAY_BUFFER: that is the VAO's */
    glBindBuffer(GL_COPY_WRITE_BUFFER, cv->ebo);
    glBufferData(GL_COPY_WRITE_BUFFER, (GLsizeiptr)(n ? n : 1) * (GLsizeiptr)sizeof *kept, kept, GL_STREAM_DRAW);
    glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
    cv->count = (GLsizei)n;
}

void gpu_culled_indices(Culled *c, bool cull, const CullView *view, const float *positions, uint32_t vertex_count,
                        const uint32_t *indices, GLsizei count, GLuint *ebo, GLsizei *n, size_t *culled)
{
    *n = count;
    if (!cull || !positions || !indices)
        return;
    bool fresh;
    CulledView *cv = view_slot(c, cull_view_signature(view), &fresh);
    if (fresh) {
        uint32_t *kept = malloc((count ? (size_t)count : 1) * sizeof *kept);
        size_t nk = kept ? cull_triangles(view, positions, 0, vertex_count, indices, (size_t)count, kept) : SIZE_MAX;
        if (nk != SIZE_MAX) {
            upload_kept(cv, kept, nk);
            cv->valid = true;
        }
        free(kept);
    }
    if (cv->valid) {
        *ebo = cv->ebo;
        *n = cv->count;
        *culled += (size_t)(count - *n) / 3;
    }
}

/* Culls the parts marked dirty in cv (all of them for a new view) and
 * copies the others' kept indices, then uploads them. False when out of
 * memory (cv is as it was). */
static bool cull_batch_parts(const GpuBatch *b, const CullView *view, CulledView *cv)
{
    uint32_t *kept = malloc((b->index_count ? (size_t)b->index_count : 1) * sizeof *kept);
    uint32_t *ends = malloc((b->nparts ? b->nparts : 1) * sizeof *ends);
    if (!kept || !ends) {
        free(kept);
        free(ends);
        return false;
    }
    size_t n = 0;
    uint32_t old_start = 0;
    for (size_t p = 0; p < b->nparts; p++) {
        const BatchRange *r = &b->ranges[p], *next = &b->ranges[p + 1];
        if (cv->dirty[p]) {
            size_t got = cull_triangles(view, b->positions, r->first_vertex, next->first_vertex - r->first_vertex,
                                        b->indices + r->first_index, next->first_index - r->first_index, kept + n);
            if (got == SIZE_MAX) {
                free(kept);
                free(ends);
                return false;
            }
            n += got;
        } else {
            uint32_t len = cv->part_ends[p] - old_start;
            memcpy(kept + n, cv->kept + old_start, len * sizeof *kept);
            n += len;
        }
        if (cv->part_ends) /* none yet: every part is dirty */
            old_start = cv->part_ends[p];
        ends[p] = (uint32_t)n;
    }
    upload_kept(cv, kept, n);
    free(cv->kept);
    free(cv->part_ends);
    cv->kept = kept;
    cv->part_ends = ends;
    memset(cv->dirty, 0, b->nparts);
    cv->any_dirty = false;
    return true;
}

void gpu_culled_batch_indices(GpuBatch *b, bool cull, const CullView *view, GLuint *ebo, GLsizei *n,
                              size_t *culled)
{
    *ebo = b->buffers[1];
    *n = b->index_count;
    if (!b->ranges) {
        gpu_culled_indices(&b->culled, cull, view, b->positions, b->vertex_count, b->indices, b->index_count, ebo,
                           n, culled);
        return;
    }
    if (!cull || !b->positions || !b->indices)
        return;
    bool fresh;
    CulledView *cv = view_slot(&b->culled, cull_view_signature(view), &fresh);
    if (fresh) { /* a new view: every part culled */
        if (!cv->dirty)
            cv->dirty = malloc(b->nparts ? b->nparts : 1);
        if (!cv->dirty)
            return;
        memset(cv->dirty, 1, b->nparts);
        cv->any_dirty = true;
    }
    if (cv->any_dirty) {
        cv->valid = cull_batch_parts(b, view, cv);
        if (!cv->valid)
            return;
    }
    *ebo = cv->ebo;
    *n = cv->count;
    *culled += (size_t)(b->index_count - *n) / 3;
}
