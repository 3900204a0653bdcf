/* Builds the standard node types from the declarative table. */
#include "catalog.h"

#include "../core/parser.h"
#include "node_traits.h"

#include <stddef.h>

typedef struct {
    Access access;
    ValueType type;
    const char *name;
    const char *default_text;
    unsigned allowed;
} CatalogField;

typedef struct {
    const char *name;
    unsigned kinds;
    size_t first, count; /* range in catalog_fields */
} CatalogNode;

#define ACC_eventIn ACC_EVENTIN
#define ACC_eventOut ACC_EVENTOUT
#define ACC_exposedField ACC_EXPOSED
#define ACC_field ACC_FIELD

static const CatalogField catalog_fields[] = {
#define NODE(name, kinds)
#define FIELD(node, access, type, name, def, allowed) { ACC_##access, VT_##type, #name, def, allowed },
#define END_NODE(name)
#include "catalog.def"
#undef NODE
#undef FIELD
#undef END_NODE
};

/* Field counts per node, by expanding the table a second time. */
enum {
#define NODE(name, kinds) COUNT_##name = 0
#define FIELD(node, access, type, name, def, allowed) + 1
#define END_NODE(name) ,
#include "catalog.def"
#undef NODE
#undef FIELD
#undef END_NODE
};

static const struct { const char *name; unsigned kinds; size_t count; } catalog_nodes[] = {
#define NODE(name, kinds) { #name, kinds, COUNT_##name },
#define FIELD(node, access, type, name, def, allowed)
#define END_NODE(name)
#include "catalog.def"
#undef NODE
#undef FIELD
#undef END_NODE
};

bool catalog_register(Registry *r, DiagList *diags)
{
    size_t next = 0;
    for (size_t k = 0; k < sizeof catalog_nodes / sizeof catalog_nodes[0]; k++) {
        NodeType *t = node_type_new(catalog_nodes[k].name, catalog_nodes[k].kinds);
        if (!t)
            return false;
        t->standard = (int)k;
        t->behaviour = node_traits(t->standard)->behaviour;
        for (size_t j = 0; j < catalog_nodes[k].count; j++) {
            const CatalogField *f = &catalog_fields[next++];
            Value v;
            value_init(&v, f->type);
            if (f->default_text && !vrml_parse_value_text(f->default_text, f->type, &v, diags)) {
                diag_add(diags, DIAG_ERROR, "catalog.def", 0, 0, "bad default for %s.%s: %s",
                         t->name, f->name, f->default_text);
                node_type_free(t);
                return false;
            }
            if (node_type_add_field(t, f->name, f->access, f->type, f->allowed, &v) < 0) {
                value_free(&v);
                node_type_free(t);
                return false;
            }
        }
        if (!registry_add(r, t)) {
            node_type_free(t);
            return false;
        }
    }
    return true;
}
