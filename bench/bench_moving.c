#define _POSIX_C_SOURCE 200809L /* clock_gettime, mkdtemp */
/* bench_moving: where a frame of a moving world goes (issue 15), by phase,
 * in one process at 640x480 through the code `vrml snap` runs.
 *
 *   bench_moving WORLD [FRAMES] [FIELDS] [WxH]
 *                (FRAMES: 30; FIELDS: T0.translation; 640x480)
 *
 * WORLD is gen_worlds' MOVING.wrl (10,000 shapes, 1,000 moved by routes)
 * or any other. The clock advances 0.1 s a frame from 0; after one warm-up
 * frame (meshes and batches built) it prints the median of each phase:
 * the event tick; render + readback (the scene walk, the draw, glFinish,
 * the pixels to RGB rows, as snapshot_draw does); the PNG; the SHA-256;
 * the log line, default (every field), with --fields FIELDS and with
 * --fields changed; and a whole snapshot as `snap --fields FIELDS` takes it.
 * Memory as it goes: the resident set (VmRSS) and the bytes malloc holds
 * (mallinfo2), after the libraries load, the parse, the GL context, the
 * first frame and the last. */
#include "../src/core/parser.h"
#include "../src/events/world.h"
#include "../src/nodes/catalog.h"
#include "../src/nodes/interaction.h"
#include "bench_clock.h"
#include "../src/render/context.h"
#include "../src/render/gl.h"
#include "../src/render/headless.h"
#include "../src/render/image_io.h"
#include "../src/render/sha256.h"
#include "../src/render/snapshot.h"
#include "../src/render/camera.h"

#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

enum { TICK, WALK, DRAW, FINISH, PNG, SHA, LOG_ALL, LOG_FIELDS, LOG_CHANGED, SNAPSHOT, PHASES };
static const char *const phase_names[PHASES] = {
    "event tick", "render: scene walk", "render: draw calls", "render: glFinish + readback", "PNG", "SHA-256",
    "log, every field", "log, --fields", "log, changed", "whole snapshot (--fields)",
};

static double now(void) { return clock_seconds(CLOCK_MONOTONIC); }

static void memory(const char *when)
{
    long rss_kb = -1;
    char line[256];
    FILE *f = fopen("/proc/self/status", "r");
    while (f && fgets(line, sizeof line, f))
        if (strncmp(line, "VmRSS:", 6) == 0)
            rss_kb = atol(line + 6);
    if (f)
        fclose(f);
    struct mallinfo2 mi = mallinfo2();
    printf("  memory %-22s resident %6.1f MB, malloc'd %6.1f MB\n", when, rss_kb / 1024.0,
           (double)(mi.uordblks + mi.hblkhd) / (1024.0 * 1024.0));
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_moving WORLD [FRAMES] [FIELDS] [WxH]\n");
        return 2;
    }
    int frames = argc > 2 ? atoi(argv[2]) : 30;
    int W = 640, H = 480;
    if (argc > 4 && (sscanf(argv[4], "%dx%d", &W, &H) != 2 || W < 1 || H < 1 || W > 8192 || H > 8192)) {
        fprintf(stderr, "bench_moving: a size is WxH\n");
        return 2;
    }
    char fields_spec[256], changed_spec[] = "changed";
    snprintf(fields_spec, sizeof fields_spec, "%s", argc > 3 ? argv[3] : "T0.translation");
    if (frames < 1)
        frames = 1;
    memory("at start (libraries)");
    Registry reg;
    DiagList d;
    registry_init(&reg);
    diag_init(&d);
    catalog_register(&reg, &d);
    Scene *s = vrml_parse_file(&reg, argv[1], &d);
    SimClock clock;
    sim_clock_init(&clock, 0);
    World *w = s ? world_new(s, &clock.base) : NULL;
    memory("after parse + world");
    OffscreenContext *ctx = s ? offscreen_new(W, H, &d) : NULL;
    Headless h;
    char dir[] = "/tmp/vrml-bench-moving-XXXXXX";
    if (!ctx || !w || !interaction_attach(w, W, H) || !headless_init(&h, NULL, &d) || !mkdtemp(dir)) {
        diag_print(&d, stderr);
        return 1;
    }
    diag_free(&d);
    memory("with the GL context");
    FILE *sink_file = fopen("/dev/null", "w");
    SnapshotLog all, listed, changed, snap_log;
    snapshot_log_init(&all, sink_file);
    snapshot_log_init(&listed, sink_file);
    snapshot_log_init(&changed, sink_file);
    snapshot_log_init(&snap_log, sink_file);
    char snap_spec[256];
    snprintf(snap_spec, sizeof snap_spec, "%s", fields_spec);
    if (!sink_file || !snapshot_log_set_fields(&listed, fields_spec) ||
        !snapshot_log_set_fields(&changed, changed_spec) || !snapshot_log_set_fields(&snap_log, snap_spec))
        return 1;
    SnapshotSink sink = { dir, &snap_log };
    double *times[PHASES];
    for (int p = 0; p < PHASES; p++)
        times[p] = calloc((size_t)frames, sizeof(double));
    unsigned char *rgb = malloc((size_t)W * (size_t)H * 3);
    char png[400];
    snprintf(png, sizeof png, "%s/frame.png", dir);
    for (int k = -1; k < frames; k++) {
        double t[PHASES + 1];
        sim_clock_set(&clock, (k + 1) * 0.1);
        t[0] = now();
        world_tick(w);
        t[1] = now();
        Frame f;
        if (!interaction_frame(w, &f))
            return 1;
        t[2] = now();
        if (!headless_draw(&h, &f, W, H, &d))
            return 1;
        t[3] = now();
        glFinish();
        const unsigned char *px = offscreen_pixels(ctx);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                memcpy(rgb + ((size_t)y * (size_t)W + (size_t)x) * 3,
                       px + ((size_t)(H - 1 - y) * (size_t)W + (size_t)x) * 4, 3);
        t[4] = now();
        char err[256], digest[65];
        image_write_png_rgb8(png, rgb, W, H, err, sizeof err);
        t[5] = now();
        sha256_hex(rgb, (size_t)W * (size_t)H * 3, digest);
        t[6] = now();
        bool headlight = camera_headlight_on(&f);
        snapshot_log_write(&all, k + 1, (k + 1) * 0.1, "frame.png", digest, w, s, &f, headlight);
        t[7] = now();
        snapshot_log_write(&listed, k + 1, (k + 1) * 0.1, "frame.png", digest, w, s, &f, headlight);
        t[8] = now();
        snapshot_log_write(&changed, k + 1, (k + 1) * 0.1, "frame.png", digest, w, s, &f, headlight);
        t[9] = now();
        frame_free(&f);
        snapshot_take(&h, ctx, &sink, 0, (k + 1) * 0.1, w, s, W, H, 1, rgb, &d);
        t[10] = now();
        if (k < 0)
            memory("after the first frame");
        if (k >= 0)
            for (int p = 0; p < PHASES; p++)
                times[p][k] = t[p + 1] - t[p];
        diag_free(&d);
    }
    memory("after the last frame");
    printf("%s, %dx%d, %d frames (0.1 s apart), median per frame:\n", argv[1], W, H, frames);
    double render = 0.0;
    for (int p = 0; p < PHASES; p++) {
        double m = median_of(times[p], frames);
        printf("  %-28s %7.2f ms\n", phase_names[p], m * 1e3);
        render += p >= WALK && p <= FINISH ? m : 0.0;
        free(times[p]);
    }
    printf("  %-28s %7.2f ms (sum of the medians)\n", "render + readback", render * 1e3);
    RenderStats st = renderer_stats(h.renderer);
    printf("  last frame: %zu triangles drawn, %zu culled on the CPU, %d light sets\n", st.triangles_drawn,
           st.triangles_culled, st.light_sets);
    free(rgb);
    unlink(png);
    snprintf(png, sizeof png, "%s/0000.png", dir);
    unlink(png);
    rmdir(dir);
    snapshot_log_free(&all);
    snapshot_log_free(&listed);
    snapshot_log_free(&changed);
    snapshot_log_free(&snap_log);
    fclose(sink_file);
    headless_free(&h);
    world_free(w);
    scene_free(s);
    offscreen_free(ctx);
    registry_free(&reg);
    return 0;
}
