/* FNV-1a over strings: names that stand for text (cache file names,
 * data: resources) and signatures of it (a panorama face's URLs). Not
 * for anything an attacker must not collide: what it names is checked
 * against the text itself where that matters. Its own file, so that the
 * network library (src/net) builds it in too. */
#ifndef VRML_STRING_HASH_H
#define VRML_STRING_HASH_H

#include <stdint.h>

#define STRING_HASH_START 0xcbf29ce484222325u

/* h (STRING_HASH_START, or a previous result, to hash several strings in
 * turn) taken on over s and its terminating NUL. */
uint64_t string_hash(uint64_t h, const char *s);

#endif
