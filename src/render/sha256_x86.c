/* SHA-256 blocks through the SHA extensions (sha256_x86.h). The state
 * lives in two registers as the instructions want it: (A, B, E, F) and
 * (C, D, G, H), highest lane first; each sha256rnds2 runs two rounds,
 * and sha256msg1/msg2 extend the message schedule four words at a time
 * (W[t] = s1(W[t-2]) + W[t-7] + s0(W[t-15]) + W[t-16], 6.2.2 step 1). */
#include "sha256_x86.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <cpuid.h>
#include <immintrin.h>

/* CPUID leaf 1 ECX bit 19: SSE4.1; leaf 7 EBX bit 29: SHA (clang 14's
 * __builtin_cpu_supports knows no "sha") */
bool sha256_x86_available(void)
{
    unsigned a, b, c, d;
    if (!__get_cpuid(1, &a, &b, &c, &d) || !(c & (1u << 19)))
        return false;
    return __get_cpuid_count(7, 0, &a, &b, &c, &d) && (b & (1u << 29));
}

__attribute__((target("sha,sse4.1"))) void sha256_x86_blocks(uint32_t h[8], const unsigned char *p, size_t n,
                                                            const uint32_t k[64])
{
    /* h[0..3] = A B C D and h[4..7] = E F G H, lowest lane first */
    __m128i abcd = _mm_shuffle_epi32(_mm_loadu_si128((const __m128i *)&h[0]), 0xB1); /* B A D C */
    __m128i efgh = _mm_shuffle_epi32(_mm_loadu_si128((const __m128i *)&h[4]), 0x1B); /* H G F E */
    __m128i abef = _mm_alignr_epi8(abcd, efgh, 8);                                  /* F E B A */
    __m128i cdgh = _mm_blend_epi16(efgh, abcd, 0xF0);                               /* H G D C */
    /* each 32-bit word big-endian */
    const __m128i swap = _mm_set_epi64x(0x0c0d0e0f08090a0bll, 0x0405060700010203ll);
    for (; n > 0; n--, p += 64) {
        __m128i abef0 = abef, cdgh0 = cdgh, w[4];
        for (int j = 0; j < 4; j++)
            w[j] = _mm_shuffle_epi8(_mm_loadu_si128((const __m128i *)(p + 16 * j)), swap);
        for (int t = 0; t < 16; t++) { /* rounds 4t .. 4t + 3 */
            __m128i x;
            if (t < 4) {
                x = w[t];
            } else { /* W[4t .. 4t+3] from the four words groups before */
                __m128i m = _mm_sha256msg1_epu32(w[t % 4], w[(t + 1) % 4]);
                m = _mm_add_epi32(m, _mm_alignr_epi8(w[(t + 3) % 4], w[(t + 2) % 4], 4));
                x = w[t % 4] = _mm_sha256msg2_epu32(m, w[(t + 3) % 4]);
            }
            __m128i wk = _mm_add_epi32(x, _mm_loadu_si128((const __m128i *)&k[4 * t]));
            /* two rounds make the new (A, B, E, F), in cdgh, the old being
             * the new (C, D, G, H); two more put each back in its place */
            cdgh = _mm_sha256rnds2_epu32(cdgh, abef, wk);
            abef = _mm_sha256rnds2_epu32(abef, cdgh, _mm_shuffle_epi32(wk, 0x0E));
        }
        abef = _mm_add_epi32(abef, abef0);
        cdgh = _mm_add_epi32(cdgh, cdgh0);
    }
    __m128i tmp = _mm_shuffle_epi32(abef, 0x1B);  /* A B E F */
    cdgh = _mm_shuffle_epi32(cdgh, 0xB1);         /* G H C D */
    _mm_storeu_si128((__m128i *)&h[0], _mm_blend_epi16(tmp, cdgh, 0xF0)); /* A B C D */
    _mm_storeu_si128((__m128i *)&h[4], _mm_alignr_epi8(cdgh, tmp, 8));   /* E F G H */
}
#else
bool sha256_x86_available(void) { return false; }

void sha256_x86_blocks(uint32_t h[8], const unsigned char *p, size_t n, const uint32_t k[64])
{
    (void)h;
    (void)p;
    (void)n;
    (void)k;
}
#endif
