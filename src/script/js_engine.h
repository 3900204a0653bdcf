/* The ECMAScript engine behind Script nodes (Annex C), behind a small
 * interface of ours so that the engine can change in one file
 * (js_duktape.c, Duktape 2.7 today; DESIGN 12).
 *
 * A JsEngine is one heap: the memory cap and the timeout hold for all the
 * scripts in it (a world's). A JsScript is one Script node's global
 * environment: the Annex C objects (vrml_objects.js), Browser, print and
 * alert, its own fields and eventOuts as global variables, its code.
 * Values cross the boundary as VRML Values, copied both ways (C.6.2).
 *
 * Calls do not nest: a hook must not call into a script (the binding
 * defers what would: initialize() of a Script made by a call). */
#ifndef VRML_JS_ENGINE_H
#define VRML_JS_ENGINE_H

#include "../core/value.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef struct JsEngine JsEngine;
typedef struct JsScript JsScript;

typedef struct {
    double timeout;        /* seconds a call may run (> 0) */
    size_t memory;         /* bytes all scripts together may hold */
    /* Date's clock in ms since 1970 (simulated in trace and snap) */
    double (*now_ms)(void *user);
    void *user;
} JsLimits;

/* Table C.1, in its order; the binding gives them meaning. */
typedef enum {
    JS_GET_NAME, JS_GET_VERSION, JS_GET_CURRENT_SPEED, JS_GET_CURRENT_FRAME_RATE, JS_GET_WORLD_URL,
    JS_REPLACE_WORLD, JS_CREATE_VRML_FROM_STRING, JS_CREATE_VRML_FROM_URL, JS_ADD_ROUTE, JS_DELETE_ROUTE,
    JS_LOAD_URL, JS_SET_DESCRIPTION, JS_CREATE_NODE, JS_BROWSER_CALLS
} JsBrowserCall;

/* What a script reaches beyond itself, through the binding. user is the
 * one given to js_script_new. */
typedef struct {
    /* Field `name` of node n as 4.12.9.2 resolves it (writing: an eventIn
     * or exposedField, else an eventOut or exposedField); -1 when none.
     * *type gets its type. */
    int (*node_field)(void *user, Node *n, const char *name, bool writing, ValueType *type);
    /* Its current value (borrowed). */
    const Value *(*node_read)(void *user, Node *n, int field);
    /* An event to send to it when the call returns (v moved in). */
    void (*node_write)(void *user, Node *n, int field, Value *v);
    /* Node <-> the number a script holds for it; NULL for a node gone. */
    Node *(*node_of)(void *user, uint32_t handle);
    uint32_t (*handle_of)(void *user, const Node *n);
    /* The node as VRML text (malloc'd), for SFNode.toString. */
    char *(*node_text)(void *user, Node *n);
    /* A Browser function (args converted as Table C.1 types them, and
     * JS_CREATE_NODE: new SFNode(string) -> SFNode); *result set for the
     * calls that return one. False: throws Error(why). */
    bool (*browser)(void *user, JsBrowserCall call, Value *args, Value *result, char *why, size_t whyn);
    /* print() and alert(): the line to show. */
    void (*print)(void *user, const char *text);
} JsHooks;

typedef enum { JS_OK, JS_NO_FUNCTION, JS_FAILED } JsStatus;

typedef struct {
    char message[400];     /* "TypeError: ...", or the timeout or memory cap */
    int line;              /* in the script's source; 0 when unknown */
} JsError;

/* NULL when out of memory. */
JsEngine *js_engine_new(const JsLimits *limits);
/* Frees every script too. */
void js_engine_free(JsEngine *e);
void js_engine_set_limits(JsEngine *e, double timeout, size_t memory);
/* Compiles source without running it (`vrml check`). */
bool js_engine_check(JsEngine *e, const char *source, size_t size, const char *name, JsError *err);
/* Nodes that leave the world (gone, by handle, up to count): the engine
 * keeps nothing for them. */
void js_engine_forget_nodes(JsEngine *e, const bool *gone, size_t count);
/* Bytes the scripts hold now (for benchmarks). */
size_t js_engine_memory(const JsEngine *e);

/* A new global environment with the Annex C objects; NULL with *err
 * when that fails (out of memory, the cap). */
JsScript *js_script_new(JsEngine *e, const JsHooks *hooks, void *user, JsError *err);
void js_script_free(JsScript *s);
/* Math.random's seed (the same seed, the same numbers). */
void js_script_seed(JsScript *s, uint64_t seed);

/* A field or eventOut of the Script as the global variable `name`,
 * starting as v; the slot number returned (declaration order from 0),
 * -1 when out of memory. A slot is read at the end of each call where
 * it was assigned, or always when watch is set (an object the script
 * may change in place), for js_script_slot. */
int js_script_declare(JsScript *s, const char *name, ValueType type, const Value *v, bool watch);
/* Runs the script's code (its top level: function declarations...). */
bool js_script_compile(JsScript *s, const char *source, size_t size, const char *name, JsError *err);
bool js_script_has_function(JsScript *s, const char *name);
/* Calls function `name` with (value, timestamp), or with no arguments
 * when value is NULL. JS_NO_FUNCTION when there is none. */
JsStatus js_script_call(JsScript *s, const char *name, const Value *value, double timestamp, JsError *err);

/* A slot's value after the last call (or now), as its VRML type; false
 * when out of memory or it no longer converts. */
bool js_script_slot(JsScript *s, int slot, Value *out);
/* Whether the slot was assigned since the last js_script_clear_assigned. */
bool js_script_assigned(const JsScript *s, int slot);
void js_script_clear_assigned(JsScript *s);
/* Sets a slot (a copy of v), as if assigned but not marked. */
bool js_script_set_slot(JsScript *s, int slot, const Value *v);

#endif
