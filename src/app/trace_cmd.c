/* vrml trace WORLD [--until T] [--step S] [--start T0] [--timeline FILE]
 *                  [--script-timeout S] [--script-memory MB]
 * Runs the world on a simulated clock and prints every event delivered
 * along a ROUTE (and every timeline event), one line each. Ticks are at
 * T0 + k*step (by multiplication, never a running sum) up to --until,
 * plus the timeline's times. */
#include "commands.h"
#include "options.h"

#include "../core/parser.h"
#include "../events/timeline.h"
#include "../events/world.h"
#include "../nodes/unimplemented.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int cmd_trace(const Registry *reg, int argc, char **argv)
{
    const char *path = NULL, *timeline_path = NULL;
    double until = NAN, step = 0.1, start = 0.0;
    ScriptOptions script;
    script_options_default(&script);
    for (int k = 0; k < argc; k++) {
        const char *a = argv[k];
        int so = option_script("trace", argc, argv, &k, &script);
        if (so < 0)
            return 2;
        if (so)
            continue;
        double *num = strcmp(a, "--until") == 0 ? &until : strcmp(a, "--step") == 0 ? &step
                    : strcmp(a, "--start") == 0 ? &start : NULL;
        if (num || strcmp(a, "--timeline") == 0) {
            if (k + 1 >= argc) {
                fprintf(stderr, "vrml trace: %s needs a value\n", a);
                return 2;
            }
            if (!num) {
                timeline_path = argv[++k];
            } else if (!option_number(argv[++k], num)) {
                fprintf(stderr, "vrml trace: %s wants a number, found '%s'\n", a, argv[k]);
                return 2;
            }
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "vrml trace: unknown option '%s'\n", a);
            return 2;
        } else if (!path) {
            path = a;
        } else {
            fprintf(stderr, "vrml trace: one world only\n");
            return 2;
        }
    }
    if (!path) {
        fprintf(stderr, "usage: vrml trace WORLD [--until T] [--step S] [--start T0] [--timeline FILE]\n"
                        "                  [--script-timeout SECONDS] [--script-memory MB]\n");
        return 2;
    }
    if (!(step > 0.0)) {
        fprintf(stderr, "vrml trace: --step must be > 0\n");
        return 2;
    }
    if (isnan(until))
        until = 0.0;
    DiagList diags;
    diag_init(&diags);
    Scene *scene = vrml_parse_file(reg, path, &diags);
    Unimplemented missing = { 0 };
    if (scene) /* a trace shows the events sent */
        unimplemented_warn(&missing, scene, 0, MISSING_EVENTS, &diags);
    diag_print(&diags, stderr);
    diag_free(&diags);
    if (!scene)
        return 1;
    SimClock clock;
    sim_clock_init(&clock, start);
    World *w = world_new(scene, &clock.base);
    Timeline tl = { 0 };
    int rc = 0;
    double *times = NULL;
    script.frame_rate = 1.0 / step;
    if (!w || !scripting_configure(w, &script)) {
        fprintf(stderr, "vrml trace: out of memory\n");
        rc = 1;
        goto done;
    }
    if (timeline_path && !timeline_load(timeline_path, w, &tl, &diags)) {
        diag_print(&diags, stderr);
        diag_free(&diags);
        rc = 1;
        goto done;
    }
    /* the count of ticks comes from a division with a small tolerance, so
     * "--until 0.3 --step 0.1" includes 0.3; each time is T0 + k*step */
    double span = (until - start) / step;
    if (!(span < 1e8)) {
        fprintf(stderr, "vrml trace: more than 10^8 ticks; use a larger --step\n");
        rc = 2;
        goto done;
    }
    size_t ticks = span < 0 ? 1 : (size_t)floor(span + 1e-9) + 1;
    size_t ntimes = ticks + tl.count;
    times = malloc(ntimes * sizeof *times);
    if (!times) {
        rc = 1;
        goto done;
    }
    for (size_t k = 0; k < ticks; k++)
        times[k] = start + (double)k * step;
    for (size_t k = 0; k < tl.count; k++) {
        times[ticks + k] = tl.items[k].t;
        if (!tl.items[k].snap)
            world_send(w, tl.items[k].node, tl.items[k].field, &tl.items[k].value, tl.items[k].t);
    }
    qsort(times, ntimes, sizeof *times, compare_doubles);
    static char buf[1 << 16];
    setvbuf(stdout, buf, _IOFBF, sizeof buf);
    world_set_trace(w, stdout);
    for (size_t k = 0; k < ntimes; k++) {
        if (k && times[k] == times[k - 1])
            continue;
        sim_clock_set(&clock, times[k]);
        world_tick(w);
    }
    world_end(w); /* Scripts' shutdown(), at the last tick's time */
    if (fflush(stdout) != 0)
        rc = 1;
done:
    free(times);
    timeline_free(&tl);
    world_free(w);
    scene_free(scene);
    return rc;
}
