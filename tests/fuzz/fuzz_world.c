/* fuzz_world.c -- libFuzzer target for what runs after the parser: the
 * event model and the geometry builders (no GL).
 *
 * For each input that parses to a scene:
 *   1. the world starts and runs ticks at a few simulated times (forward,
 *      equal, a long jump), so TimeSensors fire and the cascade delivers
 *      through interpolators, grouping and bindable nodes and PROTO
 *      interfaces;
 *   2. every geometry node is meshed, before and after the ticks.
 * Bad values must never crash, hang, leak or grow memory without bound;
 * the harness has no expected output.
 *
 * Hermetic as fuzz_parser: loader_none refuses every URL. */
#define _POSIX_C_SOURCE 200809L

#include "../../src/core/parser.h"
#include "../../src/events/world.h"
#include "../../src/nodes/catalog.h"
#include "../../src/nodes/mesh.h"
#include "fuzz_registry.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

static void mesh_every_geometry(const Scene *s)
{
    for (size_t k = 0; k < s->node_count; k++) {
        const Node *n = s->nodes[k];
        if (!n || n->is_template || !(node_kinds(n) & NK_GEOMETRY))
            continue;
        Mesh m;
        if (mesh_build(n, &m, NULL, NULL))
            mesh_free(&m);
    }
}

static const ParseOptions hermetic = { .loader = &loader_none };

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    DiagList d;
    diag_init(&d);
    Scene *s = vrml_parse_text(standard_registry(), "fuzz.wrl", (const char *)data, size, &hermetic, &d);
    diag_free(&d);
    if (!s)
        return 0;
    mesh_every_geometry(s);
    SimClock clock;
    sim_clock_init(&clock, 0);
    World *w = world_new(s, &clock.base);
    if (w) {
        static const double times[] = { 0, 0.25, 0.25, 0.5, 1, 1.75, 3, 10, 1000 };
        for (size_t k = 0; k < sizeof times / sizeof times[0]; k++) {
            sim_clock_set(&clock, times[k]);
            world_tick(w);
        }
        mesh_every_geometry(s);
        world_free(w);
    }
    scene_free(s);
    return 0;
}
