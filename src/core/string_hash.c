/* FNV-1a. See string_hash.h. */
#include "string_hash.h"

uint64_t string_hash(uint64_t h, const char *s)
{
    for (const unsigned char *p = (const unsigned char *)s;; p++) {
        h = (h ^ *p) * 0x100000001b3u;
        if (!*p)
            return h;
    }
}
