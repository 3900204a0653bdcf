/* One printer for the writer, the trace and the snapshot log
 * (value_print.h). */
#include "value_print.h"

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

void value_print_string(FILE *out, const char *s, ValueStyle style)
{
    fputc('"', out);
    for (const unsigned char *c = (const unsigned char *)(s ? s : ""); *c; c++) {
        if (*c == '"' || *c == '\\')
            fputc('\\', out);
        if (style == VALUE_JSON && *c < 0x20)
            fprintf(out, "\\u%04x", *c);
        else
            fputc(*c, out);
    }
    fputc('"', out);
}

static void put_number(FILE *out, double v, const char *format, ValueStyle style)
{
    if (style == VALUE_JSON && !isfinite(v))
        fputs("null", out); /* JSON has no inf or NaN */
    else
        fprintf(out, format, v);
}

static void put_float(FILE *out, float f, ValueStyle style)
{
    if (style == VALUE_VRML) {
        char buf[32];
        format_float(f, buf, sizeof buf);
        fputs(buf, out);
    } else {
        put_number(out, (double)f, "%.6g", style);
    }
}

/* One SF element of type et at p. */
static void put_element(FILE *out, ValueType et, const void *p, const ValuePrinter *pr)
{
    ValueStyle style = pr->style;
    switch (et) {
    case VT_SFBool:
        fputs(*(const bool *)p ? (style == VALUE_JSON ? "true" : "TRUE") : (style == VALUE_JSON ? "false" : "FALSE"),
              out);
        return;
    case VT_SFInt32: fprintf(out, "%d", (int)*(const int32_t *)p); return;
    case VT_SFTime:
        if (style == VALUE_VRML) {
            char buf[40];
            format_double(*(const double *)p, buf, sizeof buf);
            fputs(buf, out);
        } else {
            put_number(out, *(const double *)p, "%.6f", style);
        }
        return;
    case VT_SFString: value_print_string(out, *(char *const *)p, style); return;
    case VT_SFNode: {
        const Node *n = *(Node *const *)p;
        if (!n || style == VALUE_VRML)
            fputs(style == VALUE_JSON ? "null" : "NULL", out);
        else if (style == VALUE_JSON)
            value_print_string(out, pr->label(pr->user, n), style);
        else
            fputs(pr->label(pr->user, n), out);
        return;
    }
    default: {
        const float *f = p;
        int n = value_type_float_count(et);
        bool array = style == VALUE_JSON && n > 1;
        if (array)
            fputc('[', out);
        for (int k = 0; k < n; k++) {
            if (k)
                fputc(array ? ',' : ' ', out);
            put_float(out, f[k], style);
        }
        if (array)
            fputc(']', out);
        return;
    }
    }
}

static void put_image(FILE *out, const Image *img, ValueStyle style)
{
    size_t n = (size_t)img->width * (size_t)img->height;
    if (style == VALUE_JSON) {
        fprintf(out, "[%d,%d,%d", img->width, img->height, img->components);
        for (size_t k = 0; k < n; k++)
            fprintf(out, ",%u", (unsigned)img->pixels[k]);
        fputc(']', out);
        return;
    }
    fprintf(out, "%d %d %d", img->width, img->height, img->components);
    /* the writer pads each pixel to its components' digits */
    int digits = style == VALUE_VRML ? (img->components ? img->components * 2 : 1) : 1;
    for (size_t k = 0; k < n; k++)
        fprintf(out, " 0x%0*X", digits, (unsigned)img->pixels[k]);
}

static void indent(FILE *out, int depth)
{
    for (int k = 0; k < depth; k++)
        fputs("  ", out);
}

void value_print(FILE *out, const Value *v, const ValuePrinter *p)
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
        fputc('[', out);
        for (size_t k = 0; k < count; k++) {
            if (k)
                fputs(p->style == VALUE_JSON ? "," : ", ", out);
            put_element(out, et, data + k * es, p);
        }
        fputc(']', out);
        return;
    }
    if (count == 0) {
        fputs("[]", out);
        return;
    }
    /* short values on one line, long ones eight elements a line */
    bool wrap = count > 8;
    fputs(wrap ? "[\n" : "[ ", out);
    for (size_t k = 0; k < count; k++) {
        if (wrap && k % 8 == 0)
            indent(out, p->depth + 1);
        put_element(out, et, data + k * es, p);
        if (k + 1 < count)
            fputs(wrap && k % 8 == 7 ? ",\n" : ", ", out);
    }
    if (wrap) {
        fputc('\n', out);
        indent(out, p->depth);
        fputc(']', out);
    } else {
        fputs(" ]", out);
    }
}
