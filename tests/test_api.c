#define _POSIX_C_SOURCE 200809L /* popen, mkdtemp */
/* The public API's contract (include/vrml/vrml.h, issue 13), through the
 * public header alone (and SHA-256 to compare frames with the digests
 * `vrml snap` logs): errors for bad files, fields and values; events
 * through the callback equal to `vrml trace` on the same ticks; frames
 * equal byte for byte to `vrml snap`'s; two worlds and two views at once;
 * open and close 1,000 times without growing memory.
 *
 *   test_api VRML VRML_SNAP WORLDS_DIR */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <vrml/vrml.h>

#include "../src/render/sha256.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *vrml_program, *snap_program, *worlds;

static char *world_path(const char *name)
{
    static char path[4096];
    snprintf(path, sizeof path, "%s/%s", worlds, name);
    return path;
}

/* text written to a temporary world file; its path (static). */
static const char *temp_world(const char *text)
{
    static char path[64];
    snprintf(path, sizeof path, "/tmp/vrml-api-%ld.wrl", (long)getpid());
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return path;
}

static void test_version(void **state)
{
    (void)state;
    assert_string_equal(vrml_version(), VRML_VERSION_STRING);
}

static void expect_error(char *error, const char *fragment)
{
    assert_non_null(error);
    if (!strstr(error, fragment))
        fprintf(stderr, "'%s' has no '%s'\n", error, fragment);
    assert_non_null(strstr(error, fragment));
    vrml_free(error);
}

static void test_errors(void **state)
{
    (void)state;
    char *error = NULL;
    assert_null(vrml_world_open("/no/such/world.wrl", &error));
    expect_error(error, "error:");
    const char *bad = temp_world("#VRML V2.0 utf8\nShape { geometry Box { size 1 } \n");
    assert_null(vrml_world_open(bad, &error));
    expect_error(error, ":2:");
    unlink(bad);
    assert_null(vrml_world_open(NULL, NULL)); /* no error wanted: none given */

    vrml_world *w = vrml_world_open(world_path("animated_lights.wrl"), &error);
    assert_non_null(w);
    assert_null(error);
    assert_int_equal(vrml_world_send(w, "NoSuch.intensity", "1", &error), -1);
    expect_error(error, "unknown node 'NoSuch'");
    assert_int_equal(vrml_world_send(w, "Warm.nothing", "1", &error), -1);
    expect_error(error, "no eventIn 'nothing'");
    assert_int_equal(vrml_world_send(w, "Warm.intensity", "bright", &error), -1);
    expect_error(error, "expected SFFloat value");
    assert_int_equal(vrml_world_send(w, "Warm", "1", &error), -1);
    expect_error(error, "expected NODE.FIELD");
    assert_int_equal(vrml_world_send(w, "Warm.intensity", NULL, &error), -1);
    expect_error(error, "error:");
    assert_null(vrml_world_get(w, "NoSuch.intensity"));
    assert_null(vrml_world_get(w, "Warm.nothing"));
    assert_null(vrml_world_get(w, "Warm.set_intensity")); /* an eventIn has no value */
    assert_null(vrml_world_get(w, "Warm"));
    /* time only goes forward */
    assert_int_equal(vrml_world_advance(w, -1), -1);
    assert_int_equal(vrml_world_advance(w, 0.5), 0);
    assert_int_equal(vrml_world_advance(w, 0.5), -1);
    assert_int_equal(vrml_world_advance(w, 0.25), -1);
    assert_true(vrml_world_time(w) == 0.5);
    vrml_world_close(w);
    vrml_world_close(NULL);
    assert_null(vrml_view_new(0, 10, &error));
    expect_error(error, "1 to 8192");
    assert_int_equal(vrml_view_render(NULL, NULL, NULL), -1);
    vrml_view *v = vrml_view_new(8, 8, NULL);
    w = vrml_world_open(world_path("animated_lights.wrl"), NULL);
    unsigned char px[8 * 8 * 3];
    assert_int_equal(vrml_view_render(v, w, px), -1); /* no tick yet */
    assert_int_equal(vrml_world_advance(w, 0), 0);
    assert_int_equal(vrml_view_render(v, w, px), 0);
    vrml_world_close(w);
    vrml_view_free(v);
}

typedef struct {
    char *text;
    size_t size, cap;
} Lines;

static void collect(void *user, const char *line)
{
    Lines *l = user;
    size_t n = strlen(line);
    if (l->size + n + 2 > l->cap) {
        l->cap = 2 * (l->size + n + 2);
        l->text = realloc(l->text, l->cap);
    }
    memcpy(l->text + l->size, line, n);
    l->size += n;
    l->text[l->size++] = '\n';
    l->text[l->size] = '\0';
}

/* What `vrml trace` prints for path over the ticks 0, step .. until. */
static char *trace_output(const char *path, double until, double step)
{
    char cmd[8192];
    snprintf(cmd, sizeof cmd, "'%s' trace '%s' --until %g --step %g 2>/dev/null", vrml_program, path, until, step);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    Lines out = { 0 };
    char line[4096];
    while (fgets(line, sizeof line, p)) {
        line[strcspn(line, "\n")] = '\0';
        collect(&out, line);
    }
    assert_int_equal(pclose(p), 0);
    return out.text;
}

static void test_events_equal_trace(void **state)
{
    (void)state;
    const char *names[] = { "animated_lights.wrl", "script_orbit.wrl" };
    for (int k = 0; k < 2; k++) {
        char *want = trace_output(world_path(names[k]), 2, 0.1);
        assert_non_null(want);
        vrml_world *w = vrml_world_open(world_path(names[k]), NULL);
        assert_non_null(w);
        Lines got = { 0 };
        vrml_world_on_event(w, collect, &got);
        for (int t = 0; t <= 20; t++)
            assert_int_equal(vrml_world_advance(w, t * 0.1), 0);
        vrml_world_close(w);
        assert_non_null(got.text);
        assert_string_equal(got.text, want);
        free(got.text);
        free(want);
    }
}

static void test_send_and_get(void **state)
{
    (void)state;
    vrml_world *w = vrml_world_open(world_path("animated_lights.wrl"), NULL);
    assert_non_null(w);
    Lines got = { 0 };
    vrml_world_on_event(w, collect, &got);
    assert_int_equal(vrml_world_send(w, "Ball.set_translation", "1 2 3", NULL), 0);
    assert_int_equal(vrml_world_send(w, "Clock.enabled", "FALSE", NULL), 0);
    assert_int_equal(vrml_world_advance(w, 0), 0);
    char *v = vrml_world_get(w, "Ball.translation");
    assert_string_equal(v, "1 2 3");
    vrml_free(v);
    v = vrml_world_get(w, "Ball.translation_changed");
    assert_string_equal(v, "1 2 3");
    vrml_free(v);
    v = vrml_world_get(w, "Clock.enabled");
    assert_string_equal(v, "FALSE");
    vrml_free(v);
    /* a trace line of its own for the event sent in */
    assert_non_null(got.text);
    assert_non_null(strstr(got.text, "0.000000 - Ball.set_translation 1 2 3\n"));
    free(got.text);
    vrml_world_close(w);
}

/* The digest `vrml snap` logs for path at time t at w x h. */
static void snap_digest(const char *path, double t, int w, int h, char digest[65])
{
    char dir[] = "/tmp/vrml-api-snap-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char cmd[8192];
    snprintf(cmd, sizeof cmd, "'%s' '%s' --at %g --size %dx%d --out '%s' 2>/dev/null", snap_program, path, t, w, h,
             dir);
    assert_int_equal(system(cmd), 0);
    char log[4200];
    snprintf(log, sizeof log, "%s/snapshots.jsonl", dir);
    FILE *f = fopen(log, "r");
    assert_non_null(f);
    char line[1 << 16];
    assert_non_null(fgets(line, sizeof line, f));
    fclose(f);
    const char *at = strstr(line, "\"pixels_sha256\":\"");
    assert_non_null(at);
    memcpy(digest, at + 17, 64);
    digest[64] = '\0';
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

static void test_frames_equal_snap(void **state)
{
    (void)state;
    enum { W = 96, H = 72 };
    const char *names[] = { "animated_lights.wrl", "lighting_tour.wrl" };
    unsigned char *rgb = malloc(W * H * 3);
    vrml_view *view = vrml_view_new(W, H, NULL);
    assert_non_null(view);
    for (int k = 0; k < 2; k++) {
        char want[65], got[65];
        snap_digest(world_path(names[k]), 1.5, W, H, want);
        vrml_world *w = vrml_world_open(world_path(names[k]), NULL);
        assert_non_null(w);
        /* snap's ticks: the start, then the snapshot's time */
        assert_int_equal(vrml_world_advance(w, 0), 0);
        assert_int_equal(vrml_world_advance(w, 1.5), 0);
        assert_int_equal(vrml_view_render(view, w, rgb), 0);
        sha256_hex(rgb, W * H * 3, got);
        assert_string_equal(got, want);
        vrml_world_close(w);
    }
    vrml_view_free(view);
    free(rgb);
}

static void test_two_worlds_two_views(void **state)
{
    (void)state;
    enum { W = 64, H = 48 };
    unsigned char *a1 = malloc(W * H * 3), *b1 = malloc(W * H * 3), *a2 = malloc(W * H * 3), *b2 = malloc(W * H * 3);
    /* each alone */
    vrml_view *v = vrml_view_new(W, H, NULL);
    vrml_world *a = vrml_world_open(world_path("animated_lights.wrl"), NULL);
    assert_int_equal(vrml_world_advance(a, 1), 0);
    assert_int_equal(vrml_view_render(v, a, a1), 0);
    vrml_world_close(a);
    vrml_world *b = vrml_world_open(world_path("script_orbit.wrl"), NULL);
    assert_int_equal(vrml_world_advance(b, 2), 0);
    assert_int_equal(vrml_view_render(v, b, b1), 0);
    vrml_world_close(b);
    vrml_view_free(v);
    /* both at once, interleaved, each with a view of its own */
    vrml_view *va = vrml_view_new(W, H, NULL), *vb = vrml_view_new(W, H, NULL);
    assert_non_null(va);
    assert_non_null(vb);
    a = vrml_world_open(world_path("animated_lights.wrl"), NULL);
    b = vrml_world_open(world_path("script_orbit.wrl"), NULL);
    assert_int_equal(vrml_world_advance(b, 0.5), 0);
    assert_int_equal(vrml_world_advance(a, 1), 0);
    assert_int_equal(vrml_world_advance(b, 2), 0);
    assert_int_equal(vrml_view_render(vb, b, b2), 0);
    assert_int_equal(vrml_view_render(va, a, a2), 0);
    assert_memory_not_equal(a2, b2, W * H * 3);
    assert_memory_equal(a1, a2, W * H * 3);
    assert_memory_equal(b1, b2, W * H * 3);
    vrml_world_close(a);
    vrml_world_close(b);
    vrml_view_free(va);
    vrml_view_free(vb);
    free(a1);
    free(b1);
    free(a2);
    free(b2);
}

static int calls;

static void stop_after_two(void *user, const char *line)
{
    (void)line;
    if (++calls == 2)
        vrml_world_on_event(user, NULL, NULL);
}

/* The callback may stop its calls; Scripts' shutdown() events come at
 * close, as trace prints them; what Scripts print is a warning. */
static void test_callback_and_scripts(void **state)
{
    (void)state;
    vrml_world *w = vrml_world_open(world_path("animated_lights.wrl"), NULL);
    calls = 0;
    vrml_world_on_event(w, stop_after_two, w);
    assert_int_equal(vrml_world_advance(w, 0), 0);
    assert_int_equal(vrml_world_advance(w, 0.1), 0);
    assert_int_equal(calls, 2);
    vrml_world_close(w);
    const char *path = temp_world("#VRML V2.0 utf8\n"
                                  "DEF T Transform {}\n"
                                  "DEF S Script { eventOut SFVec3f p url \"javascript:\n"
                                  "  function initialize() { print('hello'); }\n"
                                  "  function shutdown() { p = new SFVec3f(2, 0, 0); }\" }\n"
                                  "ROUTE S.p TO T.set_translation\n");
    char *want = trace_output(path, 0.5, 0.1);
    w = vrml_world_open(path, NULL);
    assert_non_null(w);
    Lines got = { 0 };
    vrml_world_on_event(w, collect, &got);
    for (int k = 0; k <= 5; k++)
        assert_int_equal(vrml_world_advance(w, k * 0.1), 0);
    char *said = vrml_world_warnings(w);
    assert_non_null(said);
    assert_non_null(strstr(said, "hello"));
    vrml_free(said);
    vrml_world_close(w);
    assert_non_null(want);
    assert_non_null(strstr(want, "S.p T.set_translation 2 0 0"));
    assert_string_equal(got.text, want);
    free(got.text);
    free(want);
    unlink(path);
}

/* Frames equal to snap's at a size that is not 4:3, in a world whose
 * VisibilitySensor (off to one side) sees through the viewer's size. */
static void test_frames_at_other_sizes(void **state)
{
    (void)state;
    const char *path = temp_world("#VRML V2.0 utf8\n"
                                  "DEF V VisibilitySensor { center 12 0 0 size 1 1 1 }\n"
                                  "Shape { appearance Appearance { material DEF M Material { diffuseColor 1 0 0 } }\n"
                                  "  geometry Box {} }\n"
                                  "DEF S Script { eventIn SFBool seen eventOut SFColor colour url \"javascript:\n"
                                  "  function seen(v) { colour = v ? new SFColor(0, 1, 0) : new SFColor(1, 0, 0); }\" }\n"
                                  "ROUTE V.isActive TO S.seen\nROUTE S.colour TO M.set_diffuseColor\n");
    static const int sizes[][2] = { { 200, 50 }, { 50, 200 } };
    for (int k = 0; k < 2; k++) {
        int W = sizes[k][0], H = sizes[k][1];
        char want[65], got[65];
        snap_digest(path, 1, W, H, want);
        vrml_world *w = vrml_world_open(path, NULL);
        vrml_view *v = vrml_view_new(W, H, NULL);
        assert_int_equal(vrml_world_set_size(w, W, H), 0);
        assert_int_equal(vrml_world_advance(w, 0), 0);
        assert_int_equal(vrml_world_advance(w, 1), 0);
        unsigned char *rgb = malloc((size_t)W * H * 3);
        assert_int_equal(vrml_view_render(v, w, rgb), 0);
        sha256_hex(rgb, (size_t)W * H * 3, got);
        assert_string_equal(got, want);
        free(rgb);
        vrml_view_free(v);
        vrml_world_close(w);
    }
    assert_int_equal(vrml_world_set_size(NULL, 1, 1), -1);
    unlink(path);
}

static long resident_kb(void)
{
    FILE *f = fopen("/proc/self/statm", "r");
    long pages = 0, rss = 0;
    if (f && fscanf(f, "%ld %ld", &pages, &rss) != 2)
        rss = 0;
    if (f)
        fclose(f);
    return rss * (sysconf(_SC_PAGESIZE) / 1024);
}

/* 1,000 worlds opened, run and closed: memory does not grow (LeakSanitizer
 * in the sanitizer build sees any block left). */
static void test_open_close_many(void **state)
{
    (void)state;
    long before = 0;
    for (int k = 0; k < 1000; k++) {
        vrml_world *w = vrml_world_open(world_path("animated_lights.wrl"), NULL);
        assert_non_null(w);
        assert_int_equal(vrml_world_advance(w, 0), 0);
        assert_int_equal(vrml_world_advance(w, 0.5), 0);
        char *v = vrml_world_get(w, "Warm.intensity");
        vrml_free(v);
        vrml_world_close(w);
        if (k == 49)
            before = resident_kb();
    }
    long grown = resident_kb() - before;
    if (grown > 8 * 1024)
        fprintf(stderr, "grew %ld kB over 950 worlds\n", grown);
    assert_true(grown <= 8 * 1024);
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: test_api VRML VRML_SNAP WORLDS_DIR\n");
        return 2;
    }
    vrml_program = argv[1];
    snap_program = argv[2];
    worlds = argv[3];
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_version),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_events_equal_trace),
        cmocka_unit_test(test_send_and_get),
        cmocka_unit_test(test_frames_equal_snap),
        cmocka_unit_test(test_two_worlds_two_views),
        cmocka_unit_test(test_callback_and_scripts),
        cmocka_unit_test(test_frames_at_other_sizes),
        cmocka_unit_test(test_open_close_many),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
