/* vrml snap WORLD [--at T,T...] [--every S --until U] [--timeline FILE]
 *            [--size WxH] [--viewpoint NAME] [--fields A.x,B.y|changed] [--aa]
 *            [--script-timeout S] [--script-memory MB] --out DIR
 *            [--max-fetch BYTES] [--net-timeout S] [--no-cache] [--offline]
 *            [--audio FILE.wav]
 * Headless (OSMesa) renders on the simulated clock: at each snapshot time
 * the world runs to that time, then the frame is drawn from the current
 * field values and written as DIR/NNNN.png plus a line of
 * DIR/snapshots.jsonl. With --audio the world also runs every
 * SOUNDTRACK_TICK, and the soundtrack of the run is written (soundtrack.h). */
#define _POSIX_C_SOURCE 200809L /* strtok_r, isatty, fileno */

#include "commands.h"
#include "../core/alloc.h"
#include "options.h"
#include "soundtrack.h"

#include "../core/parser.h"
#include "../events/bindable.h"
#include "../events/timeline.h"
#include "../events/world.h"
#include "../nodes/catalog.h"
#include "../nodes/interaction.h"
#include "../nodes/sound_mix.h"
#include "../nodes/unimplemented.h"
#include "../render/context.h"
#include "../render/headless.h"
#include "../render/snapshot.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct {
    double *at;
    size_t nat, cap;
} Times;

/* Diagnostics printed as they come; a progress line is ended first. */
typedef struct {
    bool mid_line;
} Printer;

static void print_diag(void *user, const Diag *d)
{
    Printer *p = user;
    if (p->mid_line)
        fputc('\n', stderr);
    p->mid_line = false;
    diag_print_one(d, stderr);
}

static bool add_time(Times *t, double v)
{
    if (!GROW(t->at, t->cap, t->nat + 1, 16))
        return false;
    t->at[t->nat++] = v;
    return true;
}

static int usage(void)
{
    fputs("usage: vrml snap WORLD --out DIR [--at T,T...] [--every S --until U] [--timeline FILE]\n"
          "                 [--size WxH] [--viewpoint NAME] [--fields A.x,B.y|changed] [--aa]\n"
          "                 [--script-timeout SECONDS] [--script-memory MB] [--audio FILE.wav]\n"
          "                 " NET_OPTIONS_USAGE "\n", stderr);
    return 2;
}

int cmd_snap(const Registry *reg, int argc, char **argv)
{
    const char *path = NULL, *out_dir = NULL, *timeline_path = NULL, *viewpoint = NULL, *audio_path = NULL;
    char *fields_arg = NULL;
    double every = 0.0, until = NAN;
    int width = 640, height = 480, ss = 1;
    Times snaps = { 0 };
    int rc = 2;
    ScriptOptions script;
    script_options_default(&script);
    UrlOptions net;
    url_options_default(&net);
    UrlLoader loader;
    bool have_loader = false;
    for (int k = 0; k < argc; k++) {
        const char *a = argv[k];
        int so = option_script("snap", argc, argv, &k, &script);
        if (so == 0)
            so = option_net("snap", argc, argv, &k, &net);
        if (so < 0)
            goto done;
        if (so)
            continue;
        bool takes = strcmp(a, "--at") == 0 || strcmp(a, "--every") == 0 || strcmp(a, "--until") == 0 ||
                     strcmp(a, "--timeline") == 0 || strcmp(a, "--size") == 0 || strcmp(a, "--out") == 0 ||
                     strcmp(a, "--viewpoint") == 0 || strcmp(a, "--fields") == 0 || strcmp(a, "--audio") == 0;
        if (takes && k + 1 >= argc) {
            fprintf(stderr, "vrml snap: %s needs a value\n", a);
            goto done;
        }
        if (strcmp(a, "--at") == 0) {
            char *list = argv[++k], *save = NULL;
            for (char *tok = strtok_r(list, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
                double t;
                if (!option_number(tok, &t) || !add_time(&snaps, t)) {
                    fprintf(stderr, "vrml snap: --at wants times, found '%s'\n", tok);
                    goto done;
                }
            }
        } else if (strcmp(a, "--every") == 0 || strcmp(a, "--until") == 0) {
            double *dst = a[2] == 'e' ? &every : &until;
            if (!option_number(argv[++k], dst)) {
                fprintf(stderr, "vrml snap: %s wants a number, found '%s'\n", a, argv[k]);
                goto done;
            }
        } else if (strcmp(a, "--size") == 0) {
            if (!option_size(argv[++k], &width, &height)) {
                fprintf(stderr, "vrml snap: --size wants WxH (1-8192), found '%s'\n", argv[k]);
                goto done;
            }
        } else if (strcmp(a, "--timeline") == 0) {
            timeline_path = argv[++k];
        } else if (strcmp(a, "--out") == 0) {
            out_dir = argv[++k];
        } else if (strcmp(a, "--viewpoint") == 0) {
            viewpoint = argv[++k];
        } else if (strcmp(a, "--fields") == 0) {
            fields_arg = argv[++k];
        } else if (strcmp(a, "--audio") == 0) {
            audio_path = argv[++k];
        } else if (strcmp(a, "--aa") == 0) {
            ss = 2;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "vrml snap: unknown option '%s'\n", a);
            goto done;
        } else if (!path) {
            path = a;
        } else {
            fprintf(stderr, "vrml snap: one world only\n");
            goto done;
        }
    }
    if (!path || !out_dir) {
        rc = usage();
        goto done;
    }
    if (every > 0.0) {
        if (isnan(until)) {
            fprintf(stderr, "vrml snap: --every needs --until\n");
            goto done;
        }
        double span = until / every;
        if (until < 0.0 || !(span < 100000.0)) {
            fprintf(stderr, "vrml snap: --until must be >= 0 and give at most 100000 snapshots\n");
            goto done;
        }
        size_t count = (size_t)floor(span + 1e-9) + 1;
        for (size_t k = 0; k < count; k++)
            add_time(&snaps, (double)k * every);
    } else if (every < 0.0) {
        fprintf(stderr, "vrml snap: --every must be > 0\n");
        goto done;
    }
    rc = 1;
    if (!(have_loader = url_loader_init(&loader, &net))) {
        fprintf(stderr, "vrml snap: out of memory\n");
        goto done;
    }
    script.loader = &loader.loader;
    ParseOptions po = { .loader = &loader.loader };
    DiagList diags;
    diag_init(&diags);
    Scene *scene = vrml_parse_argument(reg, path, &po, &diags);
    Unimplemented missing = { 0 };
    if (scene) /* a snapshot shows what is drawn and the events sent */
        unimplemented_warn(&missing, scene, 0, MISSING_DRAW | MISSING_EVENTS, &diags);
    diag_print(&diags, stderr);
    diag_free(&diags);
    if (!scene)
        goto done;
    SimClock clock;
    sim_clock_init(&clock, 0.0);
    World *w = world_new(scene, &clock.base);
    Timeline tl = { 0 };
    OffscreenContext *ctx = NULL;
    Headless h = { 0 };
    bool drawing = false;
    FILE *jsonl = NULL;
    unsigned char *rgb = NULL;
    Soundtrack track = { 0 };
    double *ticks = NULL;
    SnapshotLog log;
    snapshot_log_init(&log, NULL);
    /* what the runtime could not do as the world says, printed as it
     * comes (the sink), kept for nothing else */
    DiagList runtime;
    diag_init(&runtime);
    Printer printer = { false };
    diag_set_sink(&runtime, print_diag, &printer);
    if (!w || !scripting_configure(w, &script) || !interaction_attach(w, width, height)) {
        fprintf(stderr, "vrml snap: out of memory\n");
        goto cleanup;
    }
    world_report_to(w, &runtime);
    load_world_parts(w, &loader.loader, &missing, MISSING_DRAW | MISSING_EVENTS, &runtime);
    if (timeline_path) {
        if (!timeline_load(timeline_path, w, &tl, &diags)) {
            diag_print(&diags, stderr);
            diag_free(&diags);
            goto cleanup;
        }
        for (size_t k = 0; k < tl.count; k++) {
            if (tl.items[k].snap)
                add_time(&snaps, tl.items[k].t);
            else if (tl.items[k].input)
                interaction_send(w, &tl.items[k].in, tl.items[k].t);
            else
                world_send(w, tl.items[k].node, tl.items[k].field, &tl.items[k].value, tl.items[k].t);
        }
    }
    if (viewpoint) {
        /* --viewpoint NAME: the initial view instead of the file's first
         * Viewpoint, which is not bound (6.53, as "#NAME" in a URL): it
         * gets set_bind TRUE as the world starts */
        Node *vp = world_find(w, viewpoint);
        if (!vp || vp->type->standard != STANDARD_Viewpoint) {
            fprintf(stderr, "vrml snap: no Viewpoint named '%s'\n", viewpoint);
            goto cleanup;
        }
        Value on;
        value_init(&on, VT_SFBool);
        on.u.b = true;
        world_skip_first_bind(w, BIND_VIEWPOINT);
        world_send(w, vp, F_Viewpoint_set_bind, &on, -INFINITY);
    }
    if (snaps.nat == 0) {
        fprintf(stderr, "vrml snap: nothing to snap: give --at, --every with --until, or 'AT snap' lines\n");
        goto cleanup;
    }
    qsort(snaps.at, snaps.nat, sizeof *snaps.at, compare_doubles);
    if (fields_arg && !snapshot_log_set_fields(&log, fields_arg)) {
        fprintf(stderr, "vrml snap: out of memory\n");
        goto cleanup;
    }
    if (!make_folders(out_dir, 0777)) {
        fprintf(stderr, "vrml snap: cannot make '%s': %s\n", out_dir, strerror(errno));
        goto cleanup;
    }
    char jpath[4096];
    snprintf(jpath, sizeof jpath, "%s/snapshots.jsonl", out_dir);
    jsonl = fopen(jpath, "w");
    if (!jsonl) {
        fprintf(stderr, "vrml snap: cannot write '%s': %s\n", jpath, strerror(errno));
        goto cleanup;
    }
    log.out = jsonl;
    ctx = offscreen_new(width * ss, height * ss, &runtime);
    drawing = ctx && headless_init(&h, &loader.loader, &runtime);
    rgb = malloc((size_t)width * (size_t)height * 3);
    if (!drawing || !rgb) {
        if (drawing)
            fprintf(stderr, "vrml snap: out of memory\n");
        goto cleanup;
    }
    /* every time the world must run at: the snapshots and the timeline */
    /* the world always starts at time 0 (DESIGN 8), so a snapshot does
     * not depend on which other times were asked for */
    double first_tick = snaps.at[0] < 0.0 ? snaps.at[0] : 0.0, last_snap = snaps.at[snaps.nat - 1];
    size_t audio_ticks = 0;
    if (audio_path) {
        double span = (last_snap - first_tick) / SOUNDTRACK_TICK;
        double most = (double)SOUNDTRACK_MAX_SAMPLES / SOUND_MIX_RATE;
        if (!(last_snap - first_tick <= most)) {
            fprintf(stderr, "vrml snap: --audio: at most %.0f s of soundtrack (a WAV file's 4 GiB)\n", most);
            goto cleanup;
        }
        audio_ticks = (size_t)ceil(span);
    }
    size_t nticks = snaps.nat + tl.count + 1 + audio_ticks;
    ticks = malloc(nticks * sizeof *ticks);
    if (!ticks)
        goto cleanup;
    memcpy(ticks, snaps.at, snaps.nat * sizeof *ticks);
    for (size_t k = 0; k < tl.count; k++)
        ticks[snaps.nat + k] = tl.items[k].t;
    for (size_t k = 0; k < audio_ticks; k++) /* multiples: no drift */
        ticks[snaps.nat + tl.count + k] = first_tick + (double)k * SOUNDTRACK_TICK;
    ticks[nticks - 1] = first_tick;
    qsort(ticks, nticks, sizeof *ticks, compare_doubles);
    if (audio_path && !soundtrack_open(&track, audio_path, first_tick)) {
        fprintf(stderr, "vrml snap: cannot write '%s': %s\n", audio_path, strerror(errno));
        goto cleanup;
    }
    SnapshotSink sink = { out_dir, &log };
    bool progress = isatty(fileno(stderr)) && snaps.nat > 1;
    size_t next = 0;
    for (size_t k = 0; k < nticks; k++) {
        if (k && ticks[k] == ticks[k - 1])
            continue;
        sim_clock_set(&clock, ticks[k]);
        world_tick(w);
        if (audio_path && ticks[k] <= last_snap) {
            /* the sound up to this tick, heard as the world is now */
            Frame f;
            if (!interaction_frame(w, &f)) {
                fprintf(stderr, "vrml snap: out of memory\n");
                goto cleanup;
            }
            soundtrack_add(&track, &f, ticks[k]);
            frame_free(&f);
        }
        while (next < snaps.nat && snaps.at[next] == ticks[k]) {
            if (!snapshot_take(&h, ctx, &sink, (int)next, ticks[k], w, scene, width, height, ss, rgb, &runtime))
                goto cleanup;
            diag_free(&runtime); /* printed by the sink */
            next++;
            if (progress) {
                fprintf(stderr, "\rsnapshot %zu of %zu", next, snaps.nat);
                printer.mid_line = true;
            }
        }
    }
    if (progress)
        fputc('\n', stderr);
    world_end(w); /* Scripts' shutdown(), at the last tick's time */
    rc = 0;
    if (audio_path && !soundtrack_close(&track)) {
        fprintf(stderr, "vrml snap: error writing '%s'\n", audio_path);
        rc = 1;
    }
cleanup:
    if (track.out)
        soundtrack_close(&track);
    if (jsonl && fclose(jsonl) != 0 && rc == 0) {
        fprintf(stderr, "vrml snap: error writing snapshots.jsonl\n");
        rc = 1;
    }
    free(ticks);
    free(rgb);
    snapshot_log_free(&log);
    if (drawing)
        headless_free(&h);
    diag_free(&runtime);
    offscreen_free(ctx);
    timeline_free(&tl);
    world_free(w);
    scene_free(scene);
done:
    if (have_loader)
        url_loader_free(&loader);
    free(snaps.at);
    return rc;
}
