/* SHA-256 against the FIPS 180-2/180-4 example vectors (NIST CSRC
 * "Example Algorithms": SHA256.pdf and the one-million-'a' vector), plus
 * digests at the padding boundaries and streaming-split invariance. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/render/sha256.h"
#include "../src/render/sha256_x86.h"

static void to_hex(const unsigned char d[32], char out[65]) {
    static const char digits[] = "0123456789abcdef";
    for (int i = 0; i < 32; i++) {
        out[2 * i] = digits[d[i] >> 4];
        out[2 * i + 1] = digits[d[i] & 15];
    }
    out[64] = '\0';
}

static void check_hex(const char *msg, size_t n, const char *want) {
    char got[65];
    sha256_hex(msg, n, got);
    assert_string_equal(got, want);
}

static void test_abc(void **state) {
    (void)state;
    check_hex("abc", 3, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

static void test_empty(void **state) {
    (void)state;
    check_hex("", 0, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    /* A NULL pointer with zero length is a valid empty message. */
    check_hex(NULL, 0, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

static const char MSG448[] = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
static const char WANT448[] = "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1";

static void test_448_bit(void **state) {
    (void)state;
    assert_int_equal(strlen(MSG448), 56); /* 448 bits: padding spills into a second block */
    check_hex(MSG448, strlen(MSG448), WANT448);
}

static void test_896_bit(void **state) {
    (void)state;
    const char *m = "abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmn"
                    "hijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu";
    assert_int_equal(strlen(m), 112);
    check_hex(m, strlen(m), "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
}

static const char WANT_MILLION_A[] = "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0";

static void test_million_a(void **state) {
    (void)state;
    size_t n = 1000000;
    char *m = malloc(n);
    assert_non_null(m);
    memset(m, 'a', n);
    check_hex(m, n, WANT_MILLION_A);
    free(m);

    /* The same message streamed in odd-sized pieces. */
    Sha256 s;
    unsigned char d[32];
    char hex[65];
    char chunk[997];
    memset(chunk, 'a', sizeof chunk);
    sha256_init(&s);
    size_t left = n;
    while (left > 0) {
        size_t k = left < sizeof chunk ? left : sizeof chunk;
        sha256_update(&s, chunk, k);
        left -= k;
    }
    sha256_final(&s, d);
    to_hex(d, hex);
    assert_string_equal(hex, WANT_MILLION_A);
}

/* Lengths around the 55/56/64-byte padding boundaries; the expected
 * digests were computed with an independent implementation (coreutils
 * sha256sum / Python hashlib) over bytes (i*7+3) mod 256. */
static void test_padding_boundaries(void **state) {
    (void)state;
    static const struct { size_t n; const char *want; } cases[] = {
        {55, "e7313d333c272e639f790978283f9eb392e843d0f29b7016828bb1daa4aac70b"},
        {56, "4324d65f3c103567f5589c710bc08f8523f929a9272e3af36fc968e52abc6c27"},
        {57, "35df609437dcfea3279283ab79fd554e2bf78f8f7ae2de532d8ee300b09e8f73"},
        {63, "81c80242132f230c3bd41b3e63bbcff16107339549214a99614ff26664625055"},
        {64, "39e3d7b6b5d075d37d053ad89b24b41bef4f3c29760c84447cab3f3be1882241"},
        {65, "aacca6ff74fdbb296d165a45cecfa04e5127bc008770fbbdd48006f2d2fae95e"},
        {119, "9ce7368e4daf32341631b492e80359dc9f594b48453cd0dd5bf0b19279cc177e"},
        {120, "7836b787757e95e58b3ca5aec90b1b004e8deba1e50e9675af9cabf1a13a04b5"},
        {128, "d2742f1f4ac6bb7ca2b239ee18402ba8b3f9f8e652d2a72973c2b9ba11c08cf6"},
    };
    unsigned char buf[128];
    for (size_t i = 0; i < sizeof buf; i++)
        buf[i] = (unsigned char)((i * 7 + 3) & 255);
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++)
        check_hex((const char *)buf, cases[c].n, cases[c].want);
}

/* Splitting the input into two updates at every byte offset, or feeding
 * it one byte at a time, gives the one-update digest. */
static void check_splits(const unsigned char *m, size_t n) {
    unsigned char one[32], got[32];
    Sha256 s;
    sha256_init(&s);
    sha256_update(&s, m, n);
    sha256_final(&s, one);

    for (size_t k = 0; k <= n; k++) {
        sha256_init(&s);
        sha256_update(&s, m, k);
        sha256_update(&s, m + k, n - k);
        sha256_final(&s, got);
        if (memcmp(one, got, 32) != 0)
            fail_msg("split at %zu of %zu differs", k, n);
    }
    /* Three pieces: every (i, j) pair. */
    for (size_t i = 0; i <= n; i++) {
        for (size_t j = i; j <= n; j++) {
            sha256_init(&s);
            sha256_update(&s, m, i);
            sha256_update(&s, m + i, j - i);
            sha256_update(&s, m + j, n - j);
            sha256_final(&s, got);
            if (memcmp(one, got, 32) != 0)
                fail_msg("split at %zu,%zu of %zu differs", i, j, n);
        }
    }
    sha256_init(&s);
    for (size_t k = 0; k < n; k++)
        sha256_update(&s, m + k, 1);
    sha256_final(&s, got);
    assert_memory_equal(one, got, 32);
}

static void test_split_every_offset(void **state) {
    (void)state;
    /* The 448-bit vector, against its published digest. */
    unsigned char d[32];
    char hex[65];
    Sha256 s;
    size_t n = strlen(MSG448);
    for (size_t k = 0; k <= n; k++) {
        sha256_init(&s);
        sha256_update(&s, MSG448, k);
        sha256_update(&s, MSG448 + k, n - k);
        sha256_final(&s, d);
        to_hex(d, hex);
        assert_string_equal(hex, WANT448);
    }
    check_splits((const unsigned char *)MSG448, n);

    /* A longer message covering several blocks. */
    unsigned char big[300];
    for (size_t i = 0; i < sizeof big; i++)
        big[i] = (unsigned char)((i * 31 + 17) ^ (i >> 3));
    check_splits(big, sizeof big);
}

static void test_reinit_after_final(void **state) {
    (void)state;
    Sha256 s;
    unsigned char d[32];
    char hex[65];
    sha256_init(&s);
    sha256_update(&s, "junk", 4);
    sha256_final(&s, d);
    sha256_init(&s);
    sha256_update(&s, "ab", 2);
    sha256_update(&s, "c", 1);
    sha256_final(&s, d);
    to_hex(d, hex);
    assert_string_equal(hex, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

/* The CPU's SHA instructions (used where it has them) and the C rounds
 * give the same digests: on the one-million-'a' vector, and on generated
 * messages of every length to 2 KB and of 1 MB. */
static void digest(bool portable, const unsigned char *m, size_t n, unsigned char d[32]) {
    Sha256 s;
    if (portable)
        sha256_init_portable(&s);
    else
        sha256_init(&s);
    sha256_update(&s, m, n);
    sha256_final(&s, d);
}

static void test_instructions_and_c_agree(void **state) {
    (void)state;
    print_message("the CPU's SHA instructions are %s\n", sha256_x86_available() ? "used" : "not there");
    size_t big = 1u << 20;
    unsigned char *m = malloc(big);
    assert_non_null(m);
    memset(m, 'a', 1000000);
    unsigned char d[32], e[32];
    char hex[65];
    digest(true, m, 1000000, d);
    to_hex(d, hex);
    assert_string_equal(hex, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    uint32_t x = 2463534242u;
    for (size_t k = 0; k < big; k++) {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        m[k] = (unsigned char)x;
    }
    for (size_t n = 0; n <= 2048; n++) {
        digest(true, m, n, d);
        digest(false, m, n, e);
        assert_memory_equal(d, e, 32);
    }
    digest(true, m, big, d);
    digest(false, m, big, e);
    assert_memory_equal(d, e, 32);
    free(m);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_abc),
        cmocka_unit_test(test_empty),
        cmocka_unit_test(test_448_bit),
        cmocka_unit_test(test_896_bit),
        cmocka_unit_test(test_million_a),
        cmocka_unit_test(test_padding_boundaries),
        cmocka_unit_test(test_split_every_offset),
        cmocka_unit_test(test_reinit_after_final),
        cmocka_unit_test(test_instructions_and_c_agree),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
