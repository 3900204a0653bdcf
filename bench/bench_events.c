/* bench_events: routed events per second and the time of one tick.
 *
 *   bench_events [TICKS] [RUNS]       (defaults 1000 and 5)
 *
 * Two generated worlds, simulated for TICKS ticks of 1/60 s with the
 * trace off:
 *   sensors: 1,000 looping TimeSensors, each driving a PositionInterpolator
 *            into a Transform (2 routed events per sensor per tick);
 *   chain:   10,000 Transforms routed translation_changed -> set_translation
 *            one after the other, one event sent into the first each tick.
 * Prints, as the median of RUNS runs: milliseconds per tick, microseconds
 * per tick, routed events per tick and routed events per second. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, open_memstream */

#include "../src/core/parser.h"
#include "../src/events/world.h"
#include "../src/nodes/catalog.h"
#include "bench_clock.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double seconds(void) { return clock_seconds(CLOCK_MONOTONIC); }

static char *sensors_world(size_t *len)
{
    char *buf;
    FILE *f = open_memstream(&buf, len);
    fputs("#VRML V2.0 utf8\n", f);
    for (int k = 0; k < 1000; k++)
        fprintf(f, "DEF T%d TimeSensor { loop TRUE cycleInterval %d }\n"
                   "DEF P%d PositionInterpolator { key [ 0 0.5 1 ] keyValue [ 0 0 0, %d 1 0, 0 0 0 ] }\n"
                   "DEF X%d Transform { children Shape { geometry Box {} } }\n"
                   "ROUTE T%d.fraction_changed TO P%d.set_fraction\n"
                   "ROUTE P%d.value_changed TO X%d.set_translation\n",
                k, 1 + k % 7, k, k, k, k, k, k, k);
    fclose(f);
    return buf;
}

static char *chain_world(size_t *len)
{
    char *buf;
    FILE *f = open_memstream(&buf, len);
    fputs("#VRML V2.0 utf8\n", f);
    for (int k = 0; k < 10000; k++)
        fprintf(f, "DEF C%d Transform {}\n", k);
    for (int k = 0; k + 1 < 10000; k++)
        fprintf(f, "ROUTE C%d.translation_changed TO C%d.set_translation\n", k, k + 1);
    fclose(f);
    return buf;
}

/* Runs the world for ticks; returns seconds, and the events delivered. */
static double run(const Registry *reg, const char *text, size_t len, int ticks, bool chain,
                  unsigned long long *events)
{
    DiagList d;
    diag_init(&d);
    Scene *s = vrml_parse_memory(reg, "bench.wrl", text, len, &d);
    if (!s) {
        diag_print(&d, stderr);
        exit(1);
    }
    diag_free(&d);
    SimClock clock;
    sim_clock_init(&clock, 0.0);
    World *w = world_new(s, &clock.base);
    Node *first = chain ? world_find(w, "C0") : NULL;
    int field = first ? node_type_field(first->type, "translation") : -1;
    double t0 = seconds();
    for (int k = 0; k < ticks; k++) {
        double now = k / 60.0;
        if (first) {
            Value v;
            value_init(&v, VT_SFVec3f);
            v.u.v[0] = (float)k;
            world_send(w, first, field, &v, now);
        }
        sim_clock_set(&clock, now);
        world_tick(w);
    }
    double dt = seconds() - t0;
    *events = world_events_delivered(w);
    world_free(w);
    scene_free(s);
    return dt;
}

int main(int argc, char **argv)
{
    int ticks = argc > 1 ? atoi(argv[1]) : 1000, runs = argc > 2 ? atoi(argv[2]) : 5;
    if (ticks < 1 || runs < 1 || runs > 100) {
        fprintf(stderr, "usage: bench_events [TICKS] [RUNS]\n");
        return 2;
    }
    Registry reg;
    DiagList d;
    registry_init(&reg);
    diag_init(&d);
    if (!catalog_register(&reg, &d))
        return 1;
    const char *names[2] = { "sensors (1,000 TimeSensor -> interpolator -> Transform)",
                             "chain (10,000 routed exposedFields)" };
    for (int world = 0; world < 2; world++) {
        size_t len;
        char *text = world ? chain_world(&len) : sensors_world(&len);
        double times[100];
        unsigned long long events = 0;
        for (int r = 0; r < runs; r++)
            times[r] = run(&reg, text, len, ticks, world == 1, &events);
        double med = median_of(times, runs);
        printf("%s, %d ticks, median of %d runs:\n", names[world], ticks, runs);
        printf("  %.3f ms per tick, %.0f events per tick, %.2f million routed events/s\n",
               med * 1e3 / ticks, (double)events / ticks, (double)events / med / 1e6);
        free(text);
    }
    registry_free(&reg);
    diag_free(&d);
    return 0;
}
