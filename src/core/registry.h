/* Node types and the registry the parser looks them up in (DESIGN 2, 4).
 *
 * core defines what a node type is; src/nodes fills a registry with the 54
 * standard types; each PROTO, EXTERNPROTO and Script node makes a type of
 * its own, owned by the Scene that declared it. */
#ifndef VRML_REGISTRY_H
#define VRML_REGISTRY_H

#include "node_kind.h"
#include "value.h"

#include <stdbool.h>
#include <stddef.h>

/* Spec 4.7 / 5: the four kinds of interface member. */
typedef enum { ACC_FIELD, ACC_EXPOSED, ACC_EVENTIN, ACC_EVENTOUT } Access;

typedef struct {
    char *name;             /* owned */
    Access access;
    ValueType type;
    unsigned allowed_kinds; /* NK_ mask for SFNode/MFNode, else 0 */
    Value default_value;    /* owned; the empty value for events */
} FieldDef;

struct ProtoDef;
struct NodeBehaviour; /* filled in by later layers (events, nodes) */

/* Fields the scene walk and the renderer read for every node every frame:
 * found by index (NodeType.well_known) rather than by comparing names. */
#define WELL_KNOWN_FIELDS(X)                                                                          \
    X(children) X(translation) X(rotation) X(scale) X(scaleOrientation) X(center) X(geometry)         \
    X(appearance) X(material) X(texture) X(textureTransform) X(diffuseColor) X(specularColor)         \
    X(emissiveColor) X(ambientIntensity) X(shininess) X(transparency) X(coord) X(normal) X(color)     \
    X(texCoord) X(choice) X(whichChoice) X(level) X(enabled)
typedef enum {
#define WELL_KNOWN_ENUM(name) WF_##name,
    WELL_KNOWN_FIELDS(WELL_KNOWN_ENUM)
#undef WELL_KNOWN_ENUM
    WF_COUNT
} WellKnownField;

typedef struct NodeType {
    char *name;                   /* owned */
    unsigned kinds;               /* NK_ mask: where it may stand */
    FieldDef *fields;             /* owned */
    int field_count;
    size_t field_cap;
    int standard_fields;          /* Script: fields before user ones */
    struct ProtoDef *proto;       /* PROTO/EXTERNPROTO types; not owned */
    const struct NodeBehaviour *behaviour;
    bool is_script;
    int standard;                 /* StandardNode (catalog.h); -1 for others */
    int well_known[WF_COUNT];     /* field index, -1 when the type has none */
} NodeType;

/* Field lookup by its exact name. Returns -1 when absent. */
int node_type_field(const NodeType *t, const char *name);
/* Name as an event end (4.7): "set_x" is exposedField x as an eventIn,
 * "x_changed" is x as an eventOut. Sets *as_access to the access the name
 * is used with. Returns -1 when absent. */
int node_type_event(const NodeType *t, const char *name, bool want_in,
                    Access *as_access);

NodeType *node_type_new(const char *name, unsigned kinds);
/* Appends a field; default_value is moved in (may be NULL: empty value).
 * Returns the index, -1 when out of memory. */
int node_type_add_field(NodeType *t, const char *name, Access access,
                        ValueType type, unsigned allowed, Value *default_value);
void node_type_free(NodeType *t);

const char *access_name(Access a);

/* A name -> type table for the standard types. */
typedef struct {
    NodeType **types; /* owned, in registration order */
    size_t count, cap;
} Registry;

void registry_init(Registry *r);
void registry_free(Registry *r);
/* Takes ownership of t. Returns false when out of memory. */
bool registry_add(Registry *r, NodeType *t);
const NodeType *registry_find(const Registry *r, const char *name);

#endif
