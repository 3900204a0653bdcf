/* bench_pointer: a pointer move over a world of 10,000 shapes (issue 10:
 * the aim is under 1 ms).
 *
 *   bench_pointer [RUNS]     (default 5)
 *
 * The world: 10,000 Transform + Shape Box on a 100 x 100 grid facing the
 * viewer, with a TouchSensor at the top level. Two cases:
 *   still:  nothing is routed from it: a move is the pick and the
 *           sensor's events;
 *   routed: its hitPoint is routed to a Transform, so that the world
 *           changes with every move over a box, and the next move walks
 *           the scene again (the frame's queries are made again only
 *           where something changed).
 * Each run
 * moves the pointer to 1,000 points (one a tick, a tick being what the
 * move costs: the pick, the sensor's events, the tick's own work) after
 * a first move that builds the meshes and their hierarchies; a run's
 * figure is its median move; the figure printed is the median of the
 * runs' (CLOCK_MONOTONIC). */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, open_memstream */

#include "../src/core/parser.h"
#include "../src/events/world.h"
#include "../src/nodes/catalog.h"
#include "../src/nodes/interaction.h"
#include "bench_clock.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MOVES 1000

static char *grid_world(size_t *len, bool routed)
{
    char *buf;
    FILE *f = open_memstream(&buf, len);
    fputs("#VRML V2.0 utf8\nViewpoint { position 0 0 120 }\nDEF HIT Transform {}\nDEF TS TouchSensor {}\n", f);
    if (routed)
        fputs("ROUTE TS.hitPoint_changed TO HIT.set_translation\n", f);
    for (int k = 0; k < 10000; k++)
        fprintf(f, "Transform { translation %d %d 0 children Shape { geometry Box { size 0.8 0.8 0.8 } } }\n",
                k % 100 - 50, k / 100 - 50);
    fclose(f);
    return buf;
}

/* One run: the median move, in seconds; < 0 when the world fails. */
static double run(Registry *reg, const char *text, size_t len, bool report, DiagList *d)
{
    static double moves[MOVES];
    Scene *s = vrml_parse_memory(reg, "grid.wrl", text, len, d);
    SimClock clock;
    sim_clock_init(&clock, 0.0);
    World *w = s ? world_new(s, &clock.base) : NULL;
    if (!w || !interaction_attach(w, 640, 480))
        return -1.0;
    world_tick(w);
    Input in = { .kind = INPUT_POINTER, .v = { 320, 240 } };
    double t = 1.0;
    interaction_send(w, &in, t);
    sim_clock_set(&clock, t);
    world_tick(w); /* builds the meshes and their hierarchies */
    unsigned long long before = world_events_delivered(w);
    for (int k = 0; k < MOVES; k++) {
        in.v[0] = 20 + (k * 37) % 600;
        in.v[1] = 20 + (k * 53) % 440;
        t += 0.01;
        interaction_send(w, &in, t);
        sim_clock_set(&clock, t);
        double t0 = clock_seconds(CLOCK_MONOTONIC);
        world_tick(w);
        moves[k] = clock_seconds(CLOCK_MONOTONIC) - t0;
    }
    if (report)
        printf("events delivered by %d moves: %llu\n", MOVES, world_events_delivered(w) - before);
    world_free(w);
    scene_free(s);
    return median_of(moves, MOVES);
}

int main(int argc, char **argv)
{
    int runs = argc > 1 ? atoi(argv[1]) : 5;
    if (runs < 1)
        runs = 1;
    Registry reg;
    DiagList d;
    diag_init(&d);
    registry_init(&reg);
    if (!catalog_register(&reg, &d))
        return 1;
    double *per_run = malloc((size_t)runs * sizeof *per_run);
    for (int routed = 0; routed < 2 && per_run; routed++) {
        size_t len;
        char *text = grid_world(&len, routed);
        for (int r = 0; r < runs; r++)
            if ((per_run[r] = run(&reg, text, len, routed && r == 0, &d)) < 0.0)
                return 1;
        printf("pointer move over 10,000 shapes, %s: %.3f ms (median of %d runs)\n", routed ? "routed" : "still",
               median_of(per_run, runs) * 1e3, runs);
        free(text);
    }
    free(per_run);
    registry_free(&reg);
    diag_free(&d);
    return 0;
}
