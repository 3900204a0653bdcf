#define _POSIX_C_SOURCE 200809L /* mkdtemp */
/* Snapshots of every corpus world that parses, at t = 0 and t = 1 (issue
 * 4, test e): no crash, both images and both log lines written, and
 * the last frame the same with forward lighting and with deferred lighting
 * and CPU culling. It runs
 * in one process through the code `vrml snap` uses (snapshot_take), so
 * 350 worlds do not pay 350 process starts. */
#include "test_util.h"

#include "leak_check.h"
#include "../src/events/bindable.h"
#include "../src/events/world.h"
#include "../src/render/context.h"
#include "../src/render/gl.h"
#include "../src/render/headless.h"
#include "../src/render/snapshot.h"

#include <stdlib.h>
#include <unistd.h>

#define W 80
#define H 60

static const char *corpus_dir;

static void test_every_corpus_world_snaps(void **state)
{
    (void)state;
    char path[8192 + 4096], line[8192];
    DiagList rd; /* what drawing reported */
    diag_init(&rd);
    OffscreenContext *ctx = offscreen_new(W, H, &rd);
    assert_non_null(ctx);
    char dir[] = "/tmp/vrml-corpus-snap-XXXXXX";
    assert_non_null(mkdtemp(dir));
    Registry reg;
    registry_init(&reg);
    DiagList d;
    diag_init(&d);
    assert_true(catalog_register(&reg, &d));
    snprintf(path, sizeof path, "%s/CATALOG.tsv", corpus_dir);
    FILE *cat = fopen(path, "r");
    assert_non_null(cat);
    assert_non_null(fgets(line, sizeof line, cat));
    unsigned char rgb[W * H * 3];
    int worlds = 0, failed = 0, mismatched = 0, with_content = 0;
    while (fgets(line, sizeof line, cat)) {
        char *tab = strchr(line, '\t');
        if (!tab)
            continue;
        *tab = '\0';
        snprintf(path, sizeof path, "%s/%s", corpus_dir, line);
        diag_free(&d);
        Scene *s = vrml_parse_file(&reg, path, &d);
        if (!s)
            continue;
        worlds++;
        SimClock clock;
        sim_clock_init(&clock, 0);
        World *w = world_new(s, &clock.base);
        diag_free(&rd);
        Headless h;
        bool drawing = headless_init(&h, NULL, &rd);
        Renderer *r = h.renderer;
        char jsonl_path[300];
        snprintf(jsonl_path, sizeof jsonl_path, "%s/snapshots.jsonl", dir);
        FILE *jsonl = fopen(jsonl_path, "w");
        bool ok = w && drawing && jsonl;
        SnapshotLog log;
        snapshot_log_init(&log, jsonl);
        SnapshotSink sink = { dir, &log };
        for (int k = 0; k < 2 && ok; k++) {
            sim_clock_set(&clock, k);
            world_tick(w);
            ok = snapshot_take(&h, ctx, &sink, k, k, w, s, W, H, 1, rgb, &rd);
            char png[300];
            snprintf(png, sizeof png, "%s/%04d.png", dir, k);
            ok = ok && access(png, R_OK) == 0;
            unlink(png);
        }
        /* the last frame forward without culling, then deferred with every
         * mesh culled: the same pixels (renderer.h), give or take a
         * rounding */
        if (ok) {
            Bound bound = { world_bound(w, BIND_VIEWPOINT), world_bound(w, BIND_NAVIGATION),
                            world_bound(w, BIND_BACKGROUND), world_bound(w, BIND_FOG), NULL, NULL, false };
            Frame f;
            static unsigned char images[2][W * H * 4];
            for (int k = 0; k < 2 && ok; k++) {
                ok = frame_collect(s, &bound, &f);
                renderer_set_lighting(r, k ? RENDER_LIGHTING_DEFERRED : RENDER_LIGHTING_FORWARD);
                renderer_set_culling(r, k ? RENDER_CULLING_ALL : RENDER_CULLING_OFF);
                ok = ok && headless_draw(&h, &f, W, H, &rd);
                glFinish();
                memcpy(images[k], offscreen_pixels(ctx), sizeof images[k]);
                frame_free(&f);
            }
            int worst = 0, differ = 0;
            for (size_t k = 0; k < sizeof images[0]; k++) {
                int dd = abs(images[0][k] - images[1][k]);
                worst = dd > worst ? dd : worst;
                differ += dd > 1;
            }
            /* two black (or one-colour) frames agree without showing
             * anything: count the worlds whose frame has content */
            bool content = false;
            for (size_t k = 4; k < sizeof images[0] && !content; k++)
                content = (k % 4 != 3) && images[0][k] != images[0][k % 4];
            with_content += content;
            if (worst > 1) {
                fprintf(stderr, "%s: deferred and culled differs from forward: worst %d/255, %d channels\n",
                        path, worst, differ);
                mismatched++;
            }
        }
        snapshot_log_free(&log);
        if (jsonl)
            fclose(jsonl);
        int lines = 0;
        FILE *in = fopen(jsonl_path, "r");
        for (int c; in && (c = fgetc(in)) != EOF;)
            lines += c == '\n';
        if (in)
            fclose(in);
        unlink(jsonl_path);
        if (!ok || lines != 2 || rd.errors) {
            fprintf(stderr, "%s: snapshot failed:\n", path);
            diag_print(&rd, stderr);
            failed++;
        }
        if (drawing)
            headless_free(&h);
        world_free(w);
        scene_free(s);
    }
    fclose(cat);
    rmdir(dir);
    diag_free(&d);
    diag_free(&rd);
    registry_free(&reg);
    offscreen_free(ctx);
    printf("corpus snap: %d worlds, %d failed, %d differ between forward and deferred + culled, %d show something\n",
           worlds, failed, mismatched, with_content);
    assert_true(worlds > 300);
    /* 259 of 357 have content at 80x60 (the others are empty or of one
     * colour by design, or made of what the runtime does not draw yet:
     * Inline, Text, Background images): a renderer that draws nothing, or
     * black, fails here */
    assert_true(with_content > 250);
    assert_int_equal(failed, 0);
    assert_int_equal(mismatched, 0);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_corpus_snap CORPUS_DIR\n");
        return 2;
    }
    corpus_dir = argv[1];
    const struct CMUnitTest tests[] = { cmocka_unit_test(test_every_corpus_world_snaps) };
    return leak_check_now(cmocka_run_group_tests(tests, NULL, NULL));
}
