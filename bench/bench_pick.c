/* bench_pick: picking and collision queries on the CPU (issue 10: a pick
 * on a 1,000,000-triangle mesh under 2 ms, median).
 *
 *   bench_pick [QUERIES [RUNS [WORLD.wrl]]]    (defaults 10000, 5)
 *
 * The mesh: the first geometry of WORLD (a Shape's, as in gen_worlds'
 * big_ifs.wrl), or else the 1000 x 500 quad grid of 1,000,000 triangles
 * that bench_snap draws as world (ii), generated in memory; meshed by
 * mesh_build, as the renderer meshes it. It prints:
 *   build:   median wall and CPU time of RUNS mesh_bvh_build calls, and
 *            the bytes the tree holds;
 *   ray:     per-query median (and 99th percentile, maximum) over QUERIES
 *            rays, each from a uniformly random point of the sphere round
 *            the bounding box's centre with the box's diagonal for radius
 *            (twice the box's own) through a random point of the box,
 *            tmax infinite; the rays that miss again on their own;
 *   nearest: the same over points in the box grown by 10%, any radius;
 *   sweep:   spheres of 1% of the box's diagonal along segments from
 *            the ray origins to the ray targets.
 * Every random draw comes from one fixed-seed generator, so every run
 * asks the same questions. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, open_memstream */

#include "../src/core/parser.h"
#include "../src/nodes/catalog.h"
#include "../src/nodes/mesh.h"
#include "../src/nodes/mesh_bvh.h"
#include "bench_clock.h"
#include "bench_mesh.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double seconds(void) { return clock_seconds(CLOCK_MONOTONIC); }

/* bench_snap's world (ii), lights left out: the same 1,000,000 triangles */
static char *big_mesh_world(size_t *len)
{
    char *buf;
    FILE *f = open_memstream(&buf, len);
    fputs("#VRML V2.0 utf8\n", f);
    bench_write_big_mesh(f, "Appearance { material Material { } }");
    fclose(f);
    return buf;
}

/* xorshift64*, as gen_worlds */
static uint64_t rng_next(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return *s * 2685821657736338717ull;
}

static double rng_range(uint64_t *s, double lo, double hi)
{
    return lo + (hi - lo) * ((double)(rng_next(s) >> 11) / 9007199254740992.0);
}

static const Node *first_geometry(const Scene *s)
{
    for (size_t i = 0; i < s->statements.count; i++) {
        if (s->statements.items[i].kind != ST_NODE)
            continue;
        const Node *n = s->statements.items[i].u.node;
        if (strcmp(n->type->name, "Shape") == 0) {
            int g = node_type_field(n->type, "geometry");
            return g >= 0 ? n->values[g].u.node : NULL;
        }
        return n;
    }
    return NULL;
}

static void report(const char *what, double *t, int n, int hits)
{
    double max = 0.0;
    for (int k = 0; k < n; k++)
        max = fmax(max, t[k]);
    double med = median_of(t, n); /* sorts t */
    printf("%-8s median %.2f us, p99 %.2f us, max %.2f us", what, med * 1e6, t[(int)ceil(0.99 * (n - 1))] * 1e6,
           max * 1e6);
    if (hits >= 0)
        printf(", %d of %d hit (%.0f%%)", hits, n, 100.0 * hits / n);
    printf("\n");
}

int main(int argc, char **argv)
{
    int queries = argc > 1 ? atoi(argv[1]) : 10000, runs = argc > 2 ? atoi(argv[2]) : 5;
    const char *file = argc > 3 ? argv[3] : NULL;
    if (queries < 1 || runs < 1) {
        fprintf(stderr, "usage: bench_pick [QUERIES [RUNS [WORLD.wrl]]]\n");
        return 2;
    }
    Registry reg;
    DiagList d;
    registry_init(&reg);
    diag_init(&d);
    if (!catalog_register(&reg, &d))
        return 1;
    Scene *s;
    if (file) {
        s = vrml_parse_file(&reg, file, &d);
    } else {
        size_t len;
        char *text = big_mesh_world(&len);
        s = vrml_parse_memory(&reg, "grid.wrl", text, len, &d);
        free(text);
    }
    Mesh m;
    if (!s || !first_geometry(s) || !mesh_build(first_geometry(s), NULL, &m, &d, file)) {
        diag_print(&d, stderr);
        return 1;
    }
    scene_free(s);
    size_t mesh_bytes = (size_t)m.vertex_count * sizeof(float) * 8 + (size_t)m.index_count * sizeof(uint32_t);
    printf("mesh     %s: %u triangles, %u vertices (%.1f MiB)\n", file ? file : "1000 x 500 grid (bench_snap ii)",
           m.index_count / 3, m.vertex_count, mesh_bytes / 1048576.0);

    double *t = malloc(sizeof *t * (size_t)(queries > runs ? queries : runs));
    double *cpu = malloc(sizeof *cpu * (size_t)runs);
    MeshBvh *b = NULL;
    for (int k = 0; k < runs; k++) {
        mesh_bvh_free(b);
        double t0 = seconds(), c0 = clock_seconds(CLOCK_PROCESS_CPUTIME_ID);
        b = mesh_bvh_build(&m);
        t[k] = seconds() - t0;
        cpu[k] = clock_seconds(CLOCK_PROCESS_CPUTIME_ID) - c0;
        if (!b) {
            fprintf(stderr, "mesh_bvh_build failed\n");
            return 1;
        }
    }
    /* CPU time too: on a shared machine wall time counts the waits */
    double build = median_of(t, runs);
    printf("build    median %.1f ms of %d (min %.1f ms), CPU %.1f ms; %zu bytes (%.1f MiB, %.1f a triangle)\n",
           build * 1e3, runs, t[0] * 1e3, median_of(cpu, runs) * 1e3, mesh_bvh_bytes(b),
           mesh_bvh_bytes(b) / 1048576.0, (double)mesh_bvh_bytes(b) / mesh_bvh_triangle_count(b));
    free(cpu);

    double lo[3], hi[3], centre[3], diag = 0.0;
    for (int a = 0; a < 3; a++) {
        lo[a] = m.bbox_min[a];
        hi[a] = m.bbox_max[a];
        centre[a] = 0.5 * (lo[a] + hi[a]);
        diag += (hi[a] - lo[a]) * (hi[a] - lo[a]);
    }
    diag = sqrt(diag);
    double (*origin)[3] = malloc(sizeof *origin * (size_t)queries), (*target)[3] = malloc(sizeof *target * (size_t)queries);
    uint64_t seed = 0x9e3779b97f4a7c15ull;
    for (int k = 0; k < queries; k++) {
        /* a uniform direction (by rejection), at twice the box's radius */
        double u[3], n2;
        do {
            for (int a = 0; a < 3; a++)
                u[a] = rng_range(&seed, -1.0, 1.0);
            n2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
        } while (n2 > 1.0 || n2 < 1e-6);
        for (int a = 0; a < 3; a++) {
            origin[k][a] = centre[a] + diag * u[a] / sqrt(n2);
            target[k][a] = rng_range(&seed, lo[a], hi[a]);
        }
    }

    int hits = 0, misses = 0;
    double checksum = 0.0; /* printed, so no query can be optimised away */
    double *miss = malloc(sizeof *miss * (size_t)queries);
    for (int k = 0; k < queries; k++) {
        double dir[3];
        for (int a = 0; a < 3; a++)
            dir[a] = target[k][a] - origin[k][a];
        BvhHit h;
        double t0 = seconds();
        bool hit = mesh_bvh_ray(b, origin[k], dir, INFINITY, &h);
        t[k] = seconds() - t0;
        hits += hit;
        checksum += hit ? h.t : 0.0;
        if (!hit)
            miss[misses++] = t[k];
    }
    report("ray", t, queries, hits);
    /* a miss through the box, which has no hit to stop at */
    if (misses)
        report("  misses", miss, misses, -1);
    free(miss);

    for (int k = 0; k < queries; k++) {
        double p[3], dist, c[3];
        for (int a = 0; a < 3; a++)
            p[a] = rng_range(&seed, lo[a] - 0.1 * (hi[a] - lo[a]), hi[a] + 0.1 * (hi[a] - lo[a]));
        double t0 = seconds();
        bool found = mesh_bvh_nearest(b, p, INFINITY, &dist, c);
        t[k] = seconds() - t0;
        checksum += found ? dist : 0.0;
    }
    report("nearest", t, queries, -1);

    hits = 0;
    for (int k = 0; k < queries; k++) {
        double t0 = seconds();
        double f = mesh_bvh_sweep(b, origin[k], target[k], 0.01 * diag);
        t[k] = seconds() - t0;
        hits += f <= 1.0;
        checksum += f <= 1.0 ? f : 0.0;
    }
    report("sweep", t, queries, hits);
    printf("checksum %.6f\n", checksum);

    free(origin);
    free(target);
    free(t);
    mesh_bvh_free(b);
    mesh_free(&m);
    registry_free(&reg);
    diag_free(&d);
    return 0;
}
