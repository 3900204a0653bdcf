/* Growing arrays and string copies (alloc.h). */
#include "alloc.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

bool grow_to(void *items, size_t *cap, size_t need, size_t elem, size_t first)
{
    if (need <= *cap)
        return true;
    size_t c = *cap ? *cap : (first ? first : 1);
    while (c < need) {
        if (c > SIZE_MAX / 2)
            return false;
        c *= 2;
    }
    if (elem && c > SIZE_MAX / elem)
        return false;
    void *old; /* items points at a T *: read and write it as bytes */
    memcpy(&old, items, sizeof old);
    void *p = realloc(old, c * elem);
    if (!p)
        return false;
    memcpy(items, &p, sizeof p);
    *cap = c;
    return true;
}

char *str_dup(const char *s)
{
    if (!s)
        return NULL;
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}
