/* Fast "%.6g" / "%.6f" / "%d" (number_text.h). The digits come from one
 * scaling by an exact power of ten (10^0..10^22 are exact doubles), so
 * the scaled value is within 2.3e-10 of the exact one; rounding it is
 * safe unless its fraction is within 1e-6 of one half, where snprintf
 * decides (it rounds the exact binary value, C11 7.21.6.1). */
#include "number_text.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const double pow10s[23] = { 1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                   1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22 };

#define TIE_WINDOW 1e-6

/* The decimal digits of u (< 10^20) into out, most significant first;
 * their count. */
static int digits_of(uint64_t u, char *out)
{
    char rev[24];
    int n = 0;
    do {
        rev[n++] = (char)('0' + u % 10);
        u /= 10;
    } while (u);
    for (int k = 0; k < n; k++)
        out[k] = rev[n - 1 - k];
    return n;
}

void text_int(TextBuffer *b, int64_t v)
{
    char buf[24];
    int n = 0;
    uint64_t u = (uint64_t)v;
    if (v < 0) {
        buf[n++] = '-';
        u = 0 - u;
    }
    n += digits_of(u, buf + n);
    text_put(b, buf, (size_t)n);
}

/* a * 10^shift, shift in -22..22, rounded once. */
static double scaled(double a, int shift) { return shift >= 0 ? a * pow10s[shift] : a / pow10s[-shift]; }

/* The six significant digits of a (finite, > 0) as an integer in
 * [100000, 999999] and the decimal exponent of the first; false where
 * the fast path cannot be sure. */
static bool six_digits(double a, uint32_t *digits, int *exponent)
{
    int e = (int)floor(log10(a));
    double r = 0.0;
    for (int tries = 0; tries < 3; tries++) {
        if (5 - e > 22 || 5 - e < -22)
            return false;
        r = scaled(a, 5 - e);
        if (r < 100000.0)
            e--;
        else if (r >= 1000000.0)
            e++;
        else
            break;
    }
    if (!(r >= 100000.0 && r < 1000000.0))
        return false;
    double whole = floor(r), frac = r - whole;
    if (fabs(frac - 0.5) < TIE_WINDOW)
        return false;
    uint32_t d = (uint32_t)whole + (frac > 0.5);
    if (d == 1000000) {
        d = 100000;
        e++;
    }
    *digits = d;
    *exponent = e;
    return true;
}

/* The digits s[0..n) without trailing zeros. */
static int trimmed(const char *s, int n)
{
    while (n > 0 && s[n - 1] == '0')
        n--;
    return n;
}

void text_g6(TextBuffer *b, double v)
{
    if (!isfinite(v)) {
        text_printf(b, "%.6g", v);
        return;
    }
    char buf[40];
    int n = 0;
    if (signbit(v))
        buf[n++] = '-';
    double a = fabs(v);
    if (a == 0.0) {
        buf[n++] = '0';
        text_put(b, buf, (size_t)n);
        return;
    }
    uint32_t d;
    int e;
    if (!six_digits(a, &d, &e)) {
        text_printf(b, "%.6g", v);
        return;
    }
    char ds[6];
    digits_of(d, ds);
    if (e >= -4 && e < 6) { /* %f style, 5 - e decimals, trailing zeros gone */
        int point = e + 1;  /* digits before the point; <= 0: "0." and zeros */
        if (point > 0) {
            memcpy(buf + n, ds, (size_t)point);
            n += point;
            int f = trimmed(ds + point, 6 - point);
            if (f) {
                buf[n++] = '.';
                memcpy(buf + n, ds + point, (size_t)f);
                n += f;
            }
        } else {
            buf[n++] = '0';
            buf[n++] = '.';
            for (int k = 0; k < -point; k++)
                buf[n++] = '0';
            int f = trimmed(ds, 6);
            memcpy(buf + n, ds, (size_t)f);
            n += f;
        }
    } else { /* %e style: d.ddddde+XX */
        buf[n++] = ds[0];
        int f = trimmed(ds + 1, 5);
        if (f) {
            buf[n++] = '.';
            memcpy(buf + n, ds + 1, (size_t)f);
            n += f;
        }
        buf[n++] = 'e';
        buf[n++] = e < 0 ? '-' : '+';
        int x = e < 0 ? -e : e;
        if (x < 10)
            buf[n++] = '0';
        n += digits_of((uint64_t)x, buf + n);
    }
    text_put(b, buf, (size_t)n);
}

void text_f6(TextBuffer *b, double v)
{
    double a = fabs(v);
    if (!(a < 9e15)) { /* inf, NaN, or past where whole + fraction are exact */
        text_printf(b, "%.6f", v);
        return;
    }
    double whole = floor(a);
    double r = (a - whole) * 1e6; /* a - whole is exact */
    double micros = floor(r), frac = r - micros;
    if (fabs(frac - 0.5) < TIE_WINDOW) {
        text_printf(b, "%.6f", v);
        return;
    }
    uint64_t w = (uint64_t)whole, m = (uint64_t)micros + (frac > 0.5);
    if (m == 1000000) {
        m = 0;
        w++;
    }
    char buf[40];
    int n = 0;
    if (signbit(v))
        buf[n++] = '-';
    n += digits_of(w, buf + n);
    buf[n++] = '.';
    for (int k = 5; k >= 0; k--) {
        buf[n + k] = (char)('0' + m % 10);
        m /= 10;
    }
    n += 6;
    text_put(b, buf, (size_t)n);
}
