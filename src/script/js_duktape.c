/* js_engine.h on Duktape 2.7 (built by cmake/duktape.cmake with the
 * execution timeout on). The only file that knows the engine.
 *
 * The heap's first thread holds what all scripts share: the built-ins,
 * the Annex C objects (vrml_objects.js, run once), Browser, print. Each
 * JsScript is a thread whose global object is its own, inheriting from
 * that shared one, so that its functions, fields and implicit globals
 * are its own while built-ins are not copied (a fresh global environment
 * per script cost 250 KB). A script's fields and eventOuts are accessor
 * properties of its global object: the getter gives the stored object
 * (so `f.x = 1` changes field f), the setter converts what is assigned
 * to the field's type and stores a copy (C.6.2). */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, open_memstream, strncasecmp */
#include "js_engine.h"

#include "../core/alloc.h"

#include <duktape.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

extern const char vrml_objects_js[];
extern const size_t vrml_objects_js_size;

struct JsEngine {
    duk_context *ctx;          /* the heap's first thread */
    JsLimits limits;
    size_t used;               /* bytes allocated through the heap */
    double deadline;           /* CLOCK_MONOTONIC seconds; 0: no call runs */
    bool timed_out;
    bool over_memory;          /* the cap refused an allocation */
    JsScript *current;         /* the script whose call runs */
    void *protos[VT_COUNT];    /* heap pointers: SF prototypes */
    void *make_mf;             /* __vrml_mf */
    void *make_node;           /* __vrml_node */
    JsScript **scripts;        /* by number (heap stash index); NULL */
    size_t nscripts, scripts_cap; /* for those freed */
};

struct JsScript {
    JsEngine *e;
    duk_context *ctx;          /* its thread */
    unsigned stash_index;
    const JsHooks *hooks;
    void *user;
    void *slots;               /* heap pointer of the JS array of values */
    ValueType *slot_types;
    char **slot_names;
    bool *assigned;
    bool *watch;               /* read after every call, assigned or not */
    Value *out;                /* read after the last call ... */
    bool *have;                /* ... when this is set */
    int nslots, slot_cap;
    uint64_t rng;
    char *name;                /* its code's name, in stack traces */
};

/* ---- The heap: memory cap, timeout, Date ---- */

#define HEADER 16 /* keeps the size before each block, alignment kept */

static void *heap_alloc(void *udata, duk_size_t size)
{
    JsEngine *e = udata;
    if (size > e->limits.memory || e->used > e->limits.memory - size) {
        e->over_memory = true;
        return NULL;
    }
    char *p = malloc(size + HEADER);
    if (!p)
        return NULL;
    memcpy(p, &size, sizeof size);
    e->used += size;
    return p + HEADER;
}

static void heap_free(void *udata, void *ptr)
{
    JsEngine *e = udata;
    if (!ptr)
        return;
    char *p = (char *)ptr - HEADER;
    size_t size;
    memcpy(&size, p, sizeof size);
    e->used -= size;
    free(p);
}

static void *heap_realloc(void *udata, void *ptr, duk_size_t size)
{
    JsEngine *e = udata;
    if (!ptr)
        return heap_alloc(udata, size);
    if (size == 0) {
        heap_free(udata, ptr);
        return NULL;
    }
    char *p = (char *)ptr - HEADER;
    size_t old;
    memcpy(&old, p, sizeof old);
    if (size > old && (size - old > e->limits.memory || e->used > e->limits.memory - (size - old))) {
        e->over_memory = true;
        return NULL;
    }
    char *q = realloc(p, size + HEADER);
    if (!q)
        return NULL;
    memcpy(q, &size, sizeof size);
    e->used = e->used - old + size;
    return q + HEADER;
}

static void heap_fatal(void *udata, const char *msg)
{
    (void)udata;
    /* Duktape calls this only for an error outside every protected call,
     * which the engine never makes; it must not return */
    fprintf(stderr, "vrml: script engine failure: %s\n", msg ? msg : "?");
    abort();
}

static double monotonic(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* DUK_USE_EXEC_TIMEOUT_CHECK: Duktape asks every so many instructions;
 * one cheap clock read each time (DESIGN 9). */
int vrml_js_timed_out(void *udata)
{
    JsEngine *e = udata;
    if (!e || e->deadline == 0)
        return 0;
    if (e->timed_out || monotonic() > e->deadline)
        return e->timed_out = true;
    return 0;
}

static JsEngine *engine_of(duk_context *ctx)
{
    duk_memory_functions f;
    duk_get_memory_functions(ctx, &f);
    return f.udata;
}

/* DUK_USE_DATE_GET_NOW: Date reads the world's clock. */
double vrml_js_date_now(struct duk_hthread *ctx)
{
    JsEngine *e = engine_of(ctx);
    return e->limits.now_ms ? e->limits.now_ms(e->limits.user) : 0.0;
}

/* ---- Values: VRML -> JS ---- */

/* 10^k for the exponents of floats (|k| <= 45). */
static double p10n(int k)
{
    static const double pos[] = { 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14,
                                  1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22 };
    if (k >= 0 && k <= 22)
        return pos[k];
    return pow(10.0, k);
}

/* A float as the double of its shortest decimal text, so that 0.1f is
 * 0.1 in the script (and in what it prints), not 0.10000000149. */
static double float_to_js(float f)
{
    static const double p10[] = { 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
                                  1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22 };
    double d = f;
    if (d == 0 || !isfinite(d))
        return d;
    int e2;
    frexp(d, &e2); /* |d| in [2^(e2-1), 2^e2): its decimal exponent is
                      floor((e2-1) log10 2) or one more */
    int e10 = (int)floor((e2 - 1) * 0.30102999566398120);
    if (fabs(d) >= p10n(e10 + 1))
        e10++;
    for (int digits = 6; digits <= 9; digits++) {
        int k = digits - 1 - e10;
        double r;
        if (k >= 0 && k <= 22)
            r = nearbyint(d * p10[k]) / p10[k];
        else if (k < 0 && -k <= 22)
            r = nearbyint(d / p10[-k]) * p10[-k];
        else
            return d;
        if ((float)r == f)
            return r;
    }
    return d;
}

static const char *const sf_keys[][4] = {
    [VT_SFColor] = { "r", "g", "b", NULL },
    [VT_SFRotation] = { "x", "y", "z", "angle" },
    [VT_SFVec2f] = { "x", "y", NULL, NULL },
    [VT_SFVec3f] = { "x", "y", "z", NULL },
};

static void push_value(JsScript *s, duk_context *ctx, const Value *v);

/* Property keys through Duktape's literal cache: the key strings here are
 * all static, so each is interned once, not at every use. */
static void get_key(duk_context *ctx, duk_idx_t idx, const char *key)
{
    duk_get_prop_literal_raw(ctx, idx, key, strlen(key));
}

static void put_key(duk_context *ctx, duk_idx_t idx, const char *key)
{
    duk_put_prop_literal_raw(ctx, idx, key, strlen(key));
}

static void push_sf_floats(JsScript *s, duk_context *ctx, ValueType t, const float *f)
{
    duk_push_object(ctx);
    duk_push_heapptr(ctx, s->e->protos[t]);
    duk_set_prototype(ctx, -2);
    int n = value_type_float_count(t);
    for (int k = 0; k < n; k++) {
        duk_push_number(ctx, float_to_js(f[k]));
        put_key(ctx, -2, sf_keys[t][k]);
    }
}

static void push_node(JsScript *s, duk_context *ctx, const Node *n)
{
    if (!n) {
        duk_push_null(ctx);
        return;
    }
    duk_push_heapptr(ctx, s->e->make_node);
    duk_push_number(ctx, s->hooks->handle_of(s->user, n));
    duk_call(ctx, 1);
}

/* An MF value: its elements into an array, wrapped by __vrml_mf. */
static void push_mf(JsScript *s, duk_context *ctx, const Value *v)
{
    ValueType et = value_type_element(v->type);
    duk_push_heapptr(ctx, s->e->make_mf);
    duk_push_string(ctx, value_type_name(v->type));
    duk_idx_t arr = duk_push_array(ctx);
    const MFArray *mf = &v->u.mf;
    int nf = value_type_float_count(et);
    for (size_t k = 0; k < mf->count; k++) {
        switch (et) {
        case VT_SFFloat: duk_push_number(ctx, float_to_js(((const float *)mf->data)[k])); break;
        case VT_SFInt32: duk_push_int(ctx, ((const int32_t *)mf->data)[k]); break;
        case VT_SFTime: duk_push_number(ctx, ((const double *)mf->data)[k]); break;
        case VT_SFString: duk_push_string(ctx, ((char *const *)mf->data)[k]); break;
        case VT_SFNode: push_node(s, ctx, ((Node *const *)mf->data)[k]); break;
        default: push_sf_floats(s, ctx, et, (const float *)mf->data + k * (size_t)nf); break;
        }
        duk_put_prop_index(ctx, arr, (duk_uarridx_t)k);
    }
    duk_call(ctx, 2);
}

static void push_value(JsScript *s, duk_context *ctx, const Value *v)
{
    switch (v->type) {
    case VT_SFBool: duk_push_boolean(ctx, v->u.b); return;
    case VT_SFInt32: duk_push_int(ctx, v->u.i); return;
    case VT_SFFloat: duk_push_number(ctx, float_to_js(v->u.f)); return;
    case VT_SFTime: duk_push_number(ctx, v->u.t); return;
    case VT_SFString: duk_push_string(ctx, v->u.s ? v->u.s : ""); return;
    case VT_SFNode: push_node(s, ctx, v->u.node); return;
    case VT_SFColor: case VT_SFRotation: case VT_SFVec2f: case VT_SFVec3f:
        push_sf_floats(s, ctx, v->type, v->u.v);
        return;
    case VT_SFImage: {
        const Image *img = &v->u.img;
        duk_push_object(ctx);
        duk_push_heapptr(ctx, s->e->protos[VT_SFImage]);
        duk_set_prototype(ctx, -2);
        duk_push_int(ctx, img->width);
        put_key(ctx, -2, "x");
        duk_push_int(ctx, img->height);
        put_key(ctx, -2, "y");
        duk_push_int(ctx, img->components);
        put_key(ctx, -2, "comp");
        size_t count = (size_t)img->width * (size_t)img->height;
        Value pixels = { .type = VT_MFInt32, .u.mf = { count, img->pixels } };
        push_mf(s, ctx, &pixels);
        put_key(ctx, -2, "array");
        return;
    }
    default:
        push_mf(s, ctx, v);
        return;
    }
}

/* ---- Values: JS -> VRML ---- */

/* The __type of the value at idx ("" when none). */
typedef struct { char s[16]; } Tag;

/* The __type of the value at idx ("" when none), copied: a getter may
 * have made the string, which goes with the pop. */
static Tag type_tag(duk_context *ctx, duk_idx_t idx)
{
    Tag tag = { "" };
    if (!duk_is_object(ctx, idx))
        return tag;
    get_key(ctx, idx, "__type");
    duk_size_t n;
    const char *t = duk_get_lstring(ctx, -1, &n); /* NULL when not a string */
    if (t && n < sizeof tag.s)
        memcpy(tag.s, t, n + 1);
    duk_pop(ctx);
    return tag;
}

static const char *js_type_name(duk_context *ctx, duk_idx_t idx, Tag *tag)
{
    *tag = type_tag(ctx, idx);
    if (*tag->s)
        return tag->s;
    switch (duk_get_type(ctx, idx)) {
    case DUK_TYPE_UNDEFINED: return "undefined";
    case DUK_TYPE_NULL: return "null";
    case DUK_TYPE_BOOLEAN: return "a boolean";
    case DUK_TYPE_NUMBER: return "a number";
    case DUK_TYPE_STRING: return "a string";
    default: return duk_is_array(ctx, idx) ? "an array" : duk_is_function(ctx, idx) ? "a function" : "an object";
    }
}

static bool get_value(JsScript *s, duk_context *ctx, duk_idx_t idx, ValueType t, Value *out, char *why, size_t whyn);

static bool get_number(duk_context *ctx, duk_idx_t idx, double *d)
{
    if (duk_is_number(ctx, idx) || duk_is_boolean(ctx, idx)) {
        *d = duk_to_number(ctx, idx);
        return true;
    }
    if (duk_is_string(ctx, idx)) { /* "2.5" converts (C.6.2); "text" does not */
        duk_dup(ctx, idx);
        *d = duk_to_number(ctx, -1);
        duk_pop(ctx);
        return !isnan(*d);
    }
    return false;
}

static int32_t to_int32(double d)
{
    if (!isfinite(d))
        return 0;
    double m = fmod(trunc(d), 4294967296.0);
    if (m < 0)
        m += 4294967296.0;
    return (int32_t)(uint32_t)m;
}

/* An SF vector from an object of its type or an array of its length. */
static bool get_floats(duk_context *ctx, duk_idx_t idx, ValueType t, float *f)
{
    int n = value_type_float_count(t);
    bool tagged = strcmp(type_tag(ctx, idx).s, value_type_name(t)) == 0;
    if (!tagged && !(duk_is_array(ctx, idx) && duk_get_length(ctx, idx) == (duk_size_t)n))
        return false;
    for (int k = 0; k < n; k++) {
        if (tagged)
            get_key(ctx, idx, sf_keys[t][k]);
        else
            duk_get_prop_index(ctx, idx, (duk_uarridx_t)k);
        f[k] = (float)duk_to_number(ctx, -1);
        duk_pop(ctx);
    }
    return true;
}

static Node *get_node(JsScript *s, duk_context *ctx, duk_idx_t idx, bool *ok)
{
    *ok = true;
    if (duk_is_null_or_undefined(ctx, idx))
        return NULL;
    if (strcmp(type_tag(ctx, idx).s, "SFNode") != 0) {
        *ok = false;
        return NULL;
    }
    get_key(ctx, idx, "__node");
    uint32_t h = (uint32_t)duk_to_number(ctx, -1);
    duk_pop(ctx);
    return s->hooks->node_of(s->user, h);
}

static bool get_mf(JsScript *s, duk_context *ctx, duk_idx_t idx, ValueType t, Value *out, char *why, size_t whyn)
{
    ValueType et = value_type_element(t);
    idx = duk_normalize_index(ctx, idx);
    duk_idx_t top = duk_get_top(ctx);
    Tag tag = type_tag(ctx, idx);
    if (strcmp(tag.s, value_type_name(t)) == 0) {
        get_key(ctx, idx, "__backing");
        idx = duk_get_top_index(ctx);
    } else if (!duk_is_array(ctx, idx)) {
        /* one element of the MF's type, or a string for an MFString */
        Value one;
        if ((et == VT_SFString && !duk_is_string(ctx, idx)) || (et != VT_SFString && !*tag.s) ||
            !get_value(s, ctx, idx, et, &one, why, whyn))
            return false;
        value_init(out, t);
        size_t es = value_mf_element_size(t);
        out->u.mf.data = malloc(es);
        if (!out->u.mf.data) {
            value_free(&one);
            snprintf(why, whyn, "out of memory");
            return false;
        }
        if (et == VT_SFString)
            *(char **)out->u.mf.data = one.u.s;
        else if (et == VT_SFNode)
            *(Node **)out->u.mf.data = one.u.node;
        else
            memcpy(out->u.mf.data, value_type_float_count(et) ? (void *)one.u.v : (void *)&one.u, es);
        out->u.mf.count = 1;
        return true;
    }
    size_t count = duk_get_length(ctx, idx);
    size_t es = value_mf_element_size(t);
    JsEngine *e = s->e;
    value_init(out, t);
    /* the copy counts against the scripts' memory cap, as a JS array
     * would (a sparse array's length can be 2^32) */
    size_t room = e->limits.memory - (e->used < e->limits.memory ? e->used : e->limits.memory);
    if (count > room / es) {
        e->over_memory = true;
        snprintf(why, whyn, "%s of %zu elements: past the scripts' memory cap", value_type_name(t), count);
        duk_set_top(ctx, top);
        return false;
    }
    if (count && !(out->u.mf.data = calloc(count, es))) {
        snprintf(why, whyn, "out of memory");
        duk_set_top(ctx, top);
        return false;
    }
    out->u.mf.count = count;
    room -= count * es;
    int nf = value_type_float_count(et);
    for (size_t k = 0; k < count; k++) {
        if ((k & 4095) == 4095 && vrml_js_timed_out(e)) {
            snprintf(why, whyn, "timed out");
            duk_set_top(ctx, top);
            value_free(out);
            return false;
        }
        duk_get_prop_index(ctx, idx, (duk_uarridx_t)k);
        bool ok = true;
        double d = 0;
        if (duk_is_undefined(ctx, -1)) {
            if (et == VT_SFString && !(((char **)out->u.mf.data)[k] = str_dup("")))
                ok = false;
            if (et == VT_SFRotation)
                ((float *)out->u.mf.data)[k * 4 + 2] = 1; /* 0 0 1 0 */
        } else if (et == VT_SFFloat || et == VT_SFInt32 || et == VT_SFTime) {
            ok = get_number(ctx, -1, &d);
            if (et == VT_SFFloat)
                ((float *)out->u.mf.data)[k] = (float)d;
            else if (et == VT_SFInt32)
                ((int32_t *)out->u.mf.data)[k] = to_int32(d);
            else
                ((double *)out->u.mf.data)[k] = d;
        } else if (et == VT_SFString) {
            /* each string is a copy of its own here (Duktape shares equal
             * ones): they count against the cap too */
            duk_size_t len;
            const char *text = duk_safe_to_lstring(ctx, -1, &len);
            room = room > len ? room - len - 1 : 0;
            if (room == 0) {
                e->over_memory = true;
                snprintf(why, whyn, "%s strings past the scripts' memory cap", value_type_name(t));
                duk_set_top(ctx, top);
                value_free(out);
                return false;
            }
            ok = (((char **)out->u.mf.data)[k] = str_dup(text)) != NULL;
        } else if (et == VT_SFNode) {
            ((Node **)out->u.mf.data)[k] = get_node(s, ctx, -1, &ok);
        } else {
            ok = get_floats(ctx, -1, et, (float *)out->u.mf.data + k * (size_t)nf);
        }
        if (!ok) {
            snprintf(why, whyn, "element %zu of %s is %s, not %s", k, value_type_name(t), js_type_name(ctx, -1, &tag),
                     value_type_name(et));
            duk_set_top(ctx, top);
            value_free(out);
            return false;
        }
        duk_pop(ctx);
    }
    duk_set_top(ctx, top);
    return true;
}

static bool get_image(JsScript *s, duk_context *ctx, duk_idx_t idx, Value *out, char *why, size_t whyn)
{
    idx = duk_normalize_index(ctx, idx);
    int32_t dims[3];
    static const char *const keys[] = { "x", "y", "comp" };
    for (int k = 0; k < 3; k++) {
        get_key(ctx, idx, keys[k]);
        dims[k] = to_int32(duk_to_number(ctx, -1));
        duk_pop(ctx);
    }
    if (dims[0] < 0 || dims[1] < 0 || dims[2] < 0 || dims[2] > 4 ||
        (dims[1] && dims[0] > INT32_MAX / dims[1])) {
        snprintf(why, whyn, "SFImage of %d x %d, %d components", dims[0], dims[1], dims[2]);
        return false;
    }
    /* the pixels are read into out itself (as an MFInt32 until they are
     * an image), so that out can be freed whatever happens midway */
    get_key(ctx, idx, "array");
    bool ok = get_mf(s, ctx, -1, VT_MFInt32, out, why, whyn);
    duk_pop(ctx);
    if (!ok)
        return false;
    size_t want = (size_t)dims[0] * (size_t)dims[1];
    if (out->u.mf.count != want) {
        snprintf(why, whyn, "SFImage array has %zu pixels for %d x %d", out->u.mf.count, dims[0], dims[1]);
        value_free(out);
        return false;
    }
    uint32_t *pixels = out->u.mf.data;
    value_init(out, VT_SFImage);
    out->u.img = (Image){ dims[0], dims[1], dims[2], pixels };
    return true;
}

/* The JS value at idx as a value of type t; false with why (nothing to
 * free) when it is not one. */
static bool get_value(JsScript *s, duk_context *ctx, duk_idx_t idx, ValueType t, Value *out, char *why, size_t whyn)
{
    double d = 0;
    bool ok = true;
    value_init(out, t);
    switch (t) {
    case VT_SFBool:
        if (duk_is_boolean(ctx, idx) || duk_is_number(ctx, idx))
            out->u.b = duk_to_boolean(ctx, idx);
        else
            ok = false;
        break;
    case VT_SFInt32: ok = get_number(ctx, idx, &d); out->u.i = to_int32(d); break;
    case VT_SFFloat: ok = get_number(ctx, idx, &d); out->u.f = (float)d; break;
    case VT_SFTime: ok = get_number(ctx, idx, &d); out->u.t = d; break;
    case VT_SFString:
        if (duk_is_null_or_undefined(ctx, idx)) {
            ok = false;
        } else {
            free(out->u.s);
            if (!(out->u.s = str_dup(duk_safe_to_string(ctx, idx)))) {
                snprintf(why, whyn, "out of memory");
                return false;
            }
        }
        break;
    case VT_SFNode: out->u.node = get_node(s, ctx, idx, &ok); break;
    case VT_SFColor: case VT_SFRotation: case VT_SFVec2f: case VT_SFVec3f:
        ok = get_floats(ctx, idx, t, out->u.v);
        break;
    case VT_SFImage:
        if (strcmp(type_tag(ctx, idx).s, "SFImage") != 0)
            ok = false;
        else
            return get_image(s, ctx, idx, out, why, whyn);
        break;
    default:
        if (duk_is_null_or_undefined(ctx, idx) || !duk_is_object(ctx, idx) ||
            (!duk_is_array(ctx, idx) && !*type_tag(ctx, idx).s && value_type_element(t) != VT_SFString)) {
            ok = false;
            break;
        }
        *why = '\0';
        if (get_mf(s, ctx, idx, t, out, why, whyn))
            return true;
        if (*why) /* it said why */
            return false;
        ok = false;
        break;
    }
    if (!ok) {
        value_free(out);
        Tag tag;
        snprintf(why, whyn, "%s is not %s", js_type_name(ctx, idx, &tag), value_type_name(t));
    }
    return ok;
}

/* A conversion inside a protected call of its own: a getter or toString
 * the script wrote may throw (or time out) midway, and out is freed
 * then, not lost. The value converted is the one at idx. */
typedef struct {
    JsScript *s;
    ValueType t;
    Value *out;
    char *why;
    size_t whyn;
    bool ok;
} Conversion;

/* (A safe call's function works on its caller's value stack frame: its
 * argument is the top value, not index 0.) */
static duk_ret_t convert_job(duk_context *ctx, void *udata)
{
    Conversion *c = udata;
    c->ok = get_value(c->s, ctx, duk_get_top_index(ctx), c->t, c->out, c->why, c->whyn);
    return 0;
}

/* Types whose Value owns no memory: nothing to lose when a conversion
 * or push throws, so they need no protected call (the common, fast case). */
static bool holds_nothing(ValueType t)
{
    return t != VT_SFString && t != VT_SFImage && !value_type_is_mf(t);
}

/* protect: even for a type that holds nothing (the caller holds other
 * values a throw would lose). */
static bool convert_as(JsScript *s, duk_context *ctx, duk_idx_t idx, ValueType t, Value *out, char *why, size_t whyn,
                       bool protect)
{
    Conversion c = { s, t, out, why, whyn, false };
    *why = '\0';
    if (holds_nothing(t) && !protect)
        return get_value(s, ctx, idx, t, out, why, whyn);
    value_init(out, t);
    duk_dup(ctx, idx);
    if (duk_safe_call(ctx, convert_job, &c, 1, 1) != DUK_EXEC_SUCCESS) {
        value_free(out);
        value_init(out, t);
        snprintf(why, whyn, "%s", s->e->timed_out ? "timed out" : duk_safe_to_string(ctx, -1));
        c.ok = false;
    }
    duk_pop(ctx);
    return c.ok;
}

static bool convert(JsScript *s, duk_context *ctx, duk_idx_t idx, ValueType t, Value *out, char *why, size_t whyn)
{
    return convert_as(s, ctx, idx, t, out, why, whyn, false);
}

/* Pushes v in a protected call, so that v can be freed if that throws
 * (the memory cap); then the error is thrown on. */
static duk_ret_t push_job(duk_context *ctx, void *udata)
{
    void **a = udata;
    push_value(a[0], ctx, a[1]);
    return 1;
}

static void push_then_free(JsScript *s, duk_context *ctx, Value *v)
{
    if (holds_nothing(v->type)) {
        push_value(s, ctx, v);
        return;
    }
    void *a[2] = { s, v };
    int rc = duk_safe_call(ctx, push_job, a, 0, 1);
    value_free(v);
    if (rc != DUK_EXEC_SUCCESS)
        (void)duk_throw(ctx);
}

/* ---- Natives ---- */

/* The script whose call runs (natives run only inside calls). */
static JsScript *current(duk_context *ctx)
{
    JsScript *s = engine_of(ctx)->current;
    if (!s)
        (void)duk_error(ctx, DUK_ERR_ERROR, "no Script is running");
    return s;
}

/* Throws after the C side has let go of what it held. */
static duk_ret_t throw_type(duk_context *ctx, const char *what, const char *why)
{
    return duk_type_error(ctx, "%s: %s", what, why);
}

/* The script a slot accessor belongs to, found by the number the
 * accessor carries, whoever calls it (a script's function may be called
 * by another's code); gone scripts throw. */
static JsScript *accessor_script(duk_context *ctx)
{
    JsEngine *e = engine_of(ctx);
    duk_push_current_function(ctx);
    get_key(ctx, -1, "\xff" "script");
    duk_uint_t id = duk_to_uint(ctx, -1);
    duk_pop_2(ctx);
    JsScript *s = id < e->nscripts ? e->scripts[id] : NULL;
    if (!s)
        (void)duk_error(ctx, DUK_ERR_ERROR, "the Script of this field has left the world");
    return s;
}

static duk_ret_t slot_get(duk_context *ctx)
{
    JsScript *s = accessor_script(ctx);
    duk_push_heapptr(ctx, s->slots);
    duk_get_prop_index(ctx, -1, (duk_uarridx_t)duk_get_current_magic(ctx));
    return 1;
}

static duk_ret_t slot_set(duk_context *ctx)
{
    JsScript *s = accessor_script(ctx);
    int slot = duk_get_current_magic(ctx);
    Value v;
    char why[300];
    if (!convert(s, ctx, 0, s->slot_types[slot], &v, why, sizeof why)) {
        char what[300];
        snprintf(what, sizeof what, "cannot assign to %s '%s'", value_type_name(s->slot_types[slot]),
                 s->slot_names[slot]);
        return throw_type(ctx, what, why);
    }
    duk_push_heapptr(ctx, s->slots);
    push_then_free(s, ctx, &v); /* a copy of its own (C.6.2) */
    duk_put_prop_index(ctx, -2, (duk_uarridx_t)slot);
    s->assigned[slot] = true;
    return 0;
}

static Node *node_arg(JsScript *s, duk_context *ctx)
{
    Node *n = s->hooks->node_of(s->user, (uint32_t)duk_to_number(ctx, 0));
    if (!n)
        (void)duk_error(ctx, DUK_ERR_ERROR, "the node is no longer in the world");
    return n;
}

static duk_ret_t node_get(duk_context *ctx)
{
    JsScript *s = current(ctx);
    Node *n = node_arg(s, ctx);
    ValueType type;
    int f = s->hooks->node_field(s->user, n, duk_safe_to_string(ctx, 1), false, &type);
    if (f < 0)
        return 0; /* undefined, as for any property an object lacks */
    push_value(s, ctx, s->hooks->node_read(s->user, n, f));
    return 1;
}

static duk_ret_t node_set(duk_context *ctx)
{
    JsScript *s = current(ctx);
    Node *n = node_arg(s, ctx);
    const char *name = duk_safe_to_string(ctx, 1);
    ValueType type;
    int f = s->hooks->node_field(s->user, n, name, true, &type);
    if (f < 0)
        return duk_type_error(ctx, "the node has no eventIn '%s'", name);
    Value v;
    char why[300];
    if (!convert(s, ctx, 2, type, &v, why, sizeof why)) {
        char what[300];
        snprintf(what, sizeof what, "cannot send to %s eventIn '%s'", value_type_name(type), name);
        return throw_type(ctx, what, why);
    }
    s->hooks->node_write(s->user, n, f, &v);
    value_free(&v);
    duk_push_true(ctx);
    return 1;
}

static duk_ret_t node_string(duk_context *ctx)
{
    JsScript *s = current(ctx);
    char *text = s->hooks->node_text(s->user, node_arg(s, ctx));
    if (!text)
        return duk_error(ctx, DUK_ERR_RANGE_ERROR, "out of memory");
    duk_push_string(ctx, text);
    free(text);
    return 1;
}

/* Table C.1's argument and result types: s SFString, N SFNode, M MFNode,
 * U MFString; the result: the same letters, F SFFloat, '-' none. */
static const struct { const char *name, *args; char result; } browser_calls[JS_BROWSER_CALLS] = {
    [JS_GET_NAME] = { "getName", "", 's' },
    [JS_GET_VERSION] = { "getVersion", "", 's' },
    [JS_GET_CURRENT_SPEED] = { "getCurrentSpeed", "", 'F' },
    [JS_GET_CURRENT_FRAME_RATE] = { "getCurrentFrameRate", "", 'F' },
    [JS_GET_WORLD_URL] = { "getWorldURL", "", 's' },
    [JS_REPLACE_WORLD] = { "replaceWorld", "M", '-' },
    [JS_CREATE_VRML_FROM_STRING] = { "createVrmlFromString", "s", 'M' },
    [JS_CREATE_VRML_FROM_URL] = { "createVrmlFromURL", "UNs", '-' },
    [JS_ADD_ROUTE] = { "addRoute", "NsNs", '-' },
    [JS_DELETE_ROUTE] = { "deleteRoute", "NsNs", '-' },
    [JS_LOAD_URL] = { "loadURL", "UU", '-' },
    [JS_SET_DESCRIPTION] = { "setDescription", "s", '-' },
    [JS_CREATE_NODE] = { "SFNode", "s", 'N' },
};

static ValueType letter_type(char c)
{
    return c == 's' ? VT_SFString : c == 'N' ? VT_SFNode : c == 'M' ? VT_MFNode : c == 'U' ? VT_MFString : VT_SFFloat;
}

static duk_ret_t browser_call(duk_context *ctx)
{
    JsScript *s = current(ctx);
    int call = duk_get_current_magic(ctx);
    const char *sig = browser_calls[call].args;
    int n = (int)strlen(sig);
    Value args[4], result;
    char why[300] = "";
    int got = 0;
    bool ok = true;
    if (duk_get_top(ctx) < n) {
        snprintf(why, sizeof why, "needs %d argument%s", n, n == 1 ? "" : "s");
        ok = false;
    }
    for (; ok && got < n; got++) {
        char what[240];
        if (!convert_as(s, ctx, got, letter_type(sig[got]), &args[got], what, sizeof what, got > 0)) {
            snprintf(why, sizeof why, "argument %d: %s", got + 1, what);
            ok = false;
            break;
        }
    }
    char rc = browser_calls[call].result;
    value_init(&result, rc == '-' ? VT_SFBool : letter_type(rc));
    if (ok)
        ok = s->hooks->browser(s->user, (JsBrowserCall)call, args, &result, why, sizeof why);
    for (int k = 0; k < got; k++)
        value_free(&args[k]);
    if (!ok) {
        value_free(&result);
        return duk_error(ctx, DUK_ERR_ERROR, "Browser.%s: %s", browser_calls[call].name, why);
    }
    if (rc == '-') {
        value_free(&result);
        return 0;
    }
    if (call == JS_CREATE_NODE) {
        duk_push_number(ctx, result.u.node ? (double)s->hooks->handle_of(s->user, result.u.node) : -1.0);
        value_free(&result);
        return 1;
    }
    push_then_free(s, ctx, &result);
    return 1;
}

static duk_ret_t print_call(duk_context *ctx)
{
    JsScript *s = current(ctx);
    duk_idx_t n = duk_get_top(ctx);
    for (duk_idx_t k = 0; k < n; k++)
        duk_safe_to_string(ctx, k);
    duk_push_string(ctx, " ");
    duk_insert(ctx, 0);
    duk_join(ctx, n);
    s->hooks->print(s->user, duk_get_string(ctx, -1));
    return 0;
}

/* xorshift64*: Math.random from the script's own seed */
static duk_ret_t random_call(duk_context *ctx)
{
    JsScript *s = current(ctx);
    uint64_t x = s->rng;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    s->rng = x;
    duk_push_number(ctx, (double)((x * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0));
    return 1;
}

/* ---- Engine and scripts ---- */

static void put_native(duk_context *ctx, duk_idx_t obj, const char *name, duk_c_function fn, duk_idx_t nargs,
                       int magic)
{
    obj = duk_require_normalize_index(ctx, obj); /* before the push moves -1 */
    duk_push_c_function(ctx, fn, nargs);
    duk_set_magic(ctx, -1, magic);
    duk_put_prop_string(ctx, obj, name);
}

/* The shared global: natives, Browser, then the objects. */
static duk_ret_t setup_shared(duk_context *ctx, void *udata)
{
    JsEngine *e = udata;
    duk_push_global_object(ctx);
    duk_idx_t g = duk_get_top_index(ctx);
    put_native(ctx, g, "__vrml_node_get", node_get, 2, 0);
    put_native(ctx, g, "__vrml_node_set", node_set, 3, 0);
    put_native(ctx, g, "__vrml_node_string", node_string, 1, 0);
    put_native(ctx, g, "__vrml_node_create", browser_call, 1, JS_CREATE_NODE);
    put_native(ctx, g, "print", print_call, DUK_VARARGS, 0);
    put_native(ctx, g, "alert", print_call, DUK_VARARGS, 0);
    duk_idx_t b = duk_push_object(ctx);
    for (int k = 0; k < JS_CREATE_NODE; k++)
        put_native(ctx, b, browser_calls[k].name, browser_call, DUK_VARARGS, k);
    /* the spelling of C.7's own example, and of many worlds */
    put_native(ctx, b, "createVRMLFromString", browser_call, DUK_VARARGS, JS_CREATE_VRML_FROM_STRING);
    put_native(ctx, b, "createVRMLFromURL", browser_call, DUK_VARARGS, JS_CREATE_VRML_FROM_URL);
    put_native(ctx, b, "print", print_call, DUK_VARARGS, 0);
    duk_put_prop_string(ctx, g, "Browser");
    duk_del_prop_string(ctx, g, "Duktape"); /* its gc() and fin() reach outside a call */
    duk_push_string(ctx, "vrml_objects.js");
    duk_compile_lstring_filename(ctx, 0, vrml_objects_js, vrml_objects_js_size);
    duk_call(ctx, 0);
    duk_pop(ctx);
    /* what every Script shares stays as it is: one Script cannot replace
     * Browser or print for the others, nor change the Annex C objects
     * (C makes SF objects from their prototypes) */
    static const char seal[] =
        "(function (g) {\n"
        "  Object.getOwnPropertyNames(g).forEach(function (n) {\n"
        "    var v = g[n];\n"
        "    var ours = n === 'Browser' || n === 'print' || n === 'alert' || n === 'TRUE' || n === 'FALSE' ||\n"
        "               n.indexOf('__vrml_') === 0 || /^(SF|MF)[A-Z]/.test(n) || n === 'VrmlMatrix';\n"
        "    if (!ours) return;\n"
        "    if (typeof v === 'function' && v.prototype) Object.freeze(v.prototype);\n"
        "    if (v !== null && (typeof v === 'function' || typeof v === 'object')) Object.freeze(v);\n"
        "    Object.defineProperty(g, n, { value: v, writable: false, configurable: false });\n"
        "  });\n"
        "})(this);\n";
    duk_push_string(ctx, "seal");
    duk_compile_lstring_filename(ctx, 0, seal, sizeof seal - 1);
    duk_call(ctx, 0);
    duk_pop(ctx);
    static const ValueType protos[] = { VT_SFColor, VT_SFRotation, VT_SFVec2f, VT_SFVec3f, VT_SFImage };
    duk_push_array(ctx); /* kept here whatever a script's code replaces */
    for (size_t k = 0; k < sizeof protos / sizeof *protos; k++) {
        duk_get_prop_string(ctx, g, value_type_name(protos[k]));
        duk_get_prop_string(ctx, -1, "prototype");
        e->protos[protos[k]] = duk_get_heapptr(ctx, -1);
        duk_put_prop_index(ctx, -3, (duk_uarridx_t)k);
        duk_pop(ctx);
    }
    duk_get_prop_string(ctx, g, "__vrml_mf");
    e->make_mf = duk_get_heapptr(ctx, -1);
    duk_put_prop_index(ctx, -2, 100);
    duk_get_prop_string(ctx, g, "__vrml_node");
    e->make_node = duk_get_heapptr(ctx, -1);
    duk_put_prop_index(ctx, -2, 101);
    duk_put_prop_string(ctx, g, "\xff" "kept");
    for (size_t k = 0; k < sizeof protos / sizeof *protos; k++)
        if (!e->protos[protos[k]] || !duk_is_object(ctx, -1))
            return duk_error(ctx, DUK_ERR_ERROR, "vrml_objects.js lacks a constructor");
    if (!e->make_mf || !e->make_node)
        return duk_error(ctx, DUK_ERR_ERROR, "vrml_objects.js lacks __vrml_mf or __vrml_node");
    return 0;
}

JsEngine *js_engine_new(const JsLimits *limits)
{
    JsEngine *e = calloc(1, sizeof *e);
    if (!e)
        return NULL;
    e->limits = *limits;
    e->limits.memory = SIZE_MAX; /* the shared objects are ours */
    e->ctx = duk_create_heap(heap_alloc, heap_realloc, heap_free, e, heap_fatal);
    if (!e->ctx) {
        free(e);
        return NULL;
    }
    if (duk_safe_call(e->ctx, setup_shared, e, 0, 1) != DUK_EXEC_SUCCESS) {
        fprintf(stderr, "vrml: vrml_objects.js: %s\n", duk_safe_to_string(e->ctx, -1));
        js_engine_free(e);
        return NULL;
    }
    duk_pop(e->ctx);
    e->limits.memory = limits->memory;
    return e;
}

void js_engine_free(JsEngine *e)
{
    if (!e)
        return;
    if (e->ctx)
        duk_destroy_heap(e->ctx);
    free(e->scripts);
    free(e);
}

void js_engine_set_limits(JsEngine *e, double timeout, size_t memory)
{
    e->limits.timeout = timeout;
    e->limits.memory = memory;
}

size_t js_engine_memory(const JsEngine *e) { return e->used; }

/* The new thread's own global object, inheriting the shared one, with
 * its own Math (for its own Math.random) and its slots. */
static duk_ret_t setup_script(duk_context *ctx, void *udata)
{
    JsScript *s = udata;
    duk_push_object(ctx);
    duk_idx_t g = duk_get_top_index(ctx);
    duk_push_global_object(ctx); /* still the shared one */
    duk_get_prop_string(ctx, -1, "Math");
    duk_push_object(ctx);
    duk_insert(ctx, -2);
    duk_set_prototype(ctx, -2); /* its Math inherits the shared Math */
    put_native(ctx, -1, "random", random_call, 0, 0);
    duk_put_prop_string(ctx, g, "Math");
    duk_set_prototype(ctx, g); /* its global inherits the shared one */
    duk_push_array(ctx);
    s->slots = duk_get_heapptr(ctx, -1);
    duk_put_prop_string(ctx, g, "\xff" "slots"); /* kept alive by the global */
    duk_set_global_object(ctx);
    return 0;
}

/* The line of the error in the source named `name`: its innermost frame
 * there (a native's error points into C first), or a SyntaxError's
 * "(line N)", which is then cut off the message. */
static int error_line(duk_context *ctx, duk_idx_t error, const char *name, char *message)
{
    size_t n = strlen(message);
    const char *tail = n ? strrchr(message, '(') : NULL;
    int line = 0;
    if (tail && sscanf(tail, "(line %d)", &line) == 1 && message[n - 1] == ')') {
        message[tail - message > 0 ? tail - message - 1 : 0] = '\0';
        return line;
    }
    if (!name || !duk_is_error(ctx, error))
        return 0;
    duk_get_prop_string(ctx, error, "stack");
    const char *stack = duk_is_string(ctx, -1) ? duk_get_string(ctx, -1) : "";
    char key[320];
    snprintf(key, sizeof key, "(%s:", name);
    const char *at = strstr(stack, key);
    if (at)
        line = atoi(at + strlen(key));
    duk_pop(ctx);
    return line;
}

typedef struct {
    JsEngine *e;
    const char *name;
    JsError *err;
    size_t cap;                /* the memory cap (raised while describing) */
} Description;

/* The error (the argument): its text and line, in a protected call of
 * its own, since its toString or stack may be a getter the script wrote. */
static duk_ret_t describe_job(duk_context *ctx, void *udata)
{
    Description *d = udata;
    JsEngine *e = d->e;
    JsError *err = d->err;
    duk_idx_t error = duk_get_top_index(ctx); /* the argument */
    duk_dup(ctx, error);
    const char *text = duk_safe_to_string(ctx, -1);
    /* the cap is ours only when Duktape's allocation failed in this call */
    bool cap = e->over_memory && (strstr(text, "alloc failed") || strstr(text, "error in error handling"));
    if (e->timed_out)
        snprintf(err->message, sizeof err->message, "ran longer than %g s and was stopped", e->limits.timeout);
    else if (cap)
        snprintf(err->message, sizeof err->message, "the scripts' memory cap (%zu MB) was reached", d->cap >> 20);
    else
        snprintf(err->message, sizeof err->message, "%s", text);
    duk_pop(ctx);
    err->line = error_line(ctx, error, d->name, err->message);
    return 0;
}

static void error_from(duk_context *ctx, JsEngine *e, const char *name, JsError *err)
{
    size_t cap = e->limits.memory;
    Description d = { e, name, err, cap };
    snprintf(err->message, sizeof err->message, "an error that could not be described");
    err->line = 0;
    e->limits.memory = cap > SIZE_MAX - (1u << 20) ? SIZE_MAX : cap + (1u << 20); /* room to describe it */
    duk_dup(ctx, -1);
    duk_safe_call(ctx, describe_job, &d, 1, 1);
    duk_pop(ctx);
    e->limits.memory = cap;
}

/* Runs fn in the script's thread, protected, with the timeout armed. */
static bool run(JsScript *s, duk_safe_call_function fn, void *udata, JsError *err)
{
    JsEngine *e = s->e;
    JsScript *outer = e->current;
    bool outermost = e->deadline == 0;
    if (outermost) {
        e->deadline = monotonic() + e->limits.timeout;
        e->timed_out = e->over_memory = false;
    }
    e->current = s;
    duk_context *ctx = s->ctx;
    duk_idx_t top = duk_get_top(ctx);
    bool ok = duk_safe_call(ctx, fn, udata, 0, 1) == DUK_EXEC_SUCCESS;
    if (!ok && err)
        error_from(ctx, e, s->name, err);
    duk_set_top(ctx, top);
    e->current = outer;
    if (outermost)
        e->deadline = 0;
    return ok;
}

/* The script's thread, kept in the heap stash under its own index. */
static duk_ret_t new_thread(duk_context *main, void *udata)
{
    JsScript *s = udata;
    duk_push_heap_stash(main);
    duk_push_thread(main);
    s->ctx = duk_get_context(main, -1);
    duk_put_prop_index(main, -2, s->stash_index);
    return 0;
}

JsScript *js_script_new(JsEngine *e, const JsHooks *hooks, void *user, JsError *err)
{
    JsScript *s = calloc(1, sizeof *s);
    if (!s) {
        snprintf(err->message, sizeof err->message, "out of memory");
        return NULL;
    }
    s->e = e;
    s->hooks = hooks;
    s->user = user;
    s->rng = 0x9E3779B97F4A7C15ULL;
    if (!GROW(e->scripts, e->scripts_cap, e->nscripts + 1, 16)) {
        snprintf(err->message, sizeof err->message, "out of memory");
        free(s);
        return NULL;
    }
    s->stash_index = (unsigned)e->nscripts;
    e->scripts[e->nscripts++] = s;
    if (duk_safe_call(e->ctx, new_thread, s, 0, 1) != DUK_EXEC_SUCCESS) {
        error_from(e->ctx, e, NULL, err);
        duk_pop(e->ctx);
        e->scripts[s->stash_index] = NULL;
        free(s);
        return NULL;
    }
    duk_pop(e->ctx);
    if (!run(s, setup_script, s, err)) {
        js_script_free(s);
        return NULL;
    }
    return s;
}

static void drop_read(JsScript *s)
{
    for (int k = 0; k < s->nslots; k++)
        if (s->have[k]) {
            value_free(&s->out[k]);
            s->have[k] = false;
        }
}

void js_script_free(JsScript *s)
{
    if (!s)
        return;
    s->e->scripts[s->stash_index] = NULL;
    duk_context *main = s->e->ctx;
    duk_push_heap_stash(main);
    duk_del_prop_index(main, -1, s->stash_index);
    duk_pop(main);
    drop_read(s);
    for (int k = 0; k < s->nslots; k++)
        free(s->slot_names[k]);
    free(s->slot_names);
    free(s->watch);
    free(s->out);
    free(s->have);
    free(s->slot_types);
    free(s->assigned);
    free(s->name);
    free(s);
}

void js_script_seed(JsScript *s, uint64_t seed) { s->rng = seed ? seed : 0x9E3779B97F4A7C15ULL; }

typedef struct {
    JsScript *s;
    int slot;
    const Value *v;
    Value *out;
    const char *name;
    const char *source;
    size_t size;
    double t;
    bool found;
    char why[300];
} Job;

static duk_ret_t declare_job(duk_context *ctx, void *udata)
{
    Job *j = udata;
    JsScript *s = j->s;
    duk_push_global_object(ctx);
    duk_push_string(ctx, j->name);
    duk_push_c_function(ctx, slot_get, 0);
    duk_set_magic(ctx, -1, j->slot);
    duk_push_uint(ctx, s->stash_index);
    put_key(ctx, -2, "\xff" "script");
    duk_push_c_function(ctx, slot_set, 1);
    duk_set_magic(ctx, -1, j->slot);
    duk_push_uint(ctx, s->stash_index);
    put_key(ctx, -2, "\xff" "script");
    duk_def_prop(ctx, -4, DUK_DEFPROP_HAVE_GETTER | DUK_DEFPROP_HAVE_SETTER | DUK_DEFPROP_SET_ENUMERABLE |
                            DUK_DEFPROP_CLEAR_CONFIGURABLE | DUK_DEFPROP_FORCE);
    duk_push_heapptr(ctx, s->slots);
    push_value(s, ctx, j->v);
    duk_put_prop_index(ctx, -2, (duk_uarridx_t)j->slot);
    return 0;
}

static bool grow_slots(JsScript *s)
{
    int cap = s->slot_cap ? s->slot_cap * 2 : 8;
#define GROW_SLOTS(a)                                        \
    do {                                                     \
        void *p = realloc(s->a, (size_t)cap * sizeof *s->a); \
        if (!p)                                              \
            return false;                                    \
        s->a = p;                                            \
    } while (0)
    GROW_SLOTS(slot_types);
    GROW_SLOTS(slot_names);
    GROW_SLOTS(assigned);
    GROW_SLOTS(watch);
    GROW_SLOTS(out);
    GROW_SLOTS(have);
#undef GROW_SLOTS
    s->slot_cap = cap;
    return true;
}

int js_script_declare(JsScript *s, const char *name, ValueType type, const Value *v, bool watch)
{
    if (s->nslots == s->slot_cap && !grow_slots(s))
        return -1;
    int slot = s->nslots;
    if (!(s->slot_names[slot] = str_dup(name)))
        return -1;
    s->slot_types[slot] = type;
    s->assigned[slot] = s->have[slot] = false;
    s->watch[slot] = watch;
    s->nslots++;
    Job j = { .s = s, .slot = slot, .v = v, .name = name };
    if (!run(s, declare_job, &j, NULL)) {
        free(s->slot_names[slot]);
        s->nslots--;
        return -1;
    }
    return slot;
}

static duk_ret_t compile_job(duk_context *ctx, void *udata)
{
    Job *j = udata;
    duk_push_string(ctx, j->name);
    duk_compile_lstring_filename(ctx, 0, j->source, j->size);
    duk_call(ctx, 0);
    return 0;
}

bool js_script_compile(JsScript *s, const char *source, size_t size, const char *name, JsError *err)
{
    free(s->name);
    s->name = str_dup(name);
    Job j = { .s = s, .source = source, .size = size, .name = name };
    return run(s, compile_job, &j, err);
}

static duk_ret_t has_job(duk_context *ctx, void *udata)
{
    Job *j = udata;
    j->found = duk_get_global_string(ctx, j->name) && duk_is_function(ctx, -1);
    return 0;
}

bool js_script_has_function(JsScript *s, const char *name)
{
    Job j = { .s = s, .name = name };
    return run(s, has_job, &j, NULL) && j.found;
}

static duk_ret_t call_job(duk_context *ctx, void *udata)
{
    Job *j = udata;
    if (!duk_get_global_string(ctx, j->name) || !duk_is_function(ctx, -1))
        return 0;
    j->found = true;
    if (j->v) {
        push_value(j->s, ctx, j->v);
        duk_push_number(ctx, j->t);
        duk_call(ctx, 2);
    } else {
        duk_call(ctx, 0);
    }
    /* what the binding will read (js_script_slot), read now, in this
     * same protected call */
    JsScript *s = j->s;
    duk_push_heapptr(ctx, s->slots);
    for (int k = 0; k < s->nslots; k++) {
        if (!s->assigned[k] && !s->watch[k])
            continue;
        duk_get_prop_index(ctx, -1, (duk_uarridx_t)k);
        s->have[k] = convert(s, ctx, -1, s->slot_types[k], &s->out[k], j->why, sizeof j->why);
        if (!s->have[k])
            value_free(&s->out[k]);
        duk_pop(ctx);
    }
    return 0;
}

JsStatus js_script_call(JsScript *s, const char *name, const Value *value, double timestamp, JsError *err)
{
    Job j = { .s = s, .name = name, .v = value, .t = timestamp };
    if (!run(s, call_job, &j, err))
        return JS_FAILED;
    return j.found ? JS_OK : JS_NO_FUNCTION;
}

static duk_ret_t slot_job(duk_context *ctx, void *udata)
{
    Job *j = udata;
    duk_push_heapptr(ctx, j->s->slots);
    duk_get_prop_index(ctx, -1, (duk_uarridx_t)j->slot);
    j->found = convert(j->s, ctx, -1, j->s->slot_types[j->slot], j->out, j->why, sizeof j->why);
    return 0;
}

bool js_script_slot(JsScript *s, int slot, Value *out)
{
    if (s->have[slot]) {
        *out = s->out[slot];
        s->have[slot] = false;
        return true;
    }
    Job j = { .s = s, .slot = slot, .out = out };
    return run(s, slot_job, &j, NULL) && j.found;
}

bool js_script_assigned(const JsScript *s, int slot) { return s->assigned[slot]; }

void js_script_clear_assigned(JsScript *s)
{
    for (int k = 0; k < s->nslots; k++)
        s->assigned[k] = false;
    drop_read(s);
}

static duk_ret_t set_slot_job(duk_context *ctx, void *udata)
{
    Job *j = udata;
    duk_push_heapptr(ctx, j->s->slots);
    push_value(j->s, ctx, j->v);
    duk_put_prop_index(ctx, -2, (duk_uarridx_t)j->slot);
    return 0;
}

bool js_script_set_slot(JsScript *s, int slot, const Value *v)
{
    Job j = { .s = s, .slot = slot, .v = v };
    return run(s, set_slot_job, &j, NULL);
}

static duk_ret_t check_job(duk_context *ctx, void *udata)
{
    Job *j = udata;
    duk_push_string(ctx, j->name);
    duk_compile_lstring_filename(ctx, 0, j->source, j->size);
    return 0;
}

bool js_engine_check(JsEngine *e, const char *source, size_t size, const char *name, JsError *err)
{
    Job j = { .source = source, .size = size, .name = name };
    duk_context *ctx = e->ctx;
    e->deadline = monotonic() + e->limits.timeout;
    e->timed_out = e->over_memory = false;
    bool ok = duk_safe_call(ctx, check_job, &j, 0, 1) == DUK_EXEC_SUCCESS;
    if (!ok)
        error_from(ctx, e, name, err);
    duk_pop(ctx);
    e->deadline = 0;
    return ok;
}

typedef struct {
    const bool *gone;
    size_t count;
} Forget;

static duk_ret_t forget_job(duk_context *ctx, void *udata)
{
    Forget *f = udata;
    duk_get_global_string(ctx, "__vrml_node_forget");
    duk_idx_t fn = duk_get_top_index(ctx);
    for (size_t k = 0; k < f->count; k++) {
        if (!f->gone[k])
            continue;
        duk_dup(ctx, fn);
        duk_push_number(ctx, (double)k);
        duk_call(ctx, 1);
        duk_pop(ctx);
    }
    return 0;
}

void js_engine_forget_nodes(JsEngine *e, const bool *gone, size_t count)
{
    Forget f = { gone, count };
    duk_safe_call(e->ctx, forget_job, &f, 0, 1);
    duk_pop(e->ctx);
}
