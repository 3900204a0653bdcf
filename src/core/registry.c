/* Node types and the registry. */
#include "registry.h"
#include "alloc.h"

#include <stdlib.h>
#include <string.h>

const char *access_name(Access a)
{
    switch (a) {
    case ACC_FIELD: return "field";
    case ACC_EXPOSED: return "exposedField";
    case ACC_EVENTIN: return "eventIn";
    default: return "eventOut";
    }
}

int node_type_field(const NodeType *t, const char *name)
{
    for (int k = 0; k < t->field_count; k++)
        if (strcmp(t->fields[k].name, name) == 0)
            return k;
    return -1;
}

int node_type_event(const NodeType *t, const char *name, bool want_in,
                    Access *as_access)
{
    int k = node_type_field(t, name);
    if (k >= 0) {
        *as_access = t->fields[k].access;
        return k;
    }
    size_t n = strlen(name);
    if (want_in && n > 4 && strncmp(name, "set_", 4) == 0) {
        k = node_type_field(t, name + 4);
        if (k >= 0 && t->fields[k].access == ACC_EXPOSED) {
            *as_access = ACC_EVENTIN;
            return k;
        }
    }
    if (!want_in && n > 8 && strcmp(name + n - 8, "_changed") == 0) {
        for (k = 0; k < t->field_count; k++) {
            const FieldDef *f = &t->fields[k];
            if (f->access == ACC_EXPOSED && strlen(f->name) == n - 8 &&
                strncmp(f->name, name, n - 8) == 0) {
                *as_access = ACC_EVENTOUT;
                return k;
            }
        }
    }
    return -1;
}

NodeType *node_type_new(const char *name, unsigned kinds)
{
    NodeType *t = calloc(1, sizeof *t);
    if (!t)
        return NULL;
    t->name = str_dup(name);
    if (!t->name) {
        free(t);
        return NULL;
    }
    t->kinds = kinds;
    t->standard = -1;
    for (int k = 0; k < WF_COUNT; k++)
        t->well_known[k] = -1;
    return t;
}

static const char *const well_known_names[WF_COUNT] = {
#define WELL_KNOWN_NAME(name) #name,
    WELL_KNOWN_FIELDS(WELL_KNOWN_NAME)
#undef WELL_KNOWN_NAME
};

int node_type_add_field(NodeType *t, const char *name, Access access,
                        ValueType type, unsigned allowed, Value *default_value)
{
    if (!GROW(t->fields, t->field_cap, (size_t)t->field_count + 1, 8))
        return -1;
    FieldDef *f = &t->fields[t->field_count];
    f->name = str_dup(name);
    if (!f->name)
        return -1;
    f->access = access;
    f->type = type;
    f->allowed_kinds = allowed;
    if (default_value) {
        f->default_value = *default_value;
        value_init(default_value, type);
    } else {
        value_init(&f->default_value, type);
    }
    for (int k = 0; k < WF_COUNT; k++)
        if (t->well_known[k] < 0 && strcmp(name, well_known_names[k]) == 0)
            t->well_known[k] = t->field_count;
    return t->field_count++;
}

void node_type_free(NodeType *t)
{
    if (!t)
        return;
    for (int k = 0; k < t->field_count; k++) {
        free(t->fields[k].name);
        value_free(&t->fields[k].default_value);
    }
    free(t->fields);
    free(t->name);
    free(t);
}

void registry_init(Registry *r) { memset(r, 0, sizeof *r); }

void registry_free(Registry *r)
{
    for (size_t k = 0; k < r->count; k++)
        node_type_free(r->types[k]);
    free(r->types);
    registry_init(r);
}

bool registry_add(Registry *r, NodeType *t)
{
    if (!GROW(r->types, r->cap, r->count + 1, 64))
        return false;
    r->types[r->count++] = t;
    return true;
}

const NodeType *registry_find(const Registry *r, const char *name)
{
    /* 54 types: a linear scan costs less than the parse of one node */
    for (size_t k = 0; k < r->count; k++)
        if (strcmp(r->types[k]->name, name) == 0)
            return r->types[k];
    return NULL;
}
