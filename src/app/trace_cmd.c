/* vrml trace WORLD [--until T] [--step S] [--start T0] [--timeline FILE]
 *                  [--size WxH] [--viewpoint NAME]
 *                  [--script-timeout S] [--script-memory MB]
 *                  [--max-fetch BYTES] [--net-timeout S] [--no-cache] [--offline]
 * Runs the world on a simulated clock and prints every event delivered
 * along a ROUTE (and every timeline event), one line each. Ticks are at
 * T0 + k*step (by multiplication, never a running sum) up to --until,
 * plus the timeline's times. Picking needs the camera: the image size
 * (--size, 640x480 by default) and the Viewpoint (--viewpoint). */
#include "commands.h"
#include "options.h"

#include "../core/parser.h"
#include "../events/bindable.h"
#include "../events/timeline.h"
#include "../events/world.h"
#include "../nodes/catalog.h"
#include "../nodes/interaction.h"
#include "../nodes/unimplemented.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Warnings of the running world (an Anchor URL that cannot be used), as
 * they come. */
static void print_warning(void *user, const Diag *d)
{
    (void)user;
    fflush(stdout);
    diag_print_one(d, stderr);
}

int cmd_trace(const Registry *reg, int argc, char **argv)
{
    const char *path = NULL, *timeline_path = NULL, *viewpoint = NULL;
    int width = 640, height = 480;
    double until = NAN, step = 0.1, start = 0.0;
    ScriptOptions script;
    script_options_default(&script);
    UrlOptions net;
    url_options_default(&net);
    for (int k = 0; k < argc; k++) {
        const char *a = argv[k];
        int so = option_script("trace", argc, argv, &k, &script);
        if (so == 0)
            so = option_net("trace", argc, argv, &k, &net);
        if (so < 0)
            return 2;
        if (so)
            continue;
        double *num = strcmp(a, "--until") == 0 ? &until : strcmp(a, "--step") == 0 ? &step
                    : strcmp(a, "--start") == 0 ? &start : NULL;
        bool text = strcmp(a, "--timeline") == 0 || strcmp(a, "--size") == 0 || strcmp(a, "--viewpoint") == 0;
        if (num || text) {
            if (k + 1 >= argc) {
                fprintf(stderr, "vrml trace: %s needs a value\n", a);
                return 2;
            }
            if (strcmp(a, "--size") == 0) {
                if (!option_size(argv[++k], &width, &height)) {
                    fprintf(stderr, "vrml trace: --size wants WxH (1-8192), found '%s'\n", argv[k]);
                    return 2;
                }
            } else if (strcmp(a, "--viewpoint") == 0) {
                viewpoint = argv[++k];
            } else if (!num) {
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
                        "                  [--size WxH] [--viewpoint NAME]\n"
                        "                  [--script-timeout SECONDS] [--script-memory MB]\n"
                        "                  " NET_OPTIONS_USAGE "\n");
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
    UrlLoader loader;
    if (!url_loader_init(&loader, &net)) {
        fprintf(stderr, "vrml trace: out of memory\n");
        return 1;
    }
    script.loader = &loader.loader;
    ParseOptions po = { .loader = &loader.loader };
    Scene *scene = vrml_parse_argument(reg, path, &po, &diags);
    Unimplemented missing = { 0 };
    if (scene) /* a trace shows the events sent */
        unimplemented_warn(&missing, scene, 0, MISSING_EVENTS, &diags);
    diag_print(&diags, stderr);
    diag_free(&diags);
    if (!scene) {
        url_loader_free(&loader);
        return 1;
    }
    SimClock clock;
    sim_clock_init(&clock, start);
    World *w = world_new(scene, &clock.base);
    Timeline tl = { 0 };
    int rc = 0;
    double *times = NULL;
    script.frame_rate = 1.0 / step;
    DiagList runtime;
    diag_init(&runtime);
    diag_set_sink(&runtime, print_warning, NULL);
    if (!w || !scripting_configure(w, &script) || !interaction_attach(w, width, height)) {
        fprintf(stderr, "vrml trace: out of memory\n");
        rc = 1;
        goto done;
    }
    world_report_to(w, &runtime);
    load_world_parts(w, &loader.loader, &missing, MISSING_EVENTS, &runtime);
    if (viewpoint) {
        /* --viewpoint NAME: the initial view instead of the file's first
         * Viewpoint, which is not bound (6.53, as "#NAME" in a URL): it
         * gets set_bind TRUE as the world starts */
        Node *vp = world_find(w, viewpoint);
        if (!vp || vp->type->standard != STANDARD_Viewpoint) {
            fprintf(stderr, "vrml trace: no Viewpoint named '%s'\n", viewpoint);
            rc = 2;
            goto done;
        }
        Value on = { .type = VT_SFBool, .u.b = true };
        world_skip_first_bind(w, BIND_VIEWPOINT);
        world_send(w, vp, F_Viewpoint_set_bind, &on, -INFINITY);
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
        if (tl.items[k].input)
            interaction_send(w, &tl.items[k].in, tl.items[k].t);
        else if (!tl.items[k].snap)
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
    diag_free(&runtime);
    scene_free(scene);
    url_loader_free(&loader);
    return rc;
}
