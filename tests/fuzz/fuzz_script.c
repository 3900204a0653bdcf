/* fuzz_script.c -- libFuzzer target for Script nodes (issue 9): the input
 * is ECMAScript, run as the code of a Script that has eventIns, eventOuts
 * and fields of many types, routed to a Transform, a TimeSensor and back
 * to itself, with directOutput and a node field to reach the Transform.
 * The world runs a few ticks and ends (shutdown()). Whatever the code
 * does (throw, loop, allocate, recurse, call Browser, make nodes) must
 * never crash, hang, leak or grow memory without bound; the calls have a
 * short timeout and a small memory cap so each input runs fast.
 *
 * Hermetic: loader_none refuses every URL; print goes to /dev/null. */
#define _POSIX_C_SOURCE 200809L

#include "../../src/core/parser.h"
#include "../../src/events/world.h"
#include "../../src/script/scripting.h"
#include "fuzz_registry.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char head[] =
    "#VRML V2.0 utf8\n"
    "DEF T Transform { children Shape { geometry Box { } } }\n"
    "DEF TS TimeSensor { loop TRUE cycleInterval 1 }\n"
    "DEF PI PositionInterpolator { key [ 0 1 ] keyValue [ 0 0 0, 1 1 1 ] }\n"
    "DEF S Script {\n"
    "  eventIn SFFloat set_fraction eventIn SFVec3f set_pos eventIn SFTime set_time\n"
    "  eventIn MFNode set_nodes eventIn SFBool set_on eventIn MFVec3f set_points\n"
    "  eventOut SFVec3f pos_changed eventOut SFRotation rot_changed eventOut MFVec3f points_changed\n"
    "  eventOut SFBool on_changed eventOut MFNode nodes_changed eventOut SFString text_changed\n"
    "  eventOut SFImage image_changed eventOut MFString strings_changed eventOut SFInt32 count_changed\n"
    "  field SFNode t USE T field MFFloat f [ 1 2 3 ] field SFImage img 2 1 3 0xFF0000 0x00FF00\n"
    "  field MFString s [ \"a\" \"b\" ] field SFColor c 1 0 0 field MFRotation r [ 0 1 0 1 ]\n"
    "  field SFTime when 0 field MFInt32 ints [ 1 -2 3 ] field MFColor colors [ ]\n"
    "  directOutput TRUE\n"
    "  url \"javascript:";
static const char tail[] =
    "\"\n}\n"
    "ROUTE TS.fraction_changed TO S.set_fraction\n"
    "ROUTE TS.fraction_changed TO PI.set_fraction\n"
    "ROUTE PI.value_changed TO S.set_pos\n"
    "ROUTE TS.time TO S.set_time\n"
    "ROUTE S.pos_changed TO T.set_translation\n"
    "ROUTE S.rot_changed TO T.set_rotation\n"
    "ROUTE S.on_changed TO TS.set_enabled\n"
    "ROUTE S.on_changed TO S.set_on\n"
    "ROUTE S.nodes_changed TO T.set_children\n"
    "ROUTE S.nodes_changed TO S.set_nodes\n"
    "ROUTE S.points_changed TO S.set_points\n";

static const ParseOptions hermetic = { .loader = &loader_none };

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* the code as a VRML string: " and \ escaped (5.9) */
    size_t cap = sizeof head + 2 * size + sizeof tail;
    char *text = malloc(cap);
    if (!text)
        return 0;
    size_t n = strlen(head);
    memcpy(text, head, n);
    for (size_t k = 0; k < size; k++) {
        if (data[k] == '"' || data[k] == '\\')
            text[n++] = '\\';
        text[n++] = (char)data[k];
    }
    memcpy(text + n, tail, sizeof tail - 1);
    n += sizeof tail - 1;
    DiagList d;
    diag_init(&d);
    Scene *s = vrml_parse_text(standard_registry(), "fuzz.wrl", text, n, &hermetic, &d);
    diag_free(&d);
    free(text);
    if (!s)
        return 0; /* the code held a NUL or broke the string */
    FILE *sink = fopen("/dev/null", "w");
    SimClock clock;
    sim_clock_init(&clock, 0);
    World *w = world_new(s, &clock.base);
    ScriptOptions opt;
    script_options_default(&opt);
    opt.timeout = 0.05;
    opt.memory = 32u << 20;
    opt.loader = &loader_none;
    opt.messages = sink ? sink : stderr;
    if (w && scripting_configure(w, &opt)) {
        static const double times[] = { 0, 0.25, 0.25, 0.5, 1, 3 };
        for (size_t k = 0; k < sizeof times / sizeof times[0]; k++) {
            sim_clock_set(&clock, times[k]);
            world_tick(w);
        }
        world_end(w);
    }
    world_free(w);
    scene_free(s);
    if (sink)
        fclose(sink);
    return 0;
}
