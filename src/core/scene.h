/* The scene graph: nodes, routes, PROTO definitions and instances, the
 * statements of a file in their order (DESIGN 4).
 *
 * Ownership: the Scene owns every node, route, PROTO definition and node
 * type it creates, and frees them all at once; field values hold plain
 * pointers to nodes (a USE'd node is the same node, spec 4.6.2), so a node
 * may be shared and graphs may have cycles (a Script's field USE-ing the
 * Script itself). */
#ifndef VRML_SCENE_H
#define VRML_SCENE_H

#include "diag.h"
#include "registry.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef struct Route {
    Node *from; int from_field;
    Node *to; int to_field;
    int line, col;
} Route;

typedef enum { ST_NODE, ST_PROTO, ST_ROUTE } StatementKind;

typedef struct {
    StatementKind kind;
    union { Node *node; struct ProtoDef *proto; Route *route; } u;
} Statement;

typedef struct {
    Statement *items;
    size_t count, cap;
} StatementList;

/* "field IS interfaceField" inside a PROTO body (4.8.2); access is how
 * the inner name is used (set_x: an eventIn of exposedField x). */
typedef struct { int field, iface_field; Access access; } IsLink;

/* An IS connection of an expanded instance: the interface member iface
 * of the instance and the inner node's field. */
typedef struct { int iface; Node *node; int field; } InstanceLink;

typedef struct ProtoInstance {
    Node **roots;          /* copies of the body's nodes; roots[0] is the
                              node that stands for the instance (4.8.2) */
    size_t root_count;
    Route **routes;        /* copies of the body's routes (scene-owned) */
    size_t route_count;
    InstanceLink *links;
    size_t link_count;
} ProtoInstance;

struct Node {
    const NodeType *type;
    char *name;                 /* DEF name, owned; NULL if none */
    Value *values;              /* type->field_count values, owned */
    uint32_t id;                /* creation order in the scene, from 0 */
    uint32_t serial;            /* its scene's (Scene.serial) */
    int line, col;
    IsLink *is;                 /* only on nodes of PROTO bodies */
    int is_count;
    StatementList *inner;       /* PROTO/ROUTE statements written inside
                                   this node's body, for printing */
    ProtoInstance *instance;    /* PROTO instances once expanded */
    bool *defaulted;            /* PROTO instances: field k holds a copy
                                   of the node default, not file text */
    bool is_template;           /* part of a PROTO body or interface
                                   default: never runs, only copied */
    Node *owner;                /* the PROTO instance whose copy this
                                   node is part of; NULL at file level */
    uint32_t changes;           /* counts field changes by events, so
                                   the renderer knows what to rebuild */
    Value *inlined;             /* an Inline's children, its url's file's
                                   top-level nodes, once read (6.25);
                                   NULL before; owned (the nodes are the
                                   scene's) */
    bool inlined_bounds;        /* ... or, until then, the box of its
                                   bboxCenter and bboxSize (the player) */
    struct NodeMedia *media;    /* MovieTexture, AudioClip: what their
                                   behaviour loaded and where it plays
                                   (src/nodes/media.h); NULL when none;
                                   the behaviour's, not the node's */
};

typedef struct ProtoDef {
    NodeType *type;             /* the interface; owned by the scene */
    bool external;
    Value urls;                 /* EXTERNPROTO: MFString */
    StatementList body;         /* PROTO: nested PROTOs, nodes, routes */
    struct ProtoDef *impl;      /* EXTERNPROTO: the PROTO found, or NULL */
    int *impl_to_extern;        /* impl interface index -> ours, or -1 */
    int line, col;
} ProtoDef;

/* Bounds that keep bad input from exhausting the machine. */
#define SCENE_MAX_PROTO_DEPTH 64          /* nested instance expansion */
#ifndef SCENE_MAX_EXPANDED_NODES           /* the fuzz build sets less */
#define SCENE_MAX_EXPANDED_NODES 1000000  /* nodes made by expansion */
#endif
#define SCENE_MAX_COPY_DEPTH 1000         /* nodes within nodes while copying
                                             (each ~160 bytes of C stack) */

/* Nodes from another file (scene_absorb): ids from first_id on, up to
 * the next entry's, were read from url (NULL: made in the scene itself,
 * after such a file). */
typedef struct {
    uint32_t first_id;
    char *url;                  /* owned */
    const Node *inliner;        /* the Inline whose children it holds
                                   (6.25); NULL: none, or let go */
} SceneFile;

typedef struct Scene {
    const Registry *registry;
    uint32_t serial;            /* unique in the process, never reused */
    char *url;                  /* where it was read from; owned */
    SceneFile *files;           /* absorbed files, in id order */
    size_t file_count, file_cap;
    StatementList statements;   /* the file's top level, in order */
    Node **nodes; size_t node_count, node_cap;
    NodeType **types; size_t type_count, type_cap;
    ProtoDef **protos; size_t proto_count, proto_cap;
    Route **routes; size_t route_count, route_cap;
    struct Scene **externals; size_t external_count, external_cap;
    size_t expanded_nodes;
    int copy_depth;             /* recursion of PROTO copying, bounded */
} Scene;

Scene *scene_new(const Registry *registry, const char *url);
void scene_free(Scene *s);

/* A scene that grows and shrinks while it runs (issue: Inline, Script):
 * scene_absorb moves every node, route, type, PROTO and external scene of
 * `from` (a file or string parsed on its own) into `into`, renumbered
 * after into's (ids and serials), and frees `from`; its top-level nodes,
 * in order, go to *roots (MFNode). False when out of memory, or when from
 * was read with another registry: into is as it was, from freed. A World then adopts them (world_adopt). */
bool scene_absorb(Scene *into, Scene *from, Value *roots);
/* The file node n was read from: s->url, or an absorbed file's (for
 * diagnostics at n's line and for URLs relative to it, 4.5.3). A PROTO
 * instance's copies belong to the instance's file. */
const char *scene_node_url(const Scene *s, const Node *n);
/* The absorbed file n was read from (as scene_node_url), or NULL for the
 * scene's own. */
const SceneFile *scene_node_file(const Scene *s, const Node *n);
/* Frees the nodes marked in gone (by node id; PROTO definitions' nodes
 * are never freed), which nothing kept may point at any more (a replaced
 * Inline's, a Script's at shutdown), and the routes from or to them, with
 * the ROUTE statements and PROTO instances' lists that name them. Ids
 * are never reused: nodes[id] becomes NULL, so every loop over nodes
 * skips NULL. A World must let them go first (world_release). */
void scene_release(Scene *s, const bool *gone);
/* Frees the routes of a list that start or end at a node marked in gone
 * (indexed by node id) and closes the gap; the count kept.
 * route_list_keep only closes the gap (the routes belong elsewhere). */
size_t route_list_drop(Route **routes, size_t n, const bool *gone);
size_t route_list_keep(Route **routes, size_t n, const bool *gone);

/* A node of type t with the type's default values (shared node pointers
 * for node defaults). NULL when out of memory. */
Node *scene_new_node(Scene *s, const NodeType *t);
bool scene_adopt_type(Scene *s, NodeType *t);
ProtoDef *scene_new_proto(Scene *s, NodeType *interface, bool external);
Route *scene_new_route(Scene *s);
bool scene_adopt_external(Scene *s, Scene *ext);

bool statements_append(StatementList *l, StatementKind kind, void *item);
void statements_free(StatementList *l);

/* A key that names a node for as long as the process runs: its scene's
 * serial and its id. Caches keyed by it (the renderer's) never take a
 * node for another one that sits where a freed one was. */
static inline uint64_t node_key(const Node *n) { return (uint64_t)n->serial << 32 | n->id; }

/* A diagnostic about node n, at its statement: for a node copied into a
 * PROTO instance, the instance's statement (in the file that holds it). */
void scene_diag(DiagList *d, DiagSeverity sev, const char *file, const Node *n, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

/* The one way a field's value changes after parsing (events, behaviours):
 * the node takes a copy of v (or, for node_take_value, v itself, which is
 * left empty) in place of its old value, and its change count goes up so
 * that what is built from it (meshes, textures) is made again. False when
 * out of memory, the old value kept. */
bool node_set_value(Node *n, int field, const Value *v);
void node_take_value(Node *n, int field, Value *v);

/* The node's own non-PROTO type: for a PROTO instance, the type of its
 * first body node, followed through nested instances (4.8.2). NULL for an
 * instance of an EXTERNPROTO without a body. */
const NodeType *node_effective_type(const Node *n);
unsigned node_kinds(const Node *n);

#endif
