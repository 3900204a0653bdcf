/* Open addressing with linear probing; FNV-1a hashes (string_hash.h). */
#include "name_map.h"
#include "string_hash.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

void name_map_init(NameMap *m) { memset(m, 0, sizeof *m); }

void name_map_free(NameMap *m)
{
    for (size_t k = 0; k < m->cap; k++)
        free(m->keys[k]);
    free(m->keys);
    free(m->values);
    name_map_init(m);
}

static uint64_t hash(const char *s) { return string_hash(STRING_HASH_START, s); }

static size_t slot(const NameMap *m, const char *key)
{
    size_t k = (size_t)hash(key) & (m->cap - 1);
    while (m->keys[k] && strcmp(m->keys[k], key) != 0)
        k = (k + 1) & (m->cap - 1);
    return k;
}

static bool grow(NameMap *m)
{
    size_t cap = m->cap ? m->cap * 2 : 16;
    NameMap g = { calloc(cap, sizeof(char *)), calloc(cap, sizeof(void *)), cap, m->count };
    if (!g.keys || !g.values) {
        free(g.keys);
        free(g.values);
        return false;
    }
    for (size_t k = 0; k < m->cap; k++) {
        if (!m->keys[k])
            continue;
        size_t j = slot(&g, m->keys[k]);
        g.keys[j] = m->keys[k];
        g.values[j] = m->values[k];
    }
    free(m->keys);
    free(m->values);
    *m = g;
    return true;
}

bool name_map_put(NameMap *m, const char *key, void *value)
{
    size_t k = m->cap ? slot(m, key) : 0;
    if (m->cap && m->keys[k]) { /* a key there: replaced in place */
        m->values[k] = value;
        return true;
    }
    if ((m->count + 1) * 2 > m->cap) {
        if (!grow(m))
            return false;
        k = slot(m, key);
    }
    if (!m->keys[k]) {
        size_t n = strlen(key) + 1;
        m->keys[k] = malloc(n);
        if (!m->keys[k])
            return false;
        memcpy(m->keys[k], key, n);
        m->count++;
    }
    m->values[k] = value;
    return true;
}

void *name_map_get(const NameMap *m, const char *key)
{
    if (!m->cap)
        return NULL;
    size_t k = slot(m, key);
    return m->keys[k] ? m->values[k] : NULL;
}
