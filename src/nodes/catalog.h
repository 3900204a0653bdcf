/* The 54 standard node types (spec 6), from catalog.def. */
#ifndef VRML_CATALOG_H
#define VRML_CATALOG_H

#include "../core/diag.h"
#include "../core/registry.h"

/* Adds every standard type to r, parsing the defaults. Returns false (with
 * a diagnostic) if a default does not parse or memory runs out. */
bool catalog_register(Registry *r, DiagList *diags);

/* NodeType.standard of the standard types: STANDARD_Transform, ... */
typedef enum {
#define NODE(name, kinds) STANDARD_##name,
#define FIELD(node, access, type, name, def, allowed)
#define END_NODE(name)
#include "catalog.def"
#undef NODE
#undef FIELD
#undef END_NODE
    STANDARD_COUNT
} StandardNode;

/* The index of each field of a standard type in Node.values, in the
 * spec box's order: values[F_TimeSensor_cycleInterval]. Valid for every
 * node whose type->standard is that type (a Script's own fields come
 * after its three). F_Name_COUNT_ is the type's field count. */
#define NODE(name, kinds) enum {
#define FIELD(node, access, type, name, def, allowed) F_##node##_##name,
#define END_NODE(name) F_##name##_COUNT_ };
#include "catalog.def"
#undef NODE
#undef FIELD
#undef END_NODE

#endif
