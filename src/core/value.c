/* Field values: names, empty values, copy, equality (spec 5). */
#include "value.h"
#include "alloc.h"

#include <stdlib.h>
#include <string.h>

static const char *const type_names[VT_COUNT] = {
    "SFBool", "SFColor", "SFFloat", "SFImage", "SFInt32", "SFNode",
    "SFRotation", "SFString", "SFTime", "SFVec2f", "SFVec3f",
    "MFColor", "MFFloat", "MFInt32", "MFNode", "MFRotation",
    "MFString", "MFTime", "MFVec2f", "MFVec3f",
};

const char *value_type_name(ValueType t)
{
    return t < VT_COUNT ? type_names[t] : "?";
}

ValueType value_type_from_name(const char *name, size_t len)
{
    for (int t = 0; t < VT_COUNT; t++)
        if (strlen(type_names[t]) == len && memcmp(type_names[t], name, len) == 0)
            return (ValueType)t;
    return VT_COUNT;
}

bool value_type_is_mf(ValueType t) { return t >= VT_MFColor && t < VT_COUNT; }

ValueType value_type_element(ValueType t)
{
    switch (t) {
    case VT_MFColor: return VT_SFColor;
    case VT_MFFloat: return VT_SFFloat;
    case VT_MFInt32: return VT_SFInt32;
    case VT_MFNode: return VT_SFNode;
    case VT_MFRotation: return VT_SFRotation;
    case VT_MFString: return VT_SFString;
    case VT_MFTime: return VT_SFTime;
    case VT_MFVec2f: return VT_SFVec2f;
    case VT_MFVec3f: return VT_SFVec3f;
    default: return t;
    }
}

int value_type_float_count(ValueType t)
{
    switch (value_type_element(t)) {
    case VT_SFFloat: return 1;
    case VT_SFVec2f: return 2;
    case VT_SFColor: case VT_SFVec3f: return 3;
    case VT_SFRotation: return 4;
    default: return 0;
    }
}

size_t value_mf_element_size(ValueType t)
{
    switch (t) {
    case VT_MFInt32: return sizeof(int32_t);
    case VT_MFTime: return sizeof(double);
    case VT_MFString: return sizeof(char *);
    case VT_MFNode: return sizeof(Node *);
    default: return sizeof(float) * (size_t)value_type_float_count(t);
    }
}

void value_init(Value *v, ValueType t)
{
    memset(v, 0, sizeof *v);
    v->type = t;
    if (t == VT_SFRotation)
        v->u.v[2] = 1.0f; /* 5.8: the default rotation axis is Z */
}

void value_free(Value *v)
{
    switch (v->type) {
    case VT_SFString: free(v->u.s); break;
    case VT_SFImage: free(v->u.img.pixels); break;
    case VT_MFString:
        for (size_t k = 0; k < v->u.mf.count; k++)
            free(((char **)v->u.mf.data)[k]);
        free(v->u.mf.data);
        break;
    default:
        if (value_type_is_mf(v->type))
            free(v->u.mf.data);
        break;
    }
    value_init(v, v->type);
}

bool value_copy(Value *dst, const Value *src)
{
    *dst = *src;
    switch (src->type) {
    case VT_SFString:
        dst->u.s = src->u.s ? str_dup(src->u.s) : NULL;
        if (src->u.s && !dst->u.s)
            goto oom;
        return true;
    case VT_SFImage: {
        size_t n = (size_t)src->u.img.width * (size_t)src->u.img.height;
        dst->u.img.pixels = NULL;
        if (n) {
            dst->u.img.pixels = malloc(n * sizeof(uint32_t));
            if (!dst->u.img.pixels)
                goto oom;
            memcpy(dst->u.img.pixels, src->u.img.pixels, n * sizeof(uint32_t));
        }
        return true;
    }
    default:
        break;
    }
    if (!value_type_is_mf(src->type))
        return true;
    dst->u.mf.data = NULL;
    if (src->u.mf.count == 0)
        return true;
    size_t es = value_mf_element_size(src->type);
    dst->u.mf.data = malloc(src->u.mf.count * es);
    if (!dst->u.mf.data)
        goto oom;
    if (src->type == VT_MFString) {
        char **d = dst->u.mf.data, *const *s = src->u.mf.data;
        for (size_t k = 0; k < src->u.mf.count; k++) {
            d[k] = str_dup(s[k]);
            if (!d[k]) {
                dst->u.mf.count = k;
                value_free(dst);
                goto oom;
            }
        }
    } else {
        memcpy(dst->u.mf.data, src->u.mf.data, src->u.mf.count * es);
    }
    return true;
oom:
    value_init(dst, src->type);
    return false;
}

bool value_equal(const Value *a, const Value *b)
{
    if (a->type != b->type)
        return false;
    switch (a->type) {
    case VT_SFBool: return a->u.b == b->u.b;
    case VT_SFInt32: return a->u.i == b->u.i;
    case VT_SFFloat: return a->u.f == b->u.f;
    case VT_SFTime: return a->u.t == b->u.t;
    case VT_SFNode: return a->u.node == b->u.node;
    case VT_SFString: return strcmp(a->u.s ? a->u.s : "", b->u.s ? b->u.s : "") == 0;
    case VT_SFColor: case VT_SFVec3f:
    case VT_SFVec2f: case VT_SFRotation:
        for (int k = 0; k < value_type_float_count(a->type); k++)
            if (a->u.v[k] != b->u.v[k])
                return false;
        return true;
    case VT_SFImage: {
        const Image *x = &a->u.img, *y = &b->u.img;
        if (x->width != y->width || x->height != y->height || x->components != y->components)
            return false;
        size_t n = (size_t)x->width * (size_t)x->height;
        return n == 0 || memcmp(x->pixels, y->pixels, n * sizeof(uint32_t)) == 0;
    }
    case VT_MFString: {
        if (a->u.mf.count != b->u.mf.count)
            return false;
        char *const *x = a->u.mf.data, *const *y = b->u.mf.data;
        for (size_t k = 0; k < a->u.mf.count; k++)
            if (strcmp(x[k], y[k]) != 0)
                return false;
        return true;
    }
    case VT_MFFloat: case VT_MFColor: case VT_MFVec2f:
    case VT_MFVec3f: case VT_MFRotation: {
        if (a->u.mf.count != b->u.mf.count)
            return false;
        /* compare as floats, not bytes: 0 == -0 as for SFFloat */
        const float *x = a->u.mf.data, *y = b->u.mf.data;
        size_t n = a->u.mf.count * (size_t)value_type_float_count(a->type);
        for (size_t k = 0; k < n; k++)
            if (x[k] != y[k])
                return false;
        return true;
    }
    case VT_MFTime: {
        if (a->u.mf.count != b->u.mf.count)
            return false;
        const double *x = a->u.mf.data, *y = b->u.mf.data;
        for (size_t k = 0; k < a->u.mf.count; k++)
            if (x[k] != y[k])
                return false;
        return true;
    }
    default: /* MFInt32, MFNode: element bytes are the value */
        return a->u.mf.count == b->u.mf.count &&
               (a->u.mf.count == 0 ||
                memcmp(a->u.mf.data, b->u.mf.data,
                       a->u.mf.count * value_mf_element_size(a->type)) == 0);
    }
}
