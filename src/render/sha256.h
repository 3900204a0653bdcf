/* SHA-256 (FIPS 180-4, section 6.2), our own implementation in C11.
 *
 * Used for the pixel digests that snapshot logs record (DESIGN 8): the
 * digest is of the raw pixel bytes, never of the PNG file. Streaming:
 * sha256_init, any number of sha256_update calls (any split of the input
 * gives the same digest), then sha256_final. A finished Sha256 must be
 * re-initialised before reuse. */
#ifndef VRML_SHA256_H
#define VRML_SHA256_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef struct {
    uint32_t h[8];          /* chaining state H0..H7 */
    bool portable;          /* the C rounds only, never the CPU's SHA
                               instructions (sha256_x86.h): for tests */
    uint64_t nbytes;        /* total message length so far, in bytes */
    unsigned char buf[64];  /* the current, partly filled block */
    size_t nbuf;            /* bytes used in buf (0..63) */
} Sha256;

void sha256_init(Sha256 *s);
/* The same, computed by the C rounds alone (the digests are equal). */
void sha256_init_portable(Sha256 *s);
void sha256_update(Sha256 *s, const void *data, size_t n);
void sha256_final(Sha256 *s, unsigned char out[32]);

/* One-shot digest as lowercase hex, NUL-terminated (64 digits + NUL). */
void sha256_hex(const void *data, size_t n, char out[65]);

#endif
