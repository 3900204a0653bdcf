/* The public API's objects (include/vrml/vrml.h), shared by its two
 * files: vrml_world.c and vrml_view.c. */
#ifndef VRML_LIB_INTERNAL_H
#define VRML_LIB_INTERNAL_H

#include "../../include/vrml/vrml.h"

#include "../core/url_loader.h"
#include "../events/clock.h"
#include "../events/world.h"
#include "../script/scripting.h"

#include <stdbool.h>
#include <stdio.h>

/* Until a view renders it: the size the pointer sensors assume. */
#define VRML_VIEW_DEFAULT_WIDTH 640
#define VRML_VIEW_DEFAULT_HEIGHT 480

struct vrml_world {
    Registry reg;
    UrlLoader loader;
    bool have_loader;
    Scene *scene;
    SimClock clock;
    World *w;
    double last;             /* the last tick's time; -1 before one */
    FILE *trace;             /* the trace, into trace_text */
    char *trace_text;
    size_t trace_size;
    FILE *messages;          /* what Scripts print, into messages_text */
    char *messages_text;
    size_t messages_size;
    int width, height;       /* the viewer's (vrml_world_set_size) */
    void (*on_event)(void *user, const char *line);
    void *user;
    DiagList warnings;
};

#endif
