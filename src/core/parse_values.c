/* Field values in VRML syntax (spec 5, A.4). The MF number loops are the
 * hot path of big worlds: they scan numbers straight from the lexer's
 * buffer into a growing array. */
#include "parser_internal.h"
#include "alloc.h"

#include "number_scan.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

const char *node_kind_description(unsigned allowed)
{
    switch (allowed) {
    case NK_CHILD: return "a children node";
    case NK_GEOMETRY: return "a geometry node";
    case NK_APPEARANCE: return "an Appearance node";
    case NK_MATERIAL: return "a Material node";
    case NK_TEXTURE: return "a texture node";
    case NK_TEXTURE_TRANSFORM: return "a TextureTransform node";
    case NK_COORDINATE: return "a Coordinate node";
    case NK_COLOR: return "a Color node";
    case NK_NORMAL: return "a Normal node";
    case NK_TEXCOORD: return "a TextureCoordinate node";
    case NK_FONTSTYLE: return "a FontStyle node";
    case NK_SOUND_SOURCE: return "an AudioClip or MovieTexture node";
    default: return "a node of another kind";
    }
}

/* A growing array of fixed-size elements. */
typedef struct {
    char *data;
    size_t count, cap, elem;
} Growing;

static bool grow_one(Growing *g)
{
    return grow_to(&g->data, &g->cap, g->count + 1, g->elem, 16);
}

/* Hands the array to an MF value, shrunk to its size. */
static void finish(Growing *g, Value *v)
{
    if (g->count && g->count < g->cap) {
        char *d = realloc(g->data, g->count * g->elem);
        if (d)
            g->data = d;
    }
    if (!g->count) {
        free(g->data);
        g->data = NULL;
    }
    v->u.mf.count = g->count;
    v->u.mf.data = g->data;
}

static bool oom(Parser *P)
{
    int line, col;
    lex_position(&P->lx, &line, &col);
    parse_error(P, line, col, "out of memory");
    return false;
}

/* 5.8: the axis is a normalised vector; say so once per value. */
static void check_axis(Parser *P, const float *r, int line, int col, bool *warned)
{
    double len = sqrt((double)r[0] * r[0] + (double)r[1] * r[1] + (double)r[2] * r[2]);
    if (!*warned && fabs(len - 1.0) > 1e-3) {
        parse_warning(P, line, col, "rotation axis should be a normalized vector");
        *warned = true;
    }
}

static bool parse_sfbool(Parser *P, bool *out)
{
    Token t;
    if (!lex_next(&P->lx, &t))
        return false;
    if (t.kind == TK_ID && strcmp(t.text, "TRUE") == 0) {
        *out = true;
        return true;
    }
    if (t.kind == TK_ID && strcmp(t.text, "FALSE") == 0) {
        *out = false;
        return true;
    }
    char found[128];
    lex_describe(&t, found, sizeof found);
    parse_error(P, t.line, t.col, "expected TRUE or FALSE, found %s", found);
    return false;
}

static bool parse_sfstring(Parser *P, char **out)
{
    Token t;
    if (!lex_next(&P->lx, &t))
        return false;
    if (t.kind != TK_STRING) {
        char found[128];
        lex_describe(&t, found, sizeof found);
        parse_error(P, t.line, t.col, "expected a string, found %s", found);
        return false;
    }
    *out = malloc(t.len + 1);
    if (!*out)
        return oom(P);
    memcpy(*out, t.text, t.len + 1);
    return true;
}

/* 5.5 SFImage: width height components, then width*height pixels. */
static bool parse_sfimage(Parser *P, Image *img)
{
    int line, col;
    lex_peek(&P->lx);
    lex_position(&P->lx, &line, &col);
    int32_t w, h, c;
    if (!lex_int32(&P->lx, &w, "the SFImage width") ||
        !lex_int32(&P->lx, &h, "the SFImage height") ||
        !lex_int32(&P->lx, &c, "the SFImage component count"))
        return false;
    if (w < 0 || h < 0 || c < 0 || c > 4) {
        parse_error(P, line, col, "SFImage %d x %d with %d components: sizes must be >= 0 and components 0-4", w, h, c);
        return false;
    }
    Growing g = { NULL, 0, 0, sizeof(uint32_t) };
    size_t n = (size_t)w * (size_t)h;
    /* pixels are read one by one, so a huge size in a short file costs
     * nothing before the missing pixels are reported */
    for (size_t k = 0; k < n; k++) {
        int32_t px;
        if (!lex_int32(&P->lx, &px, "an SFImage pixel")) {
            free(g.data);
            return false;
        }
        if (!grow_one(&g)) {
            free(g.data);
            return oom(P);
        }
        memcpy(g.data + g.count++ * sizeof px, &px, sizeof px);
    }
    img->width = w;
    img->height = h;
    img->components = c;
    img->pixels = (uint32_t *)(void *)g.data;
    return true;
}

static bool check_kind(Parser *P, Node *n, unsigned allowed, const char *where, int line, int col)
{
    if (!n || allowed == NK_ANY || (node_kinds(n) & allowed))
        return true;
    parse_warning(P, line, col, "%s node is not allowed in %s (expected %s)",
                  n->type->name, where, node_kind_description(allowed));
    return true;
}

static bool parse_sfnode(Parser *P, Node **out, unsigned allowed, const char *where)
{
    Token t;
    if (!lex_next(&P->lx, &t))
        return false;
    if (t.kind == TK_ID && strcmp(t.text, "NULL") == 0) {
        *out = NULL;
        return true;
    }
    if (t.kind != TK_ID) {
        char found[128];
        lex_describe(&t, found, sizeof found);
        parse_error(P, t.line, t.col, "expected a node or NULL for %s, found %s", where, found);
        return false;
    }
    int line = t.line, col = t.col;
    return parse_node_statement(P, &t, out) && check_kind(P, *out, allowed, where, line, col);
}

/* The element types of MF values of numbers, and the words for them in
 * "expected ..." messages. */
static bool is_number_type(ValueType et)
{
    switch (et) {
    case VT_SFInt32: case VT_SFTime: case VT_SFFloat: case VT_SFColor:
    case VT_SFRotation: case VT_SFVec2f: case VT_SFVec3f:
        return true;
    default:
        return false;
    }
}

static const char *number_what(ValueType et)
{
    switch (et) {
    case VT_SFInt32: return "an integer (SFInt32)";
    case VT_SFTime: return "a number (SFTime)";
    case VT_SFFloat: return "a number (SFFloat)";
    case VT_SFColor: return "a number (SFColor)";
    case VT_SFRotation: return "a number (SFRotation)";
    case VT_SFVec2f: return "a number (SFVec2f)";
    default: return "a number (SFVec3f)";
    }
}

/* One SF element of a non-node type into raw storage. */
static bool parse_element(Parser *P, ValueType et, void *dst, bool *warned_axis)
{
    switch (et) {
    case VT_SFBool: return parse_sfbool(P, dst);
    case VT_SFInt32: return lex_int32(&P->lx, dst, number_what(et));
    case VT_SFTime: return lex_double(&P->lx, dst, number_what(et));
    case VT_SFString: return parse_sfstring(P, dst);
    case VT_SFFloat: return lex_float(&P->lx, dst, number_what(et));
    case VT_SFVec2f: case VT_SFVec3f: case VT_SFColor: case VT_SFRotation: {
        float *f = dst;
        int line = 0, col = 0;
        if (et == VT_SFRotation) {
            lex_peek(&P->lx);
            lex_position(&P->lx, &line, &col);
        }
        const char *what = number_what(et);
        for (int k = 0; k < value_type_float_count(et); k++)
            if (!lex_float(&P->lx, &f[k], what))
                return false;
        if (et == VT_SFRotation)
            check_axis(P, f, line, col, warned_axis);
        return true;
    }
    default:
        return false;
    }
}

/* The blanks that separate numbers on one line. Line ends, comments and
 * the buffer's end are left to lex_peek, which keeps the line count. */
static void skip_blanks(Lexer *lx)
{
    const char *b = lx->buf;
    size_t pos = lx->pos, len = lx->len;
    while (pos < len && (b[pos] == ' ' || b[pos] == ',' || b[pos] == '\t'))
        pos++;
    lx->pos = pos;
}

/* Bytes that end a number the usual way: blanks, controls, ',' and ']'
 * are delimiters for the lexer, so a number followed by one is one
 * lex_float would accept. Any other byte goes to lex_float for the full
 * check. */
static bool ends_number(char c)
{
    return (unsigned char)c <= ' ' || c == ',' || c == ']';
}

/* One number, scanned in place when that is sure to give what the lexer
 * gives: with more than LEX_TOKEN_MAX bytes buffered lex_float scans the
 * very same bytes (it only reads more input when fewer are left), so the
 * value and the length agree. Otherwise, and for anything unusual (no
 * number, out of range, an odd byte after it), the lexer's function reads
 * it again from the same place and reports what is wrong as always. */
static bool number_at(Lexer *lx, ValueType et, void *dst, const char *what)
{
    skip_blanks(lx);
    size_t have = lx->len - lx->pos;
    if (have > LEX_TOKEN_MAX) {
        const char *p = lx->buf + lx->pos;
        NumStatus st = NUM_RANGE;
        size_t n;
        switch (et) {
        case VT_SFInt32: n = scan_int32(p, have, dst, &st); break;
        case VT_SFTime: n = scan_double(p, have, dst, &st); break;
        default: n = scan_float(p, have, dst, &st); break;
        }
        if (n > 0 && n < have && st == NUM_OK && ends_number(p[n])) {
            lx->pos += n;
            return true;
        }
    }
    switch (et) {
    case VT_SFInt32: return lex_int32(lx, dst, what);
    case VT_SFTime: return lex_double(lx, dst, what);
    default: return lex_float(lx, dst, what);
    }
}

/* The elements of a bracketed MF value of numbers, after the '[': the hot
 * loop of big worlds (coordinates, indices), one number_at per number
 * instead of a token and a dispatch on the type. Same checks and
 * messages as the general loop in parse_mf. */
static bool parse_mf_numbers(Parser *P, ValueType et, Growing *g)
{
    Lexer *lx = &P->lx;
    const char *what = number_what(et);
    int per = et == VT_SFInt32 || et == VT_SFTime ? 1 : value_type_float_count(et);
    size_t size = g->elem / (size_t)per;
    bool warned_axis = false;
    for (;;) {
        skip_blanks(lx);
        int c = lx->pos < lx->len ? (unsigned char)lx->buf[lx->pos] : -1;
        if (c < 0 || c == '\n' || c == '\r' || c == '#')
            c = lex_peek(lx);
        if (c == ']') {
            lx->pos++;
            return true;
        }
        if (c < 0) {
            if (!lx->failed)
                lex_error_expected(lx, "']'");
            return false;
        }
        if (!grow_one(g))
            return oom(P);
        char *dst = g->data + g->count * g->elem;
        int line = 0, col = 0;
        if (et == VT_SFRotation)
            lex_position(lx, &line, &col);
        for (int k = 0; k < per; k++)
            if (!number_at(lx, et, dst + (size_t)k * size, what))
                return false;
        if (et == VT_SFRotation)
            check_axis(P, (const float *)(void *)dst, line, col, &warned_axis);
        g->count++;
    }
}

static bool parse_mf(Parser *P, ValueType type, Value *v, unsigned allowed, const char *where)
{
    ValueType et = value_type_element(type);
    Growing g = { NULL, 0, 0, value_mf_element_size(type) };
    bool warned_axis = false;
    bool bracket = lex_peek(&P->lx) == '[';
    if (bracket) {
        Token t;
        lex_next(&P->lx, &t);
        if (is_number_type(et)) {
            if (!parse_mf_numbers(P, et, &g))
                goto fail;
            finish(&g, v);
            return true;
        }
    }
    for (;;) {
        if (bracket) {
            int c = lex_peek(&P->lx);
            if (c == ']') {
                Token t;
                lex_next(&P->lx, &t);
                break;
            }
            if (c < 0) {
                if (!P->lx.failed)
                    lex_error_expected(&P->lx, "']'");
                goto fail;
            }
        }
        if (!grow_one(&g)) {
            oom(P);
            goto fail;
        }
        void *dst = g.data + g.count * g.elem;
        bool ok;
        if (et == VT_SFNode) {
            Node *n = NULL;
            if (lex_peek_word(&P->lx, "NULL")) {
                int line, col;
                lex_position(&P->lx, &line, &col);
                parse_error(P, line, col, "NULL is not allowed in %s (an MFNode value holds nodes only)", where);
                goto fail;
            }
            ok = parse_sfnode(P, &n, allowed, where);
            memcpy(dst, &n, sizeof n);
        } else {
            ok = parse_element(P, et, dst, &warned_axis);
        }
        if (!ok)
            goto fail;
        g.count++;
        if (!bracket)
            break;
    }
    finish(&g, v);
    return true;
fail:
    if (et == VT_SFString)
        for (size_t k = 0; k < g.count; k++)
            free(((char **)(void *)g.data)[k]);
    free(g.data);
    return false;
}

bool parse_field_value(Parser *P, ValueType type, Value *v, unsigned allowed,
                       const char *where)
{
    value_free(v);
    if (P->nesting >= PARSE_MAX_NESTING) {
        int line, col;
        lex_position(&P->lx, &line, &col);
        parse_error(P, line, col, "nesting deeper than %d levels", PARSE_MAX_NESTING);
        return false;
    }
    P->nesting++;
    bool ok;
    bool warned_axis = false;
    if (value_type_is_mf(type))
        ok = parse_mf(P, type, v, allowed, where);
    else if (type == VT_SFNode)
        ok = parse_sfnode(P, &v->u.node, allowed, where);
    else if (type == VT_SFImage)
        ok = parse_sfimage(P, &v->u.img);
    else
        ok = parse_element(P, type, &v->u, &warned_axis);
    P->nesting--;
    if (!ok)
        value_init(v, type);
    return ok;
}
