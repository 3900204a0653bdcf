/* Script nodes (6.40, 4.12, Annex C): what the commands see. The world's
 * Scripts share one engine (js_engine.h) with these limits; each Script
 * node runs as the Script behaviour (script_node.c). */
#ifndef VRML_SCRIPTING_H
#define VRML_SCRIPTING_H

#include "../core/loader.h"
#include "../events/world.h"

#include <stdio.h>

typedef struct {
    double timeout;        /* seconds a call may run (--script-timeout) */
    size_t memory;         /* bytes all Scripts may hold (--script-memory) */
    bool real_time;        /* Date and Math.random as in a browser (the
                              player); false: Date reads the world's clock,
                              Math.random seeded by the Script's place in
                              the file, so runs are byte-identical */
    double frame_rate;     /* Browser.getCurrentFrameRate(); 0: unknown */
    const Loader *loader;  /* .js files, createVrmlFromURL (NULL: local) */
    FILE *messages;        /* script errors, print() and alert() (stderr) */
} ScriptOptions;

#define SCRIPT_DEFAULT_TIMEOUT 1.0
#define SCRIPT_DEFAULT_MEMORY_MB 256

void script_options_default(ScriptOptions *o);
/* Gives w's Scripts these options (before its first tick: a Script that
 * has started keeps the seed and clock it had). False when out of memory. */
bool scripting_configure(World *w, const ScriptOptions *o);

/* `vrml check`: each Script's code is found and compiled (not run); what
 * fails is a warning at the Script's statement. */
void scripting_check(const Scene *s, const Loader *loader, DiagList *diags);

/* The memory the engine of w's Scripts holds (benchmarks); 0 when none. */
size_t scripting_memory(const World *w);

#endif
