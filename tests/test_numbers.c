/* The number scanner against the C library (glibc's strtof/strtod round
 * correctly, so they are an independent reference), on hand-picked hard
 * cases and on a million generated decimal strings. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "../src/core/number_scan.h"

#include <float.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void expect_float(const char *s)
{
    float got = 0.0f;
    NumStatus st;
    size_t n = scan_float(s, strlen(s), &got, &st);
    float want = strtof(s, NULL);
    if (n != strlen(s) || memcmp(&got, &want, sizeof got) != 0) {
        fprintf(stderr, "'%s': scanned %zu bytes, %.9g, strtof %.9g\n", s, n, (double)got, (double)want);
        fail();
    }
}

static void expect_double(const char *s)
{
    double got = 0.0;
    NumStatus st;
    size_t n = scan_double(s, strlen(s), &got, &st);
    double want = strtod(s, NULL);
    if (n != strlen(s) || memcmp(&got, &want, sizeof got) != 0) {
        fprintf(stderr, "'%s': scanned %zu bytes, %.17g, strtod %.17g\n", s, n, got, want);
        fail();
    }
}

static void test_hard_floats(void **state)
{
    (void)state;
    static const char *const cases[] = {
        "0", "-0", "1", "+1", "0.1", ".5", "5.", "1e10", "1E-10", "3.4028234e38",
        "1.17549435e-38", "1.4e-45", "7.0e-46", "123456789012345678901234567890",
        "0.000000000000000000000000000000000000000000001", "16777217", "16777219",
        /* exact float midpoints and their neighbours: double rounding traps */
        "1.00000005960464477539062500", "1.000000059604644775390625001",
        "1.000000059604644775390624999", "0.50000002980232238769531250",
        "33554435", "33554433", "9007199254740993", "2.7182818284590452353602874713527",
        "3.1415926535897932384626433832795", "1.5707963267948966", "6.28318530717958647692",
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        expect_float(cases[k]);
        expect_double(cases[k]);
    }
}

/* xorshift: a fixed sequence, so a failure reproduces */
static uint64_t next(uint64_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return *s;
}

static void test_generated_floats(void **state)
{
    (void)state;
    uint64_t seed = 0x9E3779B97F4A7C15ull;
    char buf[64];
    for (int k = 0; k < 1000000; k++) {
        uint64_t r = next(&seed);
        int digits = 1 + (int)(r % 20);
        int point = (int)((r >> 8) % (uint64_t)(digits + 1));
        int exp = (int)((r >> 16) % 90) - 45;
        char *p = buf;
        if (r >> 63)
            *p++ = '-';
        for (int d = 0; d < digits; d++) {
            if (d == point && d > 0)
                *p++ = '.';
            *p++ = (char)('0' + next(&seed) % 10);
        }
        if ((r >> 24) & 1)
            p += sprintf(p, "e%d", exp);
        *p = '\0';
        expect_float(buf);
        if (k % 4 == 0)
            expect_double(buf);
    }
    /* random float bit patterns printed with 9 digits read back exactly */
    for (int k = 0; k < 200000; k++) {
        uint32_t bits = (uint32_t)next(&seed);
        float f;
        memcpy(&f, &bits, sizeof f);
        if (f != f || f - f != 0.0f)
            continue; /* NaN, infinity */
        snprintf(buf, sizeof buf, "%.9g", (double)f);
        expect_float(buf);
    }
}

static void test_ints(void **state)
{
    (void)state;
    int32_t v;
    NumStatus st;
    assert_int_equal(scan_int32("2147483647", 10, &v, &st), 10);
    assert_int_equal(st, NUM_OK);
    assert_int_equal(v, 2147483647);
    assert_int_equal(scan_int32("-2147483648", 11, &v, &st), 11);
    assert_int_equal(st, NUM_OK);
    assert_int_equal(v, INT32_MIN);
    scan_int32("2147483648", 10, &v, &st);
    assert_int_equal(st, NUM_RANGE);
    assert_int_equal(scan_int32("0xFFFFFFFF", 10, &v, &st), 10);
    assert_int_equal(v, -1); /* 5.7: hex gives the bit pattern */
    assert_int_equal(scan_int32("0x1ffffffff", 11, &v, &st), 11);
    assert_int_equal(st, NUM_RANGE);
    assert_int_equal(scan_int32("0x", 2, &v, &st), 1); /* "0", then 'x' */
    assert_int_equal(scan_int32("-", 1, &v, &st), 0);
    assert_int_equal(scan_int32("12 ", 3, &v, &st), 2);
    float f;
    assert_int_equal(scan_float("-", 1, &f, &st), 0);
    assert_int_equal(scan_float(".", 1, &f, &st), 0);
    assert_int_equal(scan_float("1e", 2, &f, &st), 1); /* the 'e' is not part of it */
    assert_int_equal(scan_float("1e+", 3, &f, &st), 1);
    scan_float("1e39", 4, &f, &st);
    assert_int_equal(st, NUM_RANGE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hard_floats),
        cmocka_unit_test(test_generated_floats),
        cmocka_unit_test(test_ints),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
