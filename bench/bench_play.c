#define _POSIX_C_SOURCE 200809L /* clock_gettime */
/* bench_play: the player's frame time in a window (run it under Xvfb:
 * bench/play.sh), frame by frame as `vrml play` runs one in real time:
 * the window's events, a tick of the world (with the frame's input),
 * the viewer's frame (interaction_frame), the draw through the same
 * renderer and image step, the swap. Swaps do not wait for a refresh.
 *
 *   bench_play [--frames N] [--size WxH] WORLD...   (N defaults to 100)
 *
 * For each world, after 3 warm-up frames (meshes, programs), N frames
 * without input and N frames with a pointer move each (picking, the
 * sensors' hit tests), the clock 1/60 s a frame; it prints the median
 * frame and its parts. The draw is timed to a glFinish, so that the
 * swap's part is the copy to the window alone. */
#include "../src/core/parser.h"
#include "../src/events/world.h"
#include "../src/nodes/catalog.h"
#include "../src/nodes/interaction.h"
#include "../src/render/gl.h"
#include "../src/render/headless.h"
#include "../src/render/window.h"
#include "bench_clock.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double seconds(void) { return clock_seconds(CLOCK_MONOTONIC); }

enum { PART_TICK, PART_FRAME, PART_DRAW, PART_SWAP, PART_TOTAL, PARTS };

static bool run(const Registry *reg, Window *win, const char *path, int frames, int width, int height, bool pointer)
{
    DiagList d;
    diag_init(&d);
    Scene *s = vrml_parse_file(reg, path, &d);
    if (!s) {
        diag_print(&d, stderr);
        return false;
    }
    SimClock clock;
    sim_clock_init(&clock, 0.0);
    World *w = world_new(s, &clock.base);
    Headless h;
    if (!w || !interaction_attach(w, width, height) || !headless_init(&h, NULL, &d)) {
        diag_print(&d, stderr);
        world_free(w);
        scene_free(s);
        return false;
    }
    double *t[PARTS];
    for (int p = 0; p < PARTS; p++)
        t[p] = malloc(sizeof(double) * (size_t)frames);
    bool ok = true;
    size_t triangles = 0;
    for (int k = -3; k < frames && ok; k++) {
        double t0 = seconds();
        window_poll(win);
        WindowEvent ev;
        while (window_next_event(win, &ev))
            ;
        sim_clock_set(&clock, (k + 3) / 60.0);
        if (pointer) { /* round the centre of the window, a pixel or more a frame */
            double a = (k + 3) * 0.05;
            Input in = { .kind = INPUT_POINTER,
                         .v = { width / 2.0 + width / 4.0 * cos(a), height / 2.0 + height / 4.0 * sin(a) } };
            interaction_send(w, &in, clock.t);
        }
        world_tick(w);
        double t1 = seconds();
        Frame f;
        if (!interaction_frame(w, &f)) {
            ok = false;
            break;
        }
        double t2 = seconds();
        ok = headless_draw(&h, &f, width, height, &d);
        glFinish();
        double t3 = seconds();
        window_swap(win);
        double t4 = seconds();
        frame_free(&f);
        triangles = renderer_stats(h.renderer).triangles_drawn;
        if (k >= 0) {
            t[PART_TICK][k] = t1 - t0;
            t[PART_FRAME][k] = t2 - t1;
            t[PART_DRAW][k] = t3 - t2;
            t[PART_SWAP][k] = t4 - t3;
            t[PART_TOTAL][k] = t4 - t0;
        }
    }
    if (ok) {
        double m[PARTS];
        for (int p = 0; p < PARTS; p++)
            m[p] = median_of(t[p], frames) * 1e3;
        const char *name = strrchr(path, '/') ? strrchr(path, '/') + 1 : path;
        printf("%s, %s: median frame %.2f ms (%.0f fps): tick %.2f, frame %.2f, draw %.2f, swap %.2f ms; "
               "%zu triangles, %d frames\n",
               name, pointer ? "a pointer move a frame" : "no input", m[PART_TOTAL], 1e3 / m[PART_TOTAL],
               m[PART_TICK], m[PART_FRAME], m[PART_DRAW], m[PART_SWAP], triangles, frames);
    }
    for (int p = 0; p < PARTS; p++)
        free(t[p]);
    diag_print(&d, stderr);
    diag_free(&d);
    headless_free(&h);
    world_free(w);
    scene_free(s);
    return ok;
}

int main(int argc, char **argv)
{
    int frames = 100, width = 640, height = 480, first = 1;
    for (; first < argc && argv[first][0] == '-'; first += 2) {
        if (first + 1 >= argc)
            break;
        if (strcmp(argv[first], "--frames") == 0)
            frames = atoi(argv[first + 1]);
        else if (strcmp(argv[first], "--size") != 0 ||
                 sscanf(argv[first + 1], "%dx%d", &width, &height) != 2)
            break;
    }
    if (first >= argc || frames < 1 || width < 1 || height < 1) {
        fprintf(stderr, "usage: bench_play [--frames N] [--size WxH] WORLD...\n");
        return 2;
    }
    Registry reg;
    DiagList d;
    registry_init(&reg);
    diag_init(&d);
    if (!catalog_register(&reg, &d))
        return 1;
    char err[512];
    Window *win = window_open(width, height, false, "bench_play", err, sizeof err);
    if (!win) {
        fprintf(stderr, "bench_play: cannot open a window: %s\n", err);
        return 1;
    }
    window_set_swap_interval(win, 0);
    printf("GL renderer: %s, window %dx%d\n", window_gl_renderer(win), width, height);
    int rc = 0;
    for (int k = first; k < argc; k++)
        for (int pointer = 0; pointer < 2; pointer++)
            if (!run(&reg, win, argv[k], frames, width, height, pointer))
                rc = 1;
    window_close(win);
    registry_free(&reg);
    diag_free(&d);
    return rc;
}
