/* Exact float and double scanning.
 *
 * Fast path: up to 19 significant digits go into a 64-bit integer m; when
 * m <= 2^53 and the decimal exponent e is within [-22, 22], m and 10^|e|
 * are exact doubles, so one multiplication or division gives the correctly
 * rounded double of the decimal value. For float results this double is
 * rounded once more; that second rounding is wrong only when the double
 * lands exactly on a midpoint between two floats (a midpoint is itself a
 * double, and rounding is monotonic), so that case, and every case outside
 * the fast path, falls back to strtof/strtod on a copy of the token.
 *
 * Floats have a shorter path first, by the same argument one size down:
 * m <= 2^24 and |e| <= 10 are exact floats, so one float operation rounds
 * correctly to float directly (fast_float). Most coordinates take it. */
#include "number_scan.h"

#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

static const double pow10_exact[23] = {
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
};

typedef struct {
    size_t len;        /* bytes of the number */
    bool negative;
    uint64_t mantissa; /* first 19 significant digits */
    bool truncated;    /* a nonzero digit beyond those was dropped */
    long exp10;        /* value = mantissa * 10^exp10 (when not truncated) */
} Decimal;

static bool is_digit(char c)
{
    return (unsigned char)(c - '0') < 10;
}

/* An optional exponent [eE][+-]digits at p[i]: adds it to *exp10 and
 * returns the end of the number. "1e" without digits ends before the 'e'
 * (the caller then sees a bad delimiter). The exponent stops growing past
 * 10^5: far outside the fast path, so strtod decides the value. */
static size_t scan_exponent(const char *p, size_t n, size_t i, long *exp10)
{
    if (i >= n || (p[i] != 'e' && p[i] != 'E'))
        return i;
    size_t j = i + 1;
    bool eneg = false;
    long e = 0;
    if (j < n && (p[j] == '+' || p[j] == '-'))
        eneg = p[j++] == '-';
    if (j >= n || !is_digit(p[j]))
        return i;
    while (j < n && is_digit(p[j])) {
        if (e < 100000)
            e = e * 10 + (p[j] - '0');
        j++;
    }
    *exp10 += eneg ? -e : e;
    return j;
}

/* Parses [+-](digits[.digits]|.digits)([eE][+-]digits). Returns false if
 * p does not start with such a number. Keeps the first 19 significant
 * digits and notes whether a nonzero one was dropped, so it is right for
 * any length; parse_decimal below calls it only for long mantissas. */
static bool parse_decimal_long(const char *p, size_t n, Decimal *d)
{
    size_t i = 0;
    int digits = 0, sig = 0;
    long dropped = 0;
    memset(d, 0, sizeof *d);
    if (i < n && (p[i] == '+' || p[i] == '-'))
        d->negative = p[i++] == '-';
    while (i < n && p[i] >= '0' && p[i] <= '9') {
        int c = p[i++] - '0';
        digits++;
        if (sig < 19) {
            if (sig || c) {
                d->mantissa = d->mantissa * 10 + (uint64_t)c;
                sig++;
            }
        } else {
            dropped++;
            d->truncated |= c != 0;
        }
    }
    if (i < n && p[i] == '.') {
        i++;
        while (i < n && p[i] >= '0' && p[i] <= '9') {
            int c = p[i++] - '0';
            digits++;
            if (sig < 19) {
                if (sig || c) {
                    d->mantissa = d->mantissa * 10 + (uint64_t)c;
                    sig++;
                }
                d->exp10--;
            } else {
                d->truncated |= c != 0;
            }
        }
    }
    if (digits == 0)
        return false;
    d->exp10 += dropped;
    d->len = scan_exponent(p, n, i, &d->exp10);
    return true;
}

/* The same result as parse_decimal_long, faster for the common case of at
 * most 19 digits in all: then every digit fits in the 64-bit mantissa
 * (10^19 < 2^64), leading zeros add nothing, and nothing is truncated, so
 * the digits are accumulated without per-digit bookkeeping. Longer
 * mantissas (m has then wrapped and is discarded) take the careful path. */
static bool parse_decimal(const char *p, size_t n, Decimal *d)
{
    size_t i = 0;
    bool negative = false;
    if (i < n && (p[i] == '+' || p[i] == '-'))
        negative = p[i++] == '-';
    uint64_t m = 0;
    size_t int_start = i;
    while (i < n && is_digit(p[i]))
        m = m * 10 + (uint64_t)(p[i++] - '0');
    size_t digits = i - int_start, frac = 0;
    if (i < n && p[i] == '.') {
        size_t frac_start = ++i;
        while (i < n && is_digit(p[i]))
            m = m * 10 + (uint64_t)(p[i++] - '0');
        frac = i - frac_start;
        digits += frac;
    }
    if (digits == 0)
        return false;
    if (digits > 19)
        return parse_decimal_long(p, n, d);
    d->negative = negative;
    d->mantissa = m;
    d->truncated = false;
    d->exp10 = -(long)frac;
    d->len = scan_exponent(p, n, i, &d->exp10);
    return true;
}

static bool fast_double(const Decimal *d, double *out)
{
    if (d->mantissa == 0 && !d->truncated) {
        *out = d->negative ? -0.0 : 0.0;
        return true;
    }
    if (d->truncated || d->mantissa > (1ull << 53) || d->exp10 < -22 || d->exp10 > 22)
        return false;
    double m = (double)d->mantissa;
    double v = d->exp10 >= 0 ? m * pow10_exact[d->exp10] : m / pow10_exact[-d->exp10];
    *out = d->negative ? -v : v;
    return true;
}

static double slow_double(const char *p, size_t len, bool as_float, float *fout)
{
    char buf[512];
    char *s = len < sizeof buf ? buf : malloc(len + 1);
    if (!s)
        return NAN;
    memcpy(s, p, len);
    s[len] = '\0';
    double v;
    if (as_float) {
        *fout = strtof(s, NULL);
        v = *fout;
    } else {
        v = strtod(s, NULL);
    }
    if (s != buf)
        free(s);
    return v;
}

size_t scan_double(const char *p, size_t n, double *out, NumStatus *st)
{
    Decimal d;
    if (!parse_decimal(p, n, &d))
        return 0;
    *st = NUM_OK;
    if (!fast_double(&d, out))
        *out = slow_double(p, d.len, false, NULL);
    if (isinf(*out))
        *st = NUM_RANGE;
    return d.len;
}

/* True when the double x sits exactly halfway between two normal floats. */
static bool is_float_midpoint(double x)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    return (bits & ((1ull << 29) - 1)) == (1ull << 28);
}

/* The float analogue of fast_double, for the short numbers of typical
 * coordinates: with m <= 2^24 and |e| <= 10, m and 10^|e| are exact floats
 * (10^10 = 2^10 * 5^10 and 5^10 < 2^24), so one float operation gives the
 * correctly rounded float at once, with no double rounding to rule out
 * and no range check (the result lies in [1e-10, 2^24 * 1e10]). It needs
 * float operations rounded to float, which FLT_EVAL_METHOD 0 promises. */
static bool fast_float(const Decimal *d, float *out)
{
#if FLT_EVAL_METHOD == 0
    static const float pow10f_exact[11] = {
        1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f, 1e10f,
    };
    if (d->truncated || d->mantissa == 0 || d->mantissa > (1u << 24) ||
        d->exp10 < -10 || d->exp10 > 10)
        return false;
    float m = (float)d->mantissa;
    float v = d->exp10 >= 0 ? m * pow10f_exact[d->exp10] : m / pow10f_exact[-d->exp10];
    *out = d->negative ? -v : v;
    return true;
#else
    (void)d;
    (void)out;
    return false;
#endif
}

size_t scan_float(const char *p, size_t n, float *out, NumStatus *st)
{
    Decimal d;
    if (!parse_decimal(p, n, &d))
        return 0;
    *st = NUM_OK;
    if (fast_float(&d, out))
        return d.len;
    double v;
    double a;
    if (fast_double(&d, &v) && ((a = fabs(v)) == 0.0 ||
        (a >= FLT_MIN && a <= FLT_MAX && !is_float_midpoint(v)))) {
        *out = (float)v;
    } else {
        slow_double(p, d.len, true, out);
    }
    if (isinf(*out))
        *st = NUM_RANGE;
    return d.len;
}

static int hex_digit(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

size_t scan_int32(const char *p, size_t n, int32_t *out, NumStatus *st)
{
    size_t i = 0;
    bool neg = false;
    *st = NUM_OK;
    if (i < n && (p[i] == '+' || p[i] == '-'))
        neg = p[i++] == '-';
    if (i + 2 < n && p[i] == '0' && (p[i + 1] == 'x' || p[i + 1] == 'X') &&
        hex_digit(p[i + 2]) >= 0) {
        uint64_t v = 0;
        i += 2;
        while (i < n && hex_digit(p[i]) >= 0) {
            v = v * 16 + (uint64_t)hex_digit(p[i++]);
            if (v > 0xffffffffull) {
                *st = NUM_RANGE;
                v = 0xffffffffull;
            }
        }
        uint32_t u = (uint32_t)v;
        if (neg)
            u = 0u - u;
        memcpy(out, &u, sizeof u);
        return i;
    }
    size_t start = i;
    uint64_t v = 0;
    while (i < n && is_digit(p[i])) {
        v = v * 10 + (uint64_t)(p[i++] - '0');
        if (v > 0x80000000ull) { /* clamped, so v never overflows */
            *st = NUM_RANGE;
            v = 0x80000000ull;
        }
    }
    if (i == start)
        return 0;
    if (!neg && v > 0x7fffffffull) {
        *st = NUM_RANGE;
        v = 0x7fffffffull;
    }
    *out = neg ? (int32_t)(0 - (int64_t)v) : (int32_t)v;
    return i;
}
