/* SHA-256's compression (FIPS 180-4, 6.2.2) in the x86 SHA extensions,
 * four to ten times the C rounds' speed where the CPU has them (issue
 * 15: a 640x480 frame's digest took 3.3 ms). sha256.c uses it when
 * sha256_x86_available() says so; the digests are the same. */
#ifndef VRML_SHA256_X86_H
#define VRML_SHA256_X86_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

bool sha256_x86_available(void);
/* Runs n 64-byte blocks from p through the chaining state h. */
void sha256_x86_blocks(uint32_t h[8], const unsigned char *p, size_t n, const uint32_t k[64]);

#endif
