/* bench_script: Script nodes (issue 9).
 *
 *   bench_script [RUNS] [call|many]     (default 5, both)
 *
 *   call:   one Script whose eventIn reads an SFVec3f and whose eventOut
 *           writes one (routed to a Transform), called 100,000 times, one
 *           event sent in a tick: microseconds per call, the tick's own
 *           work included (the aim: under 2 us), and that tick's own work
 *           (the event sent to the Transform instead);
 *   many:   1,000 Scripts, each called every tick by a TimeSensor's
 *           fraction and sending an SFVec3f to its own Transform, 600
 *           ticks: milliseconds per tick (the aim: under 5 ms);
 *   memory: the bytes the engine holds for those 1,000 Scripts after
 *           their initialize(), and the process's peak RSS.
 * Times are the median of RUNS runs (CLOCK_MONOTONIC). */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, open_memstream */

#include "../src/core/parser.h"
#include "../src/events/world.h"
#include "../src/nodes/catalog.h"
#include "../src/script/scripting.h"
#include "bench_clock.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

static double seconds(void) { return clock_seconds(CLOCK_MONOTONIC); }

static const char call_world[] =
    "#VRML V2.0 utf8\n"
    "DEF T Transform {}\n"
    "DEF S Script {\n"
    "  eventIn SFVec3f set_v\n"
    "  eventOut SFVec3f v_changed\n"
    "  url \"javascript: function set_v(v, t) { v_changed = new SFVec3f(v.x + 1, v.y * 2, -v.z); }\"\n"
    "}\n"
    "ROUTE S.v_changed TO T.set_translation\n";

static char *many_world(size_t *len)
{
    char *buf;
    FILE *f = open_memstream(&buf, len);
    fputs("#VRML V2.0 utf8\nDEF TS TimeSensor { loop TRUE cycleInterval 2 }\n", f);
    for (int k = 0; k < 1000; k++)
        fprintf(f,
                "DEF X%d Transform { children Shape { geometry Box {} } }\n"
                "DEF S%d Script {\n"
                "  eventIn SFFloat set_fraction\n"
                "  eventOut SFVec3f position\n"
                "  field SFFloat radius %d\n"
                "  url \"javascript: function set_fraction(f, t) {\n"
                "    position = new SFVec3f(radius * Math.cos(6.2832 * f), 0, radius * Math.sin(6.2832 * f)); }\"\n"
                "}\n"
                "ROUTE TS.fraction_changed TO S%d.set_fraction\n"
                "ROUTE S%d.position TO X%d.set_translation\n",
                k, k, 1 + k % 10, k, k, k);
    fclose(f);
    return buf;
}

static Scene *parse(const Registry *reg, const char *text, size_t len)
{
    DiagList d;
    diag_init(&d);
    Scene *s = vrml_parse_memory(reg, "bench.wrl", text, len, &d);
    if (!s) {
        diag_print(&d, stderr);
        exit(1);
    }
    diag_free(&d);
    return s;
}

/* Seconds per call of the one Script (target "S.set_v"), or per event
 * sent straight to the Transform (target "T.translation": the tick's own
 * part of the figure). */
static double time_calls(const Registry *reg, int calls, const char *node, const char *name)
{
    Scene *s = parse(reg, call_world, strlen(call_world));
    SimClock clock;
    sim_clock_init(&clock, 0.0);
    World *w = world_new(s, &clock.base);
    Node *script = world_find(w, node);
    int field = node_type_field(script->type, name);
    world_tick(w); /* initialize() */
    double t0 = seconds();
    for (int k = 1; k <= calls; k++) {
        Value v;
        value_init(&v, VT_SFVec3f);
        v.u.v[0] = (float)k;
        world_send(w, script, field, &v, k);
        sim_clock_set(&clock, k);
        world_tick(w);
    }
    double dt = seconds() - t0;
    world_free(w);
    scene_free(s);
    return dt / calls;
}

/* Seconds per tick of the 1,000 Scripts; *bytes: the engine's memory. */
static double time_many(const Registry *reg, const char *text, size_t len, int ticks, size_t *bytes)
{
    Scene *s = parse(reg, text, len);
    SimClock clock;
    sim_clock_init(&clock, 0.0);
    World *w = world_new(s, &clock.base);
    world_tick(w); /* every initialize(), the first fractions */
    *bytes = scripting_memory(w);
    double t0 = seconds();
    for (int k = 1; k <= ticks; k++) {
        sim_clock_set(&clock, k / 60.0);
        world_tick(w);
    }
    double dt = seconds() - t0;
    world_free(w);
    scene_free(s);
    return dt / ticks;
}

int main(int argc, char **argv)
{
    int runs = argc > 1 ? atoi(argv[1]) : 5;
    const char *only = argc > 2 ? argv[2] : "";
    if (runs < 1 || runs > 100) {
        fprintf(stderr, "usage: bench_script [RUNS] [call|many]\n");
        return 2;
    }
    Registry reg;
    DiagList d;
    registry_init(&reg);
    diag_init(&d);
    if (!catalog_register(&reg, &d))
        return 1;
    double times[100], cpu[100];
    for (int r = 0; r < runs && strcmp(only, "many") != 0; r++) {
        double c0 = clock_seconds(CLOCK_PROCESS_CPUTIME_ID);
        times[r] = time_calls(&reg, 100000, "S", "set_v");
        cpu[r] = (clock_seconds(CLOCK_PROCESS_CPUTIME_ID) - c0) / 100000;
    }
    double base[100];
    for (int r = 0; r < runs && strcmp(only, "many") != 0; r++)
        base[r] = time_calls(&reg, 100000, "T", "translation");
    if (strcmp(only, "many") != 0) {
        printf("call: one Script, SFVec3f in and out, 100,000 calls, median of %d runs:\n", runs);
        printf("  %.3f us per call (%.0f calls/s); CPU time %.3f us per call\n", median_of(times, runs) * 1e6,
               1.0 / median_of(times, runs), median_of(cpu, runs) * 1e6);
        printf("  of which the tick itself (the same event sent to the Transform): %.3f us\n",
               median_of(base, runs) * 1e6);
    }
    if (strcmp(only, "call") == 0)
        return 0;
    size_t len, bytes = 0;
    char *text = many_world(&len);
    for (int r = 0; r < runs; r++)
        times[r] = time_many(&reg, text, len, 600, &bytes);
    free(text);
    printf("many: 1,000 Scripts called every tick, 600 ticks, median of %d runs:\n", runs);
    printf("  %.3f ms per tick\n", median_of(times, runs) * 1e3);
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    printf("memory: the engine holds %.1f MB for the 1,000 Scripts (%.1f KB each); peak RSS %.1f MB\n",
           bytes / 1048576.0, bytes / 1000.0 / 1024.0, ru.ru_maxrss / 1024.0);
    registry_free(&reg);
    diag_free(&d);
    return 0;
}
