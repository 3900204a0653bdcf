/* UTF-8 (RFC 3629; spec 4.4.1: VRML files are UTF-8, 6.47.2). */
#ifndef VRML_UTF8_H
#define VRML_UTF8_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* The code point at s[*pos] (of n bytes); *pos moves past it. A byte that
 * does not start a well-formed sequence (overlong, a surrogate, above
 * U+10FFFF, cut short) gives false, *cp U+FFFD and moves one byte. */
bool utf8_next(const char *s, size_t n, size_t *pos, uint32_t *cp);

#endif
