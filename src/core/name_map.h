/* A string -> pointer map for DEF names and PROTO names (lookups only:
 * nothing iterates it, so its order never reaches output). */
#ifndef VRML_NAME_MAP_H
#define VRML_NAME_MAP_H

#include <stdbool.h>
#include <stddef.h>

typedef struct {
    char **keys;   /* owned copies */
    void **values;
    size_t cap, count;
} NameMap;

void name_map_init(NameMap *m);
void name_map_free(NameMap *m);
/* Inserts or replaces (a later DEF of a name hides the earlier one,
 * spec 4.6.2). Returns false when out of memory; replacing never fails. */
bool name_map_put(NameMap *m, const char *key, void *value);
void *name_map_get(const NameMap *m, const char *key);

#endif
