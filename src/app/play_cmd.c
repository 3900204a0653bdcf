/* vrml play WORLD [--size WxH] [--viewpoint NAME] [--record FILE]
 *            [--timeline FILE [--step DT] --out DIR]
 *            [--script-timeout S] [--script-memory MB]
 * The world in a window (window.h, GLFW), drawn by the renderer snap
 * uses. In real time the clock is the wall clock in seconds since 1970
 * (SFTime, 4.11) and the window's input goes to the world as the
 * timeline's input lines (interaction.h), recorded with --record; with
 * --timeline the simulated clock of trace and snap runs the timeline,
 * its 'AT snap' lines written to DIR as snap writes them, and the player
 * quits after its last line. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */

#include "commands.h"
#include "options.h"
#include "play_sound.h"

#include "../core/alloc.h"
#include "../core/parser.h"
#include "../core/value_print.h"
#include "../events/bindable.h"
#include "../events/timeline.h"
#include "../events/world.h"
#include "../nodes/catalog.h"
#include "../nodes/inline.h"
#include "../nodes/interaction.h"
#include "../nodes/unimplemented.h"
#include "../render/gl.h"
#include "../render/headless.h"
#include "../render/image_io.h"
#include "../render/snapshot.h"
#include "../render/window.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define KEY_REPEAT 0.1     /* seconds of wall time between a held key's inputs */
#define KEY_BURST 10       /* at most that many a frame after a stall */
#define MESSAGE_SECONDS 5  /* a warning stays in the status line so long */
#define MAX_TICKS 1e8      /* --timeline with --step, as trace */

/* The real-time clock: the frame's time, read from the wall clock once a
 * frame so that every event of the frame has the same timestamp. */
typedef struct {
    Clock base; /* first, so a RealClock* is a Clock* */
    double t;
} RealClock;

static double real_now(const Clock *c) { return ((const RealClock *)c)->t; }

static double seconds_of(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* Never back, never the same twice (4.11: time goes forward; a clock set
 * back or two frames within its resolution). */
static void real_clock_advance(RealClock *c)
{
    double now = seconds_of(CLOCK_REALTIME);
    c->t = now > c->t ? now : nextafter(c->t, INFINITY);
}

typedef enum {
    BUTTON_UP,
    BUTTON_PRESSED,  /* the press is sent; the next tick says who has it */
    BUTTON_SENSOR,   /* a sensor has the pointer until release */
    BUTTON_NAVIGATE  /* no sensor: the drag navigates */
} ButtonState;

typedef struct {
    const char *path;
    Scene *scene;
    World *w;
    /* Inlines in real time: a level's files fetched in the background
     * while frames go on, then read between two frames */
    bool loading;
    int level;
    size_t media_from, level_end; /* inline_prefetch_level's */
    UrlLoader *loader;
    Unimplemented *missing;
    Window *win;
    PlaySound *sound;        /* real time only; NULL in a replay */
    Headless h;
    bool drawing;
    DiagList runtime;
    FILE *record;
    bool record_failed;
    double now;              /* this frame's time */
    WindowEvent release;     /* a release kept for the next frame */
    bool has_release;
    double t0;               /* the session's first frame */
    int width, height;       /* the framebuffer drawn into */
    /* the pointer */
    double mx, my;           /* where it is */
    double sent_x, sent_y;   /* the last "pointer" sent */
    ButtonState button;
    double drag_x, drag_y;   /* where the last navigation step ended */
    /* the movement keys held: when each sends again (monotonic seconds) */
    bool held[WINDOW_KEY_COUNT];
    double repeat_at[WINDOW_KEY_COUNT];
    bool quit;
    /* F12 */
    bool shot;
    int shot_next;
    SnapshotBuffer pixels;
    unsigned char *rgb;
    /* Scripts' messages (errors, print, alert), gathered a frame long */
    FILE *scripts;
    char *scripts_text;
    size_t scripts_size;
    /* the title's status part */
    char message[400];
    double message_until;
    char title[1024];
} Player;

/* "key NAME" names (input_key_name) of the window's keys. */
static const char *const key_names[WINDOW_KEY_COUNT] = {
    [WINDOW_KEY_UP] = "Up", [WINDOW_KEY_DOWN] = "Down", [WINDOW_KEY_LEFT] = "Left",
    [WINDOW_KEY_RIGHT] = "Right", [WINDOW_KEY_W] = "W", [WINDOW_KEY_A] = "A", [WINDOW_KEY_S] = "S",
    [WINDOW_KEY_D] = "D", [WINDOW_KEY_PAGE_UP] = "PageUp", [WINDOW_KEY_PAGE_DOWN] = "PageDown",
    [WINDOW_KEY_HOME] = "Home", [WINDOW_KEY_H] = "H",
};

static bool key_moves(WindowKey k) { return k >= WINDOW_KEY_UP && k <= WINDOW_KEY_D; }

/* Diagnostics of the running world: on stderr as they come, the last one
 * in the status line for a while. */
static void player_diag(void *user, const Diag *d)
{
    Player *p = user;
    diag_print_one(d, stderr);
    snprintf(p->message, sizeof p->message, "%s: %s", d->severity == DIAG_ERROR ? "error" : "warning", d->message);
    p->message_until = seconds_of(CLOCK_MONOTONIC) + MESSAGE_SECONDS;
}

static void note(Player *p, const char *text)
{
    fprintf(stderr, "vrml play: %s\n", text);
    snprintf(p->message, sizeof p->message, "%s", text);
    p->message_until = seconds_of(CLOCK_MONOTONIC) + MESSAGE_SECONDS;
}

/* What Scripts wrote since the last frame: to stderr, and its last line
 * to the status line. The stream starts again at 0 (glibc's memstream
 * then reports only what follows), so it does not grow. */
static void take_script_messages(Player *p)
{
    if (!p->scripts || fflush(p->scripts) != 0 || p->scripts_size == 0)
        return;
    fwrite(p->scripts_text, 1, p->scripts_size, stderr);
    size_t end = p->scripts_size;
    while (end > 0 && p->scripts_text[end - 1] == '\n')
        end--;
    size_t start = end;
    while (start > 0 && p->scripts_text[start - 1] != '\n')
        start--;
    if (end > start) {
        int n = (int)(end - start < sizeof p->message - 1 ? end - start : sizeof p->message - 1);
        snprintf(p->message, sizeof p->message, "%.*s", n, p->scripts_text + start);
        p->message_until = seconds_of(CLOCK_MONOTONIC) + MESSAGE_SECONDS;
    }
    rewind(p->scripts);
}

/* One line of the recording: the time from the session's start, written
 * so that it reads back the same. */
static void record_line(Player *p, const char *line)
{
    if (!p->record)
        return;
    char t[40];
    format_double(p->now - p->t0, t, sizeof t);
    if (fprintf(p->record, "%s %s\n", t, line) < 0)
        p->record_failed = true;
}

/* Input for this frame's tick. */
static void send_input(Player *p, const Input *in)
{
    if (!interaction_send(p->w, in, p->now)) {
        note(p, "out of memory: input lost");
        return;
    }
    char line[256];
    input_format(in, line, sizeof line);
    record_line(p, line);
}

static void send_pointer(Player *p)
{
    if (p->mx == p->sent_x && p->my == p->sent_y)
        return;
    Input in = { .kind = INPUT_POINTER, .v = { p->mx, p->my } };
    send_input(p, &in);
    p->sent_x = p->mx;
    p->sent_y = p->my;
}

/* The drag since the last step, as the bound NavigationInfo navigates. */
static void navigate(Player *p, double x, double y)
{
    if (x == p->drag_x && y == p->drag_y)
        return;
    Input in;
    if (interaction_drag_input(p->w, p->drag_x, p->drag_y, x, y, &in))
        send_input(p, &in);
    p->drag_x = x;
    p->drag_y = y;
}

static void send_key(Player *p, WindowKey k)
{
    Input in = { .kind = INPUT_KEY };
    snprintf(in.key, sizeof in.key, "%s", key_names[k]);
    send_input(p, &in);
}

static void on_button(Player *p, const WindowEvent *ev)
{
    if (ev->button != 0)
        return;
    p->mx = ev->x;
    p->my = ev->y;
    send_pointer(p); /* the press or release happens where the pointer is */
    if (ev->down && p->button == BUTTON_UP) {
        Input in = { .kind = INPUT_PRESS };
        send_input(p, &in);
        p->button = BUTTON_PRESSED;
        p->drag_x = ev->x;
        p->drag_y = ev->y;
    } else if (!ev->down && p->button != BUTTON_UP) {
        if (p->button == BUTTON_NAVIGATE)
            navigate(p, ev->x, ev->y);
        Input in = { .kind = INPUT_RELEASE };
        send_input(p, &in);
        p->button = BUTTON_UP;
    }
}

static void on_key(Player *p, const WindowEvent *ev, double mono)
{
    WindowKey k = ev->key;
    if (!ev->down) {
        p->held[k] = false;
        return;
    }
    if (k == WINDOW_KEY_ESCAPE || k == WINDOW_KEY_Q)
        p->quit = true;
    else if (k == WINDOW_KEY_F12)
        p->shot = true;
    else if (key_names[k]) {
        send_key(p, k);
        if (key_moves(k)) {
            p->held[k] = true;
            p->repeat_at[k] = mono + KEY_REPEAT;
        }
    }
}

/* The window's input since the last frame, as inputs for this one: the
 * pointer at most once (and where a button goes down or up), one key
 * input per KEY_REPEAT of a movement key held. */
static void take_input(Player *p)
{
    double mono = seconds_of(CLOCK_MONOTONIC);
    WindowEvent ev;
    if (p->has_release) {
        p->has_release = false;
        on_button(p, &p->release);
    }
    while (window_next_event(p->win, &ev)) {
        if (ev.kind == WINDOW_EVENT_BUTTON && !ev.down && ev.button == 0 && p->button == BUTTON_PRESSED) {
            /* a click within one frame: the release waits for the next
             * tick, since in the press's timestamp a sensor's isActive
             * sends once (4.10.4), and the press must reach the sensor
             * before the drag is taken for navigation */
            p->release = ev;
            p->has_release = true;
            break;
        }
        if (ev.kind == WINDOW_EVENT_MOTION) {
            p->mx = ev.x;
            p->my = ev.y;
        } else if (ev.kind == WINDOW_EVENT_BUTTON) {
            on_button(p, &ev);
        } else {
            on_key(p, &ev, mono);
        }
    }
    send_pointer(p);
    if (p->button == BUTTON_NAVIGATE)
        navigate(p, p->mx, p->my);
    for (int k = 0; k < WINDOW_KEY_COUNT; k++) {
        if (!p->held[k])
            continue;
        for (int n = 0; n < KEY_BURST && mono >= p->repeat_at[k]; n++) {
            send_key(p, (WindowKey)k);
            p->repeat_at[k] += KEY_REPEAT;
        }
        if (mono >= p->repeat_at[k])
            p->repeat_at[k] = mono + KEY_REPEAT;
    }
}

/* The title: the world, the Viewpoint's description, then the status
 * line (the Anchor under the pointer, the last warning). */
static void update_title(Player *p)
{
    const char *desc = interaction_viewpoint_description(p->w);
    const char *status = interaction_status(p->w);
    char title[sizeof p->title];
    int n = snprintf(title, sizeof title, "vrml play \u2014 %s%s%s", p->path, desc && *desc ? " \u2014 " : "",
                     desc ? desc : "");
    if (n >= 0 && (size_t)n < sizeof title && status && *status)
        n += snprintf(title + n, sizeof title - (size_t)n, " \u2014 %s", status);
    size_t fetching = p->loading ? url_loader_fetching(p->loader) : 0;
    if (n >= 0 && (size_t)n < sizeof title && p->loading && fetching)
        n += snprintf(title + n, sizeof title - (size_t)n, " \u2014 loading Inlines (level %d): %zu file%s\u2026",
                      p->level + 1, fetching, fetching == 1 ? "" : "s");
    else if (n >= 0 && (size_t)n < sizeof title && p->loading)
        n += snprintf(title + n, sizeof title - (size_t)n, " \u2014 loading Inlines (level %d)\u2026", p->level + 1);
    take_script_messages(p);
    if (p->message[0] && seconds_of(CLOCK_MONOTONIC) > p->message_until)
        p->message[0] = '\0';
    if (n >= 0 && (size_t)n < sizeof title && p->message[0])
        snprintf(title + n, sizeof title - (size_t)n, " \u2014 %s", p->message);
    if (strcmp(title, p->title) != 0) {
        memcpy(p->title, title, sizeof title);
        window_set_title(p->win, title);
    }
}

/* The frame's sound alone (the window minimised). */
static bool hear(Player *p)
{
    Frame f;
    if (!interaction_frame(p->w, &f)) {
        fprintf(stderr, "vrml play: out of memory\n");
        return false;
    }
    play_sound_frame(p->sound, &f, p->now, &p->runtime);
    frame_free(&f);
    return true;
}

/* The frame the viewer sees, drawn into the window's framebuffer. */
static bool draw(Player *p, int width, int height)
{
    Frame f;
    if (!interaction_frame(p->w, &f)) {
        fprintf(stderr, "vrml play: out of memory\n");
        return false;
    }
    bool ok = headless_draw(&p->h, &f, width, height, &p->runtime);
    if (p->sound)
        play_sound_frame(p->sound, &f, p->now, &p->runtime);
    frame_free(&f);
    return ok;
}

/* F12: the window's pixels as vrml-shot-NNNN.png in the current folder,
 * the first name not taken; recorded as a snap line, so that the replay
 * writes the same frame. */
static void screenshot(Player *p)
{
    p->shot = false;
    char name[64], why[512];
    do
        snprintf(name, sizeof name, "vrml-shot-%04d.png", p->shot_next++);
    while (access(name, F_OK) == 0 && p->shot_next < 10000);
    glFinish();
    const unsigned char *rgba = snapshot_read_framebuffer(&p->pixels, p->width, p->height);
    unsigned char *rgb = malloc((size_t)p->width * (size_t)p->height * 3);
    if (!rgba || !rgb) {
        free(rgb);
        note(p, "out of memory: no screenshot");
        return;
    }
    for (int y = 0; y < p->height; y++) /* GL's rows are bottom to top */
        for (int x = 0; x < p->width; x++)
            memcpy(rgb + ((size_t)y * (size_t)p->width + (size_t)x) * 3,
                   rgba + ((size_t)(p->height - 1 - y) * (size_t)p->width + (size_t)x) * 4, 3);
    char text[600];
    if (image_write_png_rgb8(name, rgb, p->width, p->height, why, sizeof why)) {
        snprintf(text, sizeof text, "wrote %s (%dx%d)", name, p->width, p->height);
        record_line(p, "snap");
    } else {
        snprintf(text, sizeof text, "cannot write %s: %s", name, why);
    }
    free(rgb);
    note(p, text);
}

/* Between two frames: the next level of Inlines asked for, or, once its
 * files are in, read. */
static void load_some(Player *p)
{
    if (url_loader_fetching(p->loader))
        return; /* the level's files (or the last one's textures) */
    if (!p->level_end) {
        inline_show_bounds(p->w); /* until the level's files come */
        p->level_end = inline_prefetch_level(p->w, &p->media_from);
        if (p->level_end || url_loader_fetching(p->loader))
            return;
        /* all in: what the world reads later (set_url, an Anchor's
         * world, Scripts' worlds) is read at once */
        p->loading = false;
        url_loader_set_background(p->loader, false);
        if (!inline_attach(p->w))
            note(p, "out of memory: Inlines made while the world runs are not read");
    } else {
        size_t first = p->scene->node_count;
        inline_read_level(p->w, p->level_end);
        unimplemented_warn(p->missing, p->scene, first, MISSING_ANY, &p->runtime);
        p->level_end = 0;
        p->level++;
    }
}

/* Real time: a frame is the window's input, one tick at the wall clock's
 * time, the frame drawn and shown, until Esc, Q or the window closes. */
static int run_real_time(Player *p, RealClock *clock)
{
    window_set_swap_interval(p->win, 1);
    bool first = true;
    while (!p->quit && !window_should_close(p->win)) {
        window_poll(p->win);
        real_clock_advance(clock);
        p->now = clock->t;
        if (first) {
            p->t0 = p->now;
            first = false;
        }
        int fw, fh;
        window_framebuffer_size(p->win, &fw, &fh);
        if ((fw != p->width || fh != p->height) && fw > 0 && fh > 0) {
            p->width = fw;
            p->height = fh;
            interaction_resize(p->w, fw, fh);
            if (p->record) {
                char t[40];
                format_double(p->now - p->t0, t, sizeof t);
                fprintf(p->record, "# the window is %dx%d from %s\n", fw, fh, t);
            }
        }
        take_input(p);
        world_tick(p->w);
        if (p->button == BUTTON_PRESSED)
            p->button = interaction_sensor_active(p->w) ? BUTTON_SENSOR : BUTTON_NAVIGATE;
        if (fw > 0 && fh > 0) { /* not while minimised */
            if (!draw(p, p->width, p->height))
                return 1;
            diag_free(&p->runtime); /* printed by the sink */
            if (p->shot)
                screenshot(p);
        } else if (!hear(p)) { /* minimised: still heard */
            return 1;
        }
        update_title(p);
        window_swap(p->win);
        if (p->loading)
            load_some(p);
    }
    /* the end state, as the replay's last image */
    record_line(p, "snap");
    return 0;
}

typedef struct {
    double *at;
    size_t count, cap;
} Times;

static bool add_time(Times *t, double v)
{
    if (!GROW(t->at, t->cap, t->count + 1, 16))
        return false;
    t->at[t->count++] = v;
    return true;
}

/* --timeline: the simulated clock ticks at k * step and at the
 * timeline's times up to its last line, each tick shown in the window;
 * the snapshots are snap's (the window's framebuffer is --size). The
 * window's input is not taken (the timeline is the input), but Esc, Q
 * and closing the window end the run. */
static int run_timeline(Player *p, SimClock *clock, const Timeline *tl, const Times *snaps, double step,
                        const char *out_dir, int width, int height)
{
    window_set_swap_interval(p->win, 0);
    double last = 0.0;
    for (size_t k = 0; k < tl->count; k++)
        last = fmax(last, tl->items[k].t);
    double span = last / step;
    if (!(span < MAX_TICKS)) {
        fprintf(stderr, "vrml play: more than 10^8 ticks; use a larger --step\n");
        return 2;
    }
    size_t nsteps = (size_t)floor(span + 1e-9) + 1;
    size_t nticks = nsteps + tl->count;
    double *ticks = malloc(nticks * sizeof *ticks);
    FILE *jsonl = NULL;
    int rc = 1;
    if (!ticks) {
        fprintf(stderr, "vrml play: out of memory\n");
        return 1;
    }
    for (size_t k = 0; k < nsteps; k++)
        ticks[k] = (double)k * step;
    for (size_t k = 0; k < tl->count; k++)
        ticks[nsteps + k] = tl->items[k].t;
    qsort(ticks, nticks, sizeof *ticks, compare_doubles);
    SnapshotLog log;
    snapshot_log_init(&log, NULL);
    SnapshotSink sink = { out_dir, NULL };
    if (snaps->count) {
        char jpath[4096];
        if (!make_folders(out_dir, 0777)) {
            fprintf(stderr, "vrml play: cannot make '%s': %s\n", out_dir, strerror(errno));
            goto done;
        }
        snprintf(jpath, sizeof jpath, "%s/snapshots.jsonl", out_dir);
        if (!(jsonl = fopen(jpath, "w"))) {
            fprintf(stderr, "vrml play: cannot write '%s': %s\n", jpath, strerror(errno));
            goto done;
        }
        log.out = jsonl;
        sink.log = &log;
    }
    size_t next = 0;
    for (size_t k = 0; k < nticks && !p->quit; k++) {
        if (k && ticks[k] == ticks[k - 1])
            continue;
        window_poll(p->win);
        WindowEvent ev;
        while (window_next_event(p->win, &ev))
            if (ev.kind == WINDOW_EVENT_KEY && ev.down && (ev.key == WINDOW_KEY_ESCAPE || ev.key == WINDOW_KEY_Q))
                p->quit = true;
        if (p->quit || window_should_close(p->win))
            break;
        sim_clock_set(clock, ticks[k]);
        p->now = ticks[k];
        world_tick(p->w);
        bool drawn = false;
        while (next < snaps->count && snaps->at[next] == ticks[k]) {
            int fw, fh;
            window_framebuffer_size(p->win, &fw, &fh);
            if (fw != width || fh != height) {
                fprintf(stderr, "vrml play: the window is %dx%d, not the %dx%d of --size: no snapshot\n", fw, fh,
                        width, height);
                goto done;
            }
            if (!snapshot_draw(&p->h, snapshot_read_framebuffer, &p->pixels, &sink, (int)next, ticks[k], p->w,
                               p->scene, width, height, 1, p->rgb, &p->runtime))
                goto done;
            diag_free(&p->runtime);
            drawn = true;
            next++;
        }
        if (!drawn) {
            if (!draw(p, width, height))
                goto done;
            diag_free(&p->runtime);
        }
        update_title(p);
        window_swap(p->win);
    }
    rc = 0;
done:
    snapshot_log_free(&log);
    if (jsonl && fclose(jsonl) != 0 && rc == 0) {
        fprintf(stderr, "vrml play: error writing snapshots.jsonl\n");
        rc = 1;
    }
    free(ticks);
    return rc;
}

static int usage(void)
{
    fputs("usage: vrml play WORLD [--size WxH] [--viewpoint NAME] [--record FILE]\n"
          "                 [--timeline FILE [--step DT] --out DIR]\n"
          "                 [--script-timeout SECONDS] [--script-memory MB]\n"
          "                 " NET_OPTIONS_USAGE "\n", stderr);
    return 2;
}

int cmd_play(const Registry *reg, int argc, char **argv)
{
    const char *path = NULL, *out_dir = NULL, *timeline_path = NULL, *viewpoint = NULL, *record_path = NULL;
    double step = NAN;
    int width = 640, height = 480;
    ScriptOptions script;
    script_options_default(&script);
    UrlOptions net;
    url_options_default(&net);
    for (int k = 0; k < argc; k++) {
        const char *a = argv[k];
        int so = option_script("play", argc, argv, &k, &script);
        if (so == 0)
            so = option_net("play", argc, argv, &k, &net);
        if (so < 0)
            return 2;
        if (so)
            continue;
        bool takes = strcmp(a, "--size") == 0 || strcmp(a, "--viewpoint") == 0 || strcmp(a, "--record") == 0 ||
                     strcmp(a, "--timeline") == 0 || strcmp(a, "--step") == 0 || strcmp(a, "--out") == 0;
        if (takes && k + 1 >= argc) {
            fprintf(stderr, "vrml play: %s needs a value\n", a);
            return 2;
        }
        if (strcmp(a, "--size") == 0) {
            if (!option_size(argv[++k], &width, &height)) {
                fprintf(stderr, "vrml play: --size wants WxH (1-8192), found '%s'\n", argv[k]);
                return 2;
            }
        } else if (strcmp(a, "--step") == 0) {
            if (!option_number(argv[++k], &step) || !(step > 0.0)) {
                fprintf(stderr, "vrml play: --step wants seconds > 0, found '%s'\n", argv[k]);
                return 2;
            }
        } else if (strcmp(a, "--viewpoint") == 0) {
            viewpoint = argv[++k];
        } else if (strcmp(a, "--record") == 0) {
            record_path = argv[++k];
        } else if (strcmp(a, "--timeline") == 0) {
            timeline_path = argv[++k];
        } else if (strcmp(a, "--out") == 0) {
            out_dir = argv[++k];
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "vrml play: unknown option '%s'\n", a);
            return 2;
        } else if (!path) {
            path = a;
        } else {
            fprintf(stderr, "vrml play: one world only\n");
            return 2;
        }
    }
    if (!path)
        return usage();
    if (!timeline_path && (out_dir || !isnan(step))) {
        fprintf(stderr, "vrml play: %s goes with --timeline\n", out_dir ? "--out" : "--step");
        return 2;
    }
    if (timeline_path && record_path) {
        fprintf(stderr, "vrml play: --record records the window's input; with --timeline the input is the timeline\n");
        return 2;
    }
    if (isnan(step))
        step = 0.1;

    DiagList diags;
    diag_init(&diags);
    UrlLoader loader;
    if (!url_loader_init(&loader, &net)) {
        fprintf(stderr, "vrml play: out of memory\n");
        return 1;
    }
    script.loader = &loader.loader;
    ParseOptions po = { .loader = &loader.loader };
    Scene *scene = vrml_parse_argument(reg, path, &po, &diags);
    Unimplemented missing = { 0 };
    if (scene) /* the player draws, sends events, plays sound and takes input */
        unimplemented_warn(&missing, scene, 0, MISSING_ANY, &diags);
    diag_print(&diags, stderr);
    diag_free(&diags);
    if (!scene) {
        url_loader_free(&loader);
        return 1;
    }

    Player p = { .path = path, .scene = scene, .width = width, .height = height,
                 .mx = width / 2.0, .my = height / 2.0, .sent_x = width / 2.0, .sent_y = height / 2.0 };
    diag_init(&p.runtime);
    diag_set_sink(&p.runtime, player_diag, &p);
    RealClock real = { { real_now }, seconds_of(CLOCK_REALTIME) };
    SimClock sim;
    sim_clock_init(&sim, 0.0);
    Timeline tl = { 0 };
    Times snaps = { 0 };
    int rc = 1;
    p.w = world_new(scene, timeline_path ? &sim.base : &real.base);
    script.real_time = !timeline_path; /* Date and Math.random as a browser's */
    p.scripts = open_memstream(&p.scripts_text, &p.scripts_size);
    script.messages = p.scripts ? p.scripts : stderr;
    script.frame_rate = timeline_path ? 1.0 / step : 0.0;
    if (!p.w || !scripting_configure(p.w, &script) || !interaction_attach(p.w, width, height)) {
        fprintf(stderr, "vrml play: out of memory\n");
        goto cleanup;
    }
    world_report_to(p.w, &p.runtime);
    p.missing = &missing;
    if (timeline_path) /* the whole world before time starts, as in snap */
        load_world_parts(p.w, &loader.loader, &missing, MISSING_ANY, &p.runtime);
    else
        world_set_loader(p.w, &loader.loader);
    p.loading = !timeline_path;
    p.loader = &loader;
    url_loader_set_background(&loader, p.loading);
    if (timeline_path) {
        if (!timeline_load(timeline_path, p.w, &tl, &diags)) {
            diag_print(&diags, stderr);
            diag_free(&diags);
            goto cleanup;
        }
        for (size_t k = 0; k < tl.count; k++) {
            const TimelineEntry *e = &tl.items[k];
            bool ok = e->snap    ? add_time(&snaps, e->t)
                    : e->input ? interaction_send(p.w, &e->in, e->t)
                               : world_send(p.w, e->node, e->field, &e->value, e->t);
            if (!ok) {
                fprintf(stderr, "vrml play: out of memory\n");
                goto cleanup;
            }
        }
        if (snaps.count && !out_dir) {
            fprintf(stderr, "vrml play: %s has 'AT snap' lines: give --out DIR\n", timeline_path);
            rc = 2;
            goto cleanup;
        }
    }
    if (viewpoint) {
        /* --viewpoint NAME: the initial view instead of the file's first
         * Viewpoint, which is not bound (6.53, as "#NAME" in a URL): it
         * gets set_bind TRUE as the world starts */
        Node *vp = world_find(p.w, viewpoint);
        if (!vp || vp->type->standard != STANDARD_Viewpoint) {
            fprintf(stderr, "vrml play: no Viewpoint named '%s'\n", viewpoint);
            goto cleanup;
        }
        Value on;
        value_init(&on, VT_SFBool);
        on.u.b = true;
        world_skip_first_bind(p.w, BIND_VIEWPOINT);
        world_send(p.w, vp, F_Viewpoint_set_bind, &on, -INFINITY);
    }
    if (record_path) {
        if (!(p.record = fopen(record_path, "w"))) {
            fprintf(stderr, "vrml play: cannot write '%s': %s\n", record_path, strerror(errno));
            goto cleanup;
        }
        fprintf(p.record, "# vrml play %s, window %dx%d: replay with\n# vrml snap %s --size %dx%d --timeline %s --out DIR\n",
                path, width, height, path, width, height, record_path);
    }
    char err[512], title[600];
    snprintf(title, sizeof title, "vrml play \u2014 %s", path);
    /* with a timeline the window is the snapshots' size, and stays so */
    p.win = window_open(width, height, !timeline_path, title, err, sizeof err);
    if (!p.win) {
        fprintf(stderr, "vrml play: cannot open a window: %s\n", err);
        goto cleanup;
    }
    window_framebuffer_size(p.win, &p.width, &p.height);
    if (!timeline_path && (p.width != width || p.height != height) && p.width > 0 && p.height > 0)
        interaction_resize(p.w, p.width, p.height); /* what the window system gave */
    p.drawing = headless_init(&p.h, &loader.loader, &p.runtime);
    p.rgb = malloc((size_t)width * (size_t)height * 3);
    if (!p.drawing || !p.rgb) {
        if (p.drawing)
            fprintf(stderr, "vrml play: out of memory\n");
        goto cleanup;
    }
    if (timeline_path) {
        if (snaps.count)
            qsort(snaps.at, snaps.count, sizeof *snaps.at, compare_doubles);
        rc = run_timeline(&p, &sim, &tl, &snaps, step, out_dir, width, height);
    } else {
        p.sound = play_sound_new();
        rc = run_real_time(&p, &real);
    }
    if (rc == 0)
        world_end(p.w); /* Scripts' shutdown(), at the last tick's time */
cleanup:
    if (p.record && (fclose(p.record) != 0 || p.record_failed) && rc == 0) {
        fprintf(stderr, "vrml play: error writing '%s'\n", record_path);
        rc = 1;
    }
    play_sound_free(p.sound);
    if (p.drawing)
        headless_free(&p.h);
    free(p.pixels.rgba);
    free(p.rgb);
    window_close(p.win);
    diag_free(&p.runtime);
    free(snaps.at);
    timeline_free(&tl);
    world_free(p.w);
    if (p.scripts) { /* what shutdown() wrote */
        take_script_messages(&p);
        fclose(p.scripts);
        free(p.scripts_text);
    }
    scene_free(scene);
    url_loader_free(&loader);
    return rc;
}
