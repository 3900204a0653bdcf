/* One printer for the writer, the trace and the snapshot log
 * (value_print.h). */
#include "value_print.h"

#include "number_text.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

void format_float(float f, char *buf, size_t n)
{
    for (int prec = 6; prec <= 9; prec++) {
        snprintf(buf, n, "%.*g", prec, (double)f);
        if (strtof(buf, NULL) == f)
            return;
    }
}

void format_double(double d, char *buf, size_t n)
{
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(buf, n, "%.*g", prec, d);
        if (strtod(buf, NULL) == d)
            return;
    }
}

/* The runs that need no escape are copied whole. */
void value_format_escaped(TextBuffer *out, const char *s, ValueStyle style)
{
    const char *run = s ? s : "";
    for (const char *c = run;; c++) {
        unsigned char u = (unsigned char)*c;
        if (u && u != '"' && u != '\\' && !(style == VALUE_JSON && u < 0x20))
            continue;
        text_put(out, run, (size_t)(c - run));
        if (!u)
            return;
        if (u == '"' || u == '\\') {
            text_putc(out, '\\');
            text_putc(out, (char)u);
        } else {
            text_printf(out, "\\u%04x", u);
        }
        run = c + 1;
    }
}

void value_format_string(TextBuffer *out, const char *s, ValueStyle style)
{
    text_putc(out, '"');
    value_format_escaped(out, s, style);
    text_putc(out, '"');
}

void value_print_string(FILE *out, const char *s, ValueStyle style)
{
    TextBuffer b;
    text_init(&b);
    value_format_string(&b, s, style);
    fwrite(b.data, 1, b.len, out);
    text_free(&b);
}

static void put_float(TextBuffer *out, float f, ValueStyle style)
{
    if (style == VALUE_VRML) {
        char buf[32];
        format_float(f, buf, sizeof buf);
        text_puts(out, buf);
    } else if (style == VALUE_JSON && !isfinite(f)) {
        text_puts(out, "null"); /* JSON has no inf or NaN */
    } else {
        text_g6(out, (double)f);
    }
}

/* One SF element of type et at p. */
static void put_element(TextBuffer *out, ValueType et, const void *p, const ValuePrinter *pr)
{
    ValueStyle style = pr->style;
    switch (et) {
    case VT_SFBool:
        text_puts(out, *(const bool *)p ? (style == VALUE_JSON ? "true" : "TRUE")
                                         : (style == VALUE_JSON ? "false" : "FALSE"));
        return;
    case VT_SFInt32: text_int(out, *(const int32_t *)p); return;
    case VT_SFTime: {
        double t = *(const double *)p;
        if (style == VALUE_VRML) {
            char buf[40];
            format_double(t, buf, sizeof buf);
            text_puts(out, buf);
        } else if (style == VALUE_JSON && !isfinite(t)) {
            text_puts(out, "null");
        } else {
            text_f6(out, t);
        }
        return;
    }
    case VT_SFString: value_format_string(out, *(char *const *)p, style); return;
    case VT_SFNode: {
        const Node *n = *(Node *const *)p;
        if (!n || style == VALUE_VRML)
            text_puts(out, style == VALUE_JSON ? "null" : "NULL");
        else if (style == VALUE_JSON)
            value_format_string(out, pr->label(pr->user, n), style);
        else
            text_puts(out, pr->label(pr->user, n));
        return;
    }
    default: {
        const float *f = p;
        int n = value_type_float_count(et);
        bool array = style == VALUE_JSON && n > 1;
        if (array)
            text_putc(out, '[');
        for (int k = 0; k < n; k++) {
            if (k)
                text_putc(out, array ? ',' : ' ');
            put_float(out, f[k], style);
        }
        if (array)
            text_putc(out, ']');
        return;
    }
    }
}

static void put_image(TextBuffer *out, const Image *img, ValueStyle style)
{
    size_t n = (size_t)img->width * (size_t)img->height;
    if (style == VALUE_JSON) {
        text_printf(out, "[%d,%d,%d", img->width, img->height, img->components);
        for (size_t k = 0; k < n; k++) {
            text_putc(out, ',');
            text_int(out, img->pixels[k]);
        }
        text_putc(out, ']');
        return;
    }
    text_printf(out, "%d %d %d", img->width, img->height, img->components);
    /* the writer pads each pixel to its components' digits */
    int digits = style == VALUE_VRML ? (img->components ? img->components * 2 : 1) : 1;
    for (size_t k = 0; k < n; k++)
        text_printf(out, " 0x%0*X", digits, (unsigned)img->pixels[k]);
}

static void indent(TextBuffer *out, int depth)
{
    for (int k = 0; k < depth; k++)
        text_put(out, "  ", 2);
}

void value_format(TextBuffer *out, const Value *v, const ValuePrinter *p)
{
    if (v->type == VT_SFImage) {
        put_image(out, &v->u.img, p->style);
        return;
    }
    if (!value_type_is_mf(v->type)) {
        put_element(out, v->type, &v->u, p);
        return;
    }
    ValueType et = value_type_element(v->type);
    size_t es = value_mf_element_size(v->type);
    const char *data = v->u.mf.data;
    size_t count = v->u.mf.count;
    if (p->style != VALUE_VRML) {
        text_putc(out, '[');
        for (size_t k = 0; k < count; k++) {
            if (k) {
                if (p->style == VALUE_JSON)
                    text_putc(out, ',');
                else
                    text_put(out, ", ", 2);
            }
            put_element(out, et, data + k * es, p);
        }
        text_putc(out, ']');
        return;
    }
    if (count == 0) {
        text_put(out, "[]", 2);
        return;
    }
    /* short values on one line, long ones eight elements a line */
    bool wrap = count > 8;
    text_puts(out, wrap ? "[\n" : "[ ");
    for (size_t k = 0; k < count; k++) {
        if (wrap && k % 8 == 0)
            indent(out, p->depth + 1);
        put_element(out, et, data + k * es, p);
        if (k + 1 < count)
            text_puts(out, wrap && k % 8 == 7 ? ",\n" : ", ");
    }
    if (wrap) {
        text_putc(out, '\n');
        indent(out, p->depth);
        text_putc(out, ']');
    } else {
        text_put(out, " ]", 2);
    }
}

void value_print(FILE *out, const Value *v, const ValuePrinter *p)
{
    TextBuffer b;
    text_init(&b);
    value_format(&b, v, p);
    if (b.failed)
        fputs("(out of memory)", out);
    else
        fwrite(b.data, 1, b.len, out);
    text_free(&b);
}
