/* The fast number formatter against the C library's printf, the reference
 * it must equal byte for byte: hand-picked hard cases (ties, carries,
 * powers of ten, the %g style switch, signed zero, huge and tiny values)
 * and a few million generated doubles and floats. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "../src/core/number_text.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void expect_same(const char *format, double v)
{
    char want[400];
    snprintf(want, sizeof want, format, v);
    TextBuffer b;
    text_init(&b);
    if (format[3] == 'g')
        text_g6(&b, v);
    else
        text_f6(&b, v);
    text_putc(&b, '\0');
    assert_false(b.failed);
    if (strcmp(b.data, want) != 0) {
        fprintf(stderr, "%s of %a: printf '%s', ours '%s'\n", format, v, want, b.data);
        fail();
    }
    text_free(&b);
}

static void expect_both(double v)
{
    expect_same("%.6g", v);
    expect_same("%.6f", v);
    expect_same("%.6g", -v);
    expect_same("%.6f", -v);
}

/* A deterministic generator (xorshift64*), so a failure repeats. */
static uint64_t next(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return *s * 2685821657736338717ull;
}

static void test_hand_picked(void **state)
{
    (void)state;
    static const double cases[] = { 0.0, 1.0, 0.5, 0.1, 0.2, 0.3, 1.5, 2.5, 10.0, 100000.0, 999999.0, 999999.5,
                                    999999.4, 1e6, 1234565.0, 1234575.0, 123456.5, 123457.5, 0.0001, 0.00012345,
                                    0.000123456789, 0.0000999999, 0.00009999995, 9.999995, 9.9999949, 99999.95,
                                    1e-5, 1e-4, 1e15, 1e16, 1e17, 1e22, 1e23, 1e300, 1e-300, 5e-324, DBL_MAX,
                                    DBL_MIN, 0.0000005, 0.0000015, 0.0000025, 0.0000004999, 1.0000005, 2.0000005,
                                    0.1234565, 3.14159265358979, 2.718281828, 1e-17, 1e-18, 123456789012.0,
                                    4503599627370496.0, 9007199254740992.0, 8.9999e15, 1.0 / 3.0, 2.0 / 3.0,
                                    (double)0.1f, (double)0.7f, (double)1e-7f, (double)3.4e38f };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++)
        expect_both(cases[k]);
    expect_same("%.6g", -0.0);
    expect_same("%.6f", -0.0);
    expect_same("%.6f", -1e-9);
    expect_same("%.6g", INFINITY);
    expect_same("%.6g", -INFINITY);
    expect_same("%.6g", NAN);
    expect_same("%.6f", INFINITY);
    expect_same("%.6f", NAN);
}

/* Every power of ten and its neighbours a few ulps away, and decimal
 * ties k + 0.5 at the 7th digit and one ulp either side of them. */
static void test_boundaries(void **state)
{
    (void)state;
    for (int e = -320; e <= 308; e++) {
        double p = pow(10.0, e);
        double v = p;
        for (int k = 0; k < 4; k++)
            v = nextafter(v, 0.0);
        for (int k = 0; k < 9; k++, v = nextafter(v, INFINITY))
            expect_both(v);
    }
    for (int e = -10; e <= 16; e++)
        for (int k = 100000; k < 1000000; k += 9973) {
            double tie = (k + 0.5) * pow(10.0, e - 5);
            expect_both(tie);
            expect_both(nextafter(tie, 0.0));
            expect_both(nextafter(tie, INFINITY));
        }
}

static void test_generated(void **state)
{
    (void)state;
    uint64_t s = 0x9E3779B97F4A7C15ull;
    for (int k = 0; k < 300000; k++) { /* any double bit pattern */
        uint64_t bits = next(&s);
        double v;
        memcpy(&v, &bits, sizeof v);
        expect_same("%.6g", v);
        expect_same("%.6f", v);
    }
    for (int k = 0; k < 300000; k++) { /* floats, as fields hold them */
        uint32_t bits = (uint32_t)(next(&s) >> 32);
        float f;
        memcpy(&f, &bits, sizeof f);
        expect_same("%.6g", (double)f);
    }
    for (int k = 0; k < 300000; k++) { /* the magnitudes worlds use */
        double v = ldexp((double)(next(&s) >> 11), -53) * pow(10.0, (int)(next(&s) % 14) - 6);
        expect_same("%.6g", v);
        expect_same("%.6f", v);
        expect_same("%.6g", (double)(float)v);
    }
}

static void test_integers(void **state)
{
    (void)state;
    static const int64_t cases[] = { 0, 1, -1, 9, 10, 99, 100, -100, 2147483647, -2147483647 - 1, INT64_MAX,
                                     INT64_MIN, 1234567890123 };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        char want[32];
        snprintf(want, sizeof want, "%lld", (long long)cases[k]);
        TextBuffer b;
        text_init(&b);
        text_int(&b, cases[k]);
        text_putc(&b, '\0');
        assert_string_equal(b.data, want);
        text_free(&b);
    }
}

static void test_buffer_grows(void **state)
{
    (void)state;
    TextBuffer b;
    text_init(&b);
    for (int k = 0; k < 100000; k++)
        text_puts(&b, "abc");
    text_printf(&b, "%0300d", 7);
    assert_false(b.failed);
    assert_int_equal(b.len, 300000 + 300);
    assert_memory_equal(b.data + 299997, "abc000", 6);
    assert_int_equal(b.data[b.len - 1], '7');
    text_clear(&b);
    assert_int_equal(b.len, 0);
    text_free(&b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hand_picked), cmocka_unit_test(test_boundaries), cmocka_unit_test(test_generated),
        cmocka_unit_test(test_integers),    cmocka_unit_test(test_buffer_grows),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
