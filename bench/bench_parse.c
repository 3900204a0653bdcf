/* bench_parse: parse throughput and peak memory of one world.
 *
 *   bench_parse FILE [RUNS]     (RUNS defaults to 5)
 *
 * Parses FILE RUNS times with the standard catalogue and prints the median
 * wall time, the throughput (file bytes / median seconds), the peak RSS of
 * the process (getrusage ru_maxrss, which covers the catalogue and every
 * run, so it is the peak of one parse plus what stays allocated), the bytes
 * of the parsed MF arrays (sum of count * element size over every field of
 * every scene node) and the ratio of the two.
 *
 * It also prints the median CPU time (user + system) of the parses: on a
 * shared machine wall time includes waiting for the CPU, CPU time much
 * less so, which makes it the steadier figure to compare builds by. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, getrusage */

#include "../src/core/parser.h"
#include "../src/core/scene.h"
#include "../src/nodes/catalog.h"
#include "bench_clock.h"

#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>

static long peak_rss_kib(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss; /* KiB on Linux */
}

static size_t mf_array_bytes(const Scene *s)
{
    size_t bytes = 0;
    for (size_t k = 0; k < s->node_count; k++) {
        const Node *n = s->nodes[k];
        for (int f = 0; f < n->type->field_count; f++) {
            const Value *v = &n->values[f];
            if (value_type_is_mf(v->type))
                bytes += v->u.mf.count * value_mf_element_size(v->type);
        }
    }
    return bytes;
}

int main(int argc, char **argv)
{
    if (argc < 2 || argc > 3) {
        fputs("usage: bench_parse FILE [RUNS]\n", stderr);
        return 2;
    }
    int runs = argc == 3 ? atoi(argv[2]) : 5;
    if (runs < 1) {
        fputs("bench_parse: RUNS must be at least 1\n", stderr);
        return 2;
    }
    const char *path = argv[1];
    struct stat st;
    if (stat(path, &st) != 0) {
        perror(path);
        return 1;
    }

    DiagList diags;
    diag_init(&diags);
    Registry reg;
    registry_init(&reg);
    if (!catalog_register(&reg, &diags)) {
        diag_print(&diags, stderr);
        return 1;
    }
    long rss_before = peak_rss_kib();

    double *secs = malloc((size_t)runs * sizeof *secs);
    double *cpu = malloc((size_t)runs * sizeof *cpu);
    size_t arrays = 0, nodes = 0;
    long rss_first = 0;
    if (!secs || !cpu)
        return 1;
    for (int r = 0; r < runs; r++) {
        DiagList d;
        diag_init(&d);
        double c0 = clock_seconds(CLOCK_PROCESS_CPUTIME_ID);
        double t0 = clock_seconds(CLOCK_MONOTONIC);
        Scene *s = vrml_parse_file(&reg, path, &d);
        double t1 = clock_seconds(CLOCK_MONOTONIC);
        double c1 = clock_seconds(CLOCK_PROCESS_CPUTIME_ID);
        if (!s) {
            diag_print(&d, stderr);
            fprintf(stderr, "bench_parse: %s does not parse\n", path);
            return 1;
        }
        secs[r] = t1 - t0;
        cpu[r] = c1 - c0;
        if (r == 0)
            rss_first = peak_rss_kib();
        arrays = mf_array_bytes(s);
        nodes = s->node_count;
        scene_free(s);
        diag_free(&d);
    }
    double median = median_of(secs, runs), median_cpu = median_of(cpu, runs);
    long rss = peak_rss_kib();

    printf("file          %s\n", path);
    printf("bytes         %lld (%.2f MB)\n", (long long)st.st_size, (double)st.st_size / 1e6);
    printf("nodes         %zu\n", nodes);
    printf("runs          %d (min %.1f ms, max %.1f ms)\n", runs, secs[0] * 1e3, secs[runs - 1] * 1e3);
    printf("median        %.1f ms\n", median * 1e3);
    printf("throughput    %.1f MB/s\n", (double)st.st_size / 1e6 / median);
    printf("median CPU    %.1f ms (%.1f MB/s), min %.1f ms\n", median_cpu * 1e3,
           (double)st.st_size / 1e6 / median_cpu, cpu[0] * 1e3);
    printf("peak RSS      %.1f MiB (%.1f MiB after the first parse, %.1f MiB before it)\n",
           rss / 1024.0, rss_first / 1024.0, rss_before / 1024.0);
    printf("MF arrays     %zu bytes (%.1f MiB)\n", arrays, (double)arrays / 1048576.0);
    if (arrays)
        printf("RSS / arrays  %.2f (first parse %.2f)\n", (double)rss * 1024.0 / (double)arrays,
               (double)rss_first * 1024.0 / (double)arrays);
    free(secs);
    free(cpu);
    registry_free(&reg);
    diag_free(&diags);
    return 0;
}
