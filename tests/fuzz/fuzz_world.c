/* fuzz_world.c -- libFuzzer target for what runs after the parser: the
 * event model and the geometry builders (no GL).
 *
 * For each input that parses to a scene:
 *   1. the world starts and runs ticks at a few simulated times (forward,
 *      equal, a long jump), so TimeSensors fire and the cascade delivers
 *      through interpolators, grouping and bindable nodes and PROTO
 *      interfaces;
 *   2. the user's input arrives on the way (issue 10): the pointer over a
 *      grid of the image, pressed, dragged and released, a key, a view
 *      jump and a move, so picking, the pointing-device and environment
 *      sensors, Collision and navigation run on whatever the world is;
 *   3. every geometry node is meshed, before and after the ticks.
 * Bad values must never crash, hang, leak or grow memory without bound;
 * the harness has no expected output.
 *
 * Hermetic as fuzz_parser: loader_none refuses every URL. */
#define _POSIX_C_SOURCE 200809L

#include "../../src/core/parser.h"
#include "../../src/events/world.h"
#include "../../src/nodes/catalog.h"
#include "../../src/nodes/interaction.h"
#include "../../src/nodes/fonts.h"
#include "../../src/nodes/mesh.h"
#include "fuzz_registry.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

/* One Fonts for the run, as a renderer keeps one: fontconfig starts once
 * and glyphs made are reused (reachable to the end, not a leak). */
static Fonts *run_fonts(void)
{
    static Fonts *fonts;
    if (!fonts)
        fonts = fonts_new();
    return fonts;
}

static void mesh_every_geometry(const Scene *s)
{
    for (size_t k = 0; k < s->node_count; k++) {
        const Node *n = s->nodes[k];
        if (!n || n->is_template || !(node_kinds(n) & NK_GEOMETRY))
            continue;
        Mesh m;
        if (mesh_build(n, run_fonts(), &m, NULL, NULL))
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
    if (w && interaction_attach(w, 64, 48)) {
        static const Input inputs[] = {
            { INPUT_POINTER, { 32, 24 }, "" }, { INPUT_PRESS, { 0 }, "" },    { INPUT_POINTER, { 40, 20 }, "" },
            { INPUT_RELEASE, { 0 }, "" },      { INPUT_POINTER, { 5, 40 }, "" }, { INPUT_PRESS, { 0 }, "" },
            { INPUT_POINTER, { 60, 5 }, "" },  { INPUT_KEY, { 0 }, "Up" },    { INPUT_RELEASE, { 0 }, "" },
            { INPUT_KEY, { 0 }, "PageDown" },  { INPUT_VIEW, { 0, 1.6, 5, 0, 1, 0, 0.5 }, "" },
            { INPUT_MOVE, { 0, 1.6, -20 }, "" }, { INPUT_KEY, { 0 }, "Left" }, { INPUT_KEY, { 0 }, "Home" },
        };
        for (size_t k = 0; k < sizeof inputs / sizeof inputs[0]; k++)
            interaction_send(w, &inputs[k], 0.25 + 0.25 * (double)(k / 2));
    }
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
