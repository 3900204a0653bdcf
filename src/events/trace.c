/* Values as the trace prints them (issue 3): SFBool TRUE/FALSE, floats
 * %.6g, SFTime %.6f, strings quoted with \" and \\, nodes by label or
 * NULL, MF values as [a, b]. */
#include "world_internal.h"

static void put_element(World *w, FILE *out, ValueType et, const void *p)
{
    switch (et) {
    case VT_SFBool: fputs(*(const bool *)p ? "TRUE" : "FALSE", out); return;
    case VT_SFInt32: fprintf(out, "%d", (int)*(const int32_t *)p); return;
    case VT_SFTime: fprintf(out, "%.6f", *(const double *)p); return;
    case VT_SFNode: {
        const Node *n = *(Node *const *)p;
        fputs(n ? world_label(w, n) : "NULL", out);
        return;
    }
    case VT_SFString: {
        const char *s = *(char *const *)p;
        fputc('"', out);
        for (; s && *s; s++) {
            if (*s == '"' || *s == '\\')
                fputc('\\', out);
            fputc(*s, out);
        }
        fputc('"', out);
        return;
    }
    default: {
        const float *f = p;
        for (int k = 0; k < value_type_float_count(et); k++)
            fprintf(out, k ? " %.6g" : "%.6g", (double)f[k]);
        return;
    }
    }
}

void trace_value(World *w, FILE *out, const Value *v)
{
    if (v->type == VT_SFImage) {
        const Image *img = &v->u.img;
        fprintf(out, "%d %d %d", img->width, img->height, img->components);
        for (size_t k = 0; k < (size_t)img->width * (size_t)img->height; k++)
            fprintf(out, " 0x%X", (unsigned)img->pixels[k]);
        return;
    }
    if (!value_type_is_mf(v->type)) {
        put_element(w, out, v->type, &v->u);
        return;
    }
    ValueType et = value_type_element(v->type);
    size_t es = value_mf_element_size(v->type);
    const char *data = v->u.mf.data;
    fputc('[', out);
    for (size_t k = 0; k < v->u.mf.count; k++) {
        if (k)
            fputs(", ", out);
        put_element(w, out, et, data + k * es);
    }
    fputc(']', out);
}
