#define _POSIX_C_SOURCE 200809L /* clock_gettime, open_memstream, mkdtemp */
/* bench_snap: frames per second of `vrml snap` rendering at 640x480, and
 * the time of one full snapshot (render + readback + PNG + log line).
 *
 *   bench_snap ANIMATED_WORLD [FRAMES [WORLDS]]   (FRAMES defaults to 20;
 *                                                 WORLDS "1234", all)
 *
 * Worlds: (i) the animated demo given, advancing 0.1 s a frame; (ii) a
 * generated IndexedFaceSet of 1,000,000 triangles lit by 8 PointLights;
 * (iii) 10,000 generated Shapes (boxes on a grid); (iv) 1,000 generated
 * transparent Shapes (boxes 10 deep, up to 10 surfaces a pixel). After
 * one warm-up frame (which builds the meshes) it prints the median time
 * of a frame (frame_collect + draw + glFinish) and of a full snapshot,
 * with the lighting `snap` picks (auto: by triangles a pixel), forward and
 * deferred (renderer.h); (iv) with transparency peeled as snap does
 * (RENDER_PEEL_LAYERS) and blended in shape order only (0 layers). */
#include "../src/core/parser.h"
#include "../src/events/world.h"
#include "../src/nodes/catalog.h"
#include "bench_clock.h"
#include "bench_mesh.h"
#include "../src/render/context.h"
#include "../src/render/gl.h"
#include "../src/render/headless.h"
#include "../src/render/snapshot.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define W 640
#define H 480

static double seconds(void) { return clock_seconds(CLOCK_MONOTONIC); }

static char *big_mesh_world(size_t *len)
{
    char *buf;
    FILE *f = open_memstream(&buf, len);
    fputs("#VRML V2.0 utf8\nViewpoint { position 0 0 12 }\nNavigationInfo { headlight FALSE }\n", f);
    for (int k = 0; k < 8; k++)
        fprintf(f, "PointLight { location %d %d 3 color %g %g %g intensity 0.4 }\n", (k % 4) * 4 - 6, (k / 4) * 6 - 3,
                0.5 + 0.5 * (k & 1), 0.5 + 0.25 * (k & 2), 0.5 + 0.125 * (k & 4));
    bench_write_big_mesh(f, "Appearance { material Material { specularColor 1 1 1 shininess 0.3 } }");
    fclose(f);
    return buf;
}

static char *many_shapes_world(size_t *len)
{
    char *buf;
    FILE *f = open_memstream(&buf, len);
    fputs("#VRML V2.0 utf8\nViewpoint { position 0 0 120 }\n"
          "DirectionalLight { direction -1 -1 -1 }\nPointLight { location 0 0 20 radius 200 }\n", f);
    for (int k = 0; k < 10000; k++)
        fprintf(f, "Transform { translation %d %d 0 children Shape { appearance Appearance { material Material "
                   "{ diffuseColor %g %g 0.5 } } geometry Box { size 0.8 0.8 0.8 } } }\n",
                k % 100 - 50, k / 100 - 50, (k % 100) / 100.0, (k / 100) / 100.0);
    fclose(f);
    return buf;
}

/* 10 x 10 x 10 boxes of transparency 0.5, the rows behind showing
 * through the gaps of the rows in front. */
static char *transparent_world(size_t *len)
{
    char *buf;
    FILE *f = open_memstream(&buf, len);
    fputs("#VRML V2.0 utf8\nViewpoint { position 0 0 30 }\nDirectionalLight { direction -1 -1 -1 }\n", f);
    for (int k = 0; k < 1000; k++)
        fprintf(f, "Transform { translation %g %g %d children Shape { appearance Appearance { material Material "
                   "{ diffuseColor %g %g 0.5 transparency 0.5 } } geometry Box { size 1.6 1.6 0.4 } } }\n",
                (k % 10) * 2.0 - 9.0 + 0.3 * (k / 100), (k / 10 % 10) * 2.0 - 9.0 + 0.2 * (k / 100), -(k / 100) * 2,
                (k % 10) / 10.0, (k / 10 % 10) / 10.0);
    fclose(f);
    return buf;
}

static void run(const Registry *reg, const char *name, const char *text, size_t len, int frames,
                OffscreenContext *ctx, const char *dir, RenderLighting how, int peel_layers)
{
    DiagList d;
    diag_init(&d);
    Scene *s = vrml_parse_memory(reg, name, text, len, &d);
    if (!s) {
        diag_print(&d, stderr);
        exit(1);
    }
    diag_free(&d);
    SimClock clock;
    sim_clock_init(&clock, 0);
    World *w = world_new(s, &clock.base);
    Headless h;
    if (!w || !headless_init(&h, NULL, &d)) {
        diag_print(&d, stderr);
        exit(1);
    }
    Renderer *r = h.renderer;
    renderer_set_lighting(r, how);
    renderer_set_peel_layers(r, peel_layers);
    double *ft = malloc(sizeof(double) * (size_t)frames), *st = malloc(sizeof(double) * (size_t)frames);
    unsigned char *rgb = malloc(W * H * 3);
    char path[300];
    snprintf(path, sizeof path, "%s/snapshots.jsonl", dir);
    FILE *jsonl = fopen(path, "w");
    SnapshotLog log;
    snapshot_log_init(&log, jsonl);
    SnapshotSink sink = { dir, &log };
    for (int k = -1; k < frames; k++) {
        sim_clock_set(&clock, (k + 1) * 0.1);
        world_tick(w);
        double t0 = seconds();
        Frame f;
        frame_collect(s, NULL, &f);
        headless_draw(&h, &f, W, H, &d);
        glFinish();
        double t1 = seconds();
        frame_free(&f);
        double t2 = seconds();
        snapshot_take(&h, ctx, &sink, 0, (k + 1) * 0.1, w, s, W, H, 1, rgb, &d);
        double t3 = seconds();
        if (k >= 0) {
            ft[k] = t1 - t0;
            st[k] = t3 - t2;
        }
    }
    snapshot_log_free(&log);
    fclose(jsonl);
    double frame = median_of(ft, frames), snapshot = median_of(st, frames);
    static const char *const ways[] = { "auto", "forward", "deferred" };
    printf("%s, %s lighting, %d peel layers: median frame %.1f ms (%.1f fps), median full snapshot %.1f ms, of %d "
           "frames\n",
           name, ways[how], peel_layers, frame * 1e3, 1.0 / frame, snapshot * 1e3, frames);
    free(ft);
    free(st);
    free(rgb);
    diag_print(&d, stderr);
    diag_free(&d);
    headless_free(&h);
    world_free(w);
    scene_free(s);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_snap ANIMATED_WORLD [FRAMES [WORLDS]]\n");
        return 2;
    }
    int frames = argc > 2 ? atoi(argv[2]) : 20;
    const char *only = argc > 3 ? argv[3] : NULL; /* which worlds: "13" runs (i) and (iii) */
    if (frames < 1)
        frames = 1;
    Registry reg;
    DiagList d;
    registry_init(&reg);
    diag_init(&d);
    catalog_register(&reg, &d);
    OffscreenContext *ctx = offscreen_new(W, H, &d);
    if (!ctx) {
        diag_print(&d, stderr);
        return 1;
    }
    char dir[] = "/tmp/vrml-bench-snap-XXXXXX";
    if (!mkdtemp(dir))
        return 1;
    FILE *in = fopen(argv[1], "rb");
    if (!in)
        return 1;
    static char demo[1 << 20];
    size_t n = fread(demo, 1, sizeof demo, in);
    fclose(in);
    size_t lens[4] = { n, 0, 0, 0 };
    char *texts[4] = { demo, big_mesh_world(&lens[1]), many_shapes_world(&lens[2]), transparent_world(&lens[3]) };
    static const char *const names[4] = { "(i) animated demo", "(ii) 1,000,000 triangles, 8 lights",
                                          "(iii) 10,000 Shapes", "(iv) 1,000 transparent Shapes" };
    for (int k = 0; k < 3; k++)
        if (!only || strchr(only, '1' + k))
            for (int how = RENDER_LIGHTING_AUTO; how <= RENDER_LIGHTING_DEFERRED; how++)
                run(&reg, names[k], texts[k], lens[k], frames, ctx, dir, (RenderLighting)how, RENDER_PEEL_LAYERS);
    if (!only || strchr(only, '4')) {
        run(&reg, names[3], texts[3], lens[3], frames, ctx, dir, RENDER_LIGHTING_AUTO, RENDER_PEEL_LAYERS);
        run(&reg, names[3], texts[3], lens[3], frames, ctx, dir, RENDER_LIGHTING_AUTO, 0);
    }
    for (int k = 1; k < 4; k++)
        free(texts[k]);
    char cleanup[400];
    snprintf(cleanup, sizeof cleanup, "%s/0000.png", dir);
    unlink(cleanup);
    snprintf(cleanup, sizeof cleanup, "%s/snapshots.jsonl", dir);
    unlink(cleanup);
    rmdir(dir);
    offscreen_free(ctx);
    registry_free(&reg);
    diag_free(&d);
    return 0;
}
