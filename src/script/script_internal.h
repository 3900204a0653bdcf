/* The Script binding's insides, shared by scripting.c (the host: one per
 * world), script_node.c (the behaviour of each Script node) and
 * script_browser.c (what scripts reach: other nodes, Browser). */
#ifndef VRML_SCRIPT_INTERNAL_H
#define VRML_SCRIPT_INTERNAL_H

#include "js_engine.h"
#include "scripting.h"

#include "../core/name_map.h"

typedef struct ScriptHost ScriptHost;

/* Scripts made by Scripts that start in one timestamp (a Script whose
 * initialize() makes itself again stops there). */
#define SCRIPT_MAX_MADE 10000
#define SCRIPT_MAX_MADE_TEXT "10000"

/* An event a call sent to another node (directOutput), sent when it
 * returns. */
typedef struct {
    Node *to;
    int field;
    Value value;
} DirectWrite;

typedef struct {
    ScriptHost *host;
    Node *node;
    JsScript *js;              /* NULL: the Script does nothing */
    int *slot;                 /* by field index: its global's slot, or -1 */
    DirectWrite *writes;       /* of the call running */
    size_t nwrites, writes_cap;
    uint32_t ep_cascade;       /* the cascade it was listed in for
                                  eventsProcessed (0: none yet) */
    unsigned ordinal;          /* creation order, from 1 (the seed) */
    bool has_events_processed, has_shutdown;
    bool started;              /* initialize() ran (or was not there) */
    bool shut_down;
    bool warned_direct;        /* directOutput FALSE obeyed, said once */
    char *base_url;            /* the file it is in (4.5.3) */
} ScriptNode;

struct ScriptHost {
    World *world;
    ScriptOptions opt;
    JsEngine *engine;          /* made with the first Script */
    JsHooks hooks;
    ScriptNode **scripts;      /* in creation order */
    size_t count, cap;
    ScriptNode **listed;       /* eventsProcessed due in this cascade */
    size_t nlisted, listed_cap;
    ScriptNode **waiting;      /* made during a call: they start after it */
    size_t nwaiting, waiting_cap;
    ScriptNode *calling;       /* whose call runs now */
    bool starting;             /* script_start_waiting runs */
    double made_at;            /* the timestamp of ... */
    unsigned made_now;         /* ... the Scripts started in it so far */
    unsigned created;          /* Scripts made so far */
    bool started;              /* the world's first tick began */
    NameMap reported;          /* error messages said already */
    char *description;         /* Browser.setDescription */
    char *world_url;           /* the world loadURL loaded, if it did */
};

/* The host of w's Scripts, made on first use (NULL when out of memory). */
ScriptHost *script_host(World *w);
/* Makes the engine if there is none yet; NULL when it cannot. */
JsEngine *script_engine(ScriptHost *h);
/* An error of Script sn, on the messages stream once per distinct text:
 * FILE:LINE:COL: error: Script NAME: FUNCTION: MESSAGE (script line N). */
void script_error(ScriptHost *h, ScriptNode *sn, const char *function, const char *message, int line);
/* A warning about Script sn, said once per distinct text. */
void script_warning(ScriptHost *h, ScriptNode *sn, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* script_node.c: the url field's entries (C.3): inline code (NULL when
 * it is not), a Java URL, a loaded file's bytes (malloc'd, NUL ended). */
const char *script_inline_code(const char *url);
bool script_is_java(const char *url);
bool script_other_language(const char *url);
char *script_read_resource(const Resource *r, size_t *size, char *why, size_t whyn);
/* The first entry of urls (a Script's url field, in the file base) that
 * gives code (4.5.2, C.3): *code malloc'd, NUL ended. Java and other
 * languages' URLs are skipped, files that do not read are passed over,
 * each with a warning through warn; false when none gives code. */
typedef void (*ScriptWarn)(void *user, const char *message);
bool script_find_code(const Value *urls, const char *base, const Loader *loader, ScriptWarn warn, void *user,
                      char **code, size_t *size);
/* Finds and compiles sn's code (a failure is reported,
 * and sn does nothing). */
void script_load(ScriptNode *sn);
/* Runs function `name` of sn (value NULL: no arguments)
 * and sends what it assigned (see the behaviour's comment). */
void script_run(ScriptNode *sn, const char *name, const Value *value);
/* Compiles and starts the Scripts made during a call, once it is over. */
void script_start_waiting(ScriptHost *h);

/* script_browser.c: the hooks of js_engine.h. */
extern const JsHooks script_hooks;
/* Parses VRML text (a string or a loaded file) into nodes that join the
 * world; their roots go to *roots (MFNode). False with why. */
bool script_create_vrml(ScriptNode *sn, const char *name, const char *text, size_t size, Value *roots,
                        char *why, size_t whyn);

#endif
