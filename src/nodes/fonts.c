/* Fonts through fontconfig and FreeType (fonts.h). */
#include "fonts.h"

#include "glyph_shape.h"

#include "../core/alloc.h"

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct Font {
    char *file;
    int index;               /* the face in its file */
    bool embolden;           /* fontconfig's synthetic bold */
    bool slant;              /* its synthetic slant: matrix */
    FcMatrix matrix;
    FT_Face face;
    double units_per_em;
    char *family;
    Glyph **glyphs;          /* by glyph index: made when first asked for */
    size_t glyph_count;
};

/* A FontStyle's request and what it came to. */
typedef struct {
    char *key;
    Font *font;              /* NULL: none could be found */
    char *warning;           /* to tell once; NULL: nothing (or told) */
} Request;

/* Bounds on what hostile FontStyles cost: a fontconfig match each. */
#define FONTS_MAX_NAMES 16
#define FONTS_MAX_REQUESTS 256

struct Fonts {
    bool started, broken, told_broken;
    FcConfig *config;
    FT_Library library;
    Font **fonts;
    size_t nfonts, fonts_cap;
    Request *requests;
    size_t nrequests, requests_cap;
    uint64_t *warned;        /* node_keys fonts_first_warning has seen */
    size_t nwarned, warned_cap;
};

/* 6.20.2: the three families every browser has, and where they go */
static const struct {
    const char *name, *font, *generic;
} generic_families[] = {
    { "SERIF", "DejaVu Serif", "serif" },
    { "SANS", "DejaVu Sans", "sans-serif" },
    { "TYPEWRITER", "DejaVu Sans Mono", "monospace" },
};

Fonts *fonts_new(void) { return calloc(1, sizeof(Fonts)); }

static void glyph_free(Glyph *g)
{
    if (g) {
        free(g->points);
        free(g->triangles);
    }
    free(g);
}

static void font_free(Font *font)
{
    if (!font)
        return;
    for (size_t k = 0; k < font->glyph_count; k++)
        glyph_free(font->glyphs[k]);
    free(font->glyphs);
    if (font->face)
        FT_Done_Face(font->face);
    free(font->file);
    free(font->family);
    free(font);
}

void fonts_free(Fonts *f)
{
    if (!f)
        return;
    for (size_t k = 0; k < f->nfonts; k++)
        font_free(f->fonts[k]);
    free(f->fonts);
    for (size_t k = 0; k < f->nrequests; k++) {
        free(f->requests[k].key);
        free(f->requests[k].warning);
    }
    free(f->requests);
    free(f->warned);
    if (f->library)
        FT_Done_FreeType(f->library);
    if (f->config)
        FcConfigDestroy(f->config);
    free(f);
}

static bool start(Fonts *f)
{
    if (!f->started) {
        f->started = true;
        /* a configuration of our own, not fontconfig's global one */
        f->config = FcInitLoadConfigAndFonts();
        f->broken = !f->config || FT_Init_FreeType(&f->library) != 0;
    }
    return !f->broken;
}

/* ---- Matching ---- */

typedef struct {
    bool bold, italic;
    const char *language;    /* fontconfig's form ("zh-tw"); NULL: none */
} Wanted;

/* fontconfig's best outline font for pattern p (consumed). */
static FcPattern *best_match(Fonts *f, FcPattern *p, const Wanted *w)
{
    if (!p)
        return NULL;
    FcPatternAddBool(p, FC_OUTLINE, FcTrue);
    FcPatternAddBool(p, FC_SCALABLE, FcTrue);
    FcPatternAddInteger(p, FC_WEIGHT, w->bold ? FC_WEIGHT_BOLD : FC_WEIGHT_REGULAR);
    FcPatternAddInteger(p, FC_SLANT, w->italic ? FC_SLANT_ITALIC : FC_SLANT_ROMAN);
    if (w->language)
        FcPatternAddString(p, FC_LANG, (const FcChar8 *)w->language);
    FcConfigSubstitute(f->config, p, FcMatchPattern);
    FcDefaultSubstitute(p);
    FcResult result;
    FcPattern *m = FcFontMatch(f->config, p, &result);
    FcPatternDestroy(p);
    FcBool outline = FcFalse;
    if (m && (FcPatternGetBool(m, FC_OUTLINE, 0, &outline) != FcResultMatch || !outline)) {
        FcPatternDestroy(m);
        m = NULL;
    }
    return m;
}

static FcPattern *family_pattern(const char *a, const char *b)
{
    FcPattern *p = FcPatternCreate();
    if (p && a)
        FcPatternAddString(p, FC_FAMILY, (const FcChar8 *)a);
    if (p && b)
        FcPatternAddString(p, FC_FAMILY, (const FcChar8 *)b);
    return p;
}

/* A font of exactly family `name` (case aside), or NULL. */
static FcPattern *named_match(Fonts *f, const char *name, const Wanted *w)
{
    FcPattern *m = best_match(f, family_pattern(name, NULL), w);
    FcChar8 *family;
    for (int k = 0; m && FcPatternGetString(m, FC_FAMILY, k, &family) == FcResultMatch; k++)
        if (FcStrCmpIgnoreCase(family, (const FcChar8 *)name) == 0)
            return m;
    if (m)
        FcPatternDestroy(m);
    return NULL;
}

static int generic_family(const char *name)
{
    for (int k = 0; k < 3; k++)
        if (strcmp(name, generic_families[k].name) == 0)
            return k;
    return -1;
}

static Font *open_font(Fonts *f, FcPattern *m)
{
    FcChar8 *file = NULL, *family = NULL;
    int index = 0;
    FcBool embolden = FcFalse;
    FcMatrix *matrix = NULL;
    if (FcPatternGetString(m, FC_FILE, 0, &file) != FcResultMatch)
        return NULL;
    FcPatternGetInteger(m, FC_INDEX, 0, &index);
    FcPatternGetBool(m, FC_EMBOLDEN, 0, &embolden);
    FcPatternGetMatrix(m, FC_MATRIX, 0, &matrix);
    FcPatternGetString(m, FC_FAMILY, 0, &family);
    bool slant = matrix && (matrix->xx != 1 || matrix->xy != 0 || matrix->yx != 0 || matrix->yy != 1);
    for (size_t k = 0; k < f->nfonts; k++) {
        Font *o = f->fonts[k];
        if (strcmp(o->file, (const char *)file) == 0 && o->index == index && o->embolden == (bool)embolden &&
            o->slant == slant && (!slant || memcmp(&o->matrix, matrix, sizeof *matrix) == 0))
            return o;
    }
    if (!GROW(f->fonts, f->fonts_cap, f->nfonts + 1, 4))
        return NULL;
    Font *font = calloc(1, sizeof *font);
    if (!font)
        return NULL;
    font->file = str_dup((const char *)file);
    font->family = str_dup(family ? (const char *)family : "?");
    font->index = index;
    font->embolden = embolden;
    font->slant = slant;
    if (slant)
        font->matrix = *matrix;
    if (!font->file || !font->family || FT_New_Face(f->library, font->file, index, &font->face) != 0 ||
        !FT_IS_SCALABLE(font->face) || font->face->units_per_EM == 0 || font->face->num_glyphs <= 0) {
        font_free(font);
        return NULL;
    }
    font->units_per_em = font->face->units_per_EM;
    font->glyph_count = (size_t)font->face->num_glyphs;
    font->glyphs = calloc(font->glyph_count, sizeof *font->glyphs);
    if (!font->glyphs) {
        font_free(font);
        return NULL;
    }
    f->fonts[f->nfonts++] = font;
    return font;
}

/* A text for the request: the family list, style and language, each
 * with its length before it (so no two requests share one). */
static char *request_key(const char *const *family, size_t n, const char *style, const char *language)
{
    size_t len = strlen(style) + strlen(language) + 48;
    for (size_t k = 0; k < n; k++)
        len += strlen(family[k]) + 21;
    char *key = malloc(len), *p = key;
    if (!key)
        return NULL;
    for (size_t k = 0; k < n; k++)
        p += sprintf(p, "%zu:%s", strlen(family[k]), family[k]);
    sprintf(p, "|%zu:%s%zu:%s", strlen(style), style, strlen(language), language);
    return key;
}

/* RFC 1766 "zh_TW" as fontconfig writes languages: "zh-tw". */
static void language_tag(const char *language, char *out, size_t size)
{
    size_t k = 0;
    for (; language[k] && k + 1 < size; k++) {
        char c = language[k];
        out[k] = c == '_' ? '-' : (c >= 'A' && c <= 'Z') ? (char)(c - 'A' + 'a') : c;
    }
    out[k] = 0;
}

/* Appends to the message being made in buf (cut short when full). */
static void put(char *buf, size_t size, const char *fmt, const char *a, const char *b)
{
    size_t used = strlen(buf);
    if (used + 1 < size)
        snprintf(buf + used, size - used, fmt, a, b);
}

/* A family name or style for a message: control characters as '?',
 * at most 60 bytes, never cut inside a UTF-8 sequence. */
static void printable(const char *name, char *out, size_t size)
{
    size_t n = 0, limit = size - 4 < 60 ? size - 4 : 60;
    for (; name[n] && n < limit; n++)
        out[n] = (unsigned char)name[n] < 0x20 || name[n] == 0x7f ? '?' : name[n];
    if (name[n]) {
        while (n > 0 && ((unsigned char)out[n] & 0xc0) == 0x80 && ((unsigned char)name[n] & 0xc0) == 0x80)
            n--; /* back to the start of the sequence cut */
        memcpy(out + n, "...", 3);
        n += 3;
    }
    out[n] = 0;
}

static void resolve(Fonts *f, Request *r, const char *const *family, size_t n, const char *style,
                    const char *language)
{
    char tag[64];
    language_tag(language, tag, sizeof tag);
    Wanted w = { false, false, tag[0] ? tag : NULL };
    /* 6.20.2: "" is PLAIN */
    w.bold = strcmp(style, "BOLD") == 0 || strcmp(style, "BOLDITALIC") == 0;
    w.italic = strcmp(style, "ITALIC") == 0 || strcmp(style, "BOLDITALIC") == 0;
    bool bad_style = style[0] && !w.bold && !w.italic && strcmp(style, "PLAIN") != 0;
    const char *chosen = NULL; /* the supported name used */
    char unknown[400] = "", name[72];
    int unknown_count = 0, tried = 0;
    r->font = NULL;
    /* the first FONTS_MAX_NAMES names are tried: each costs a match */
    for (size_t k = 0; k < n && !r->font && tried < FONTS_MAX_NAMES; k++) {
        if (!family[k][0])
            continue;
        tried++;
        int generic = generic_family(family[k]);
        FcPattern *m = generic >= 0 ? best_match(f, family_pattern(generic_families[generic].font,
                                                                   generic_families[generic].generic), &w)
                                    : named_match(f, family[k], &w);
        if (m) {
            r->font = open_font(f, m); /* one that will not open: the next */
            FcPatternDestroy(m);
        }
        if (r->font) {
            chosen = family[k];
        } else if (generic < 0) {
            printable(family[k], name, sizeof name);
            put(unknown, sizeof unknown, unknown_count++ ? ", \"%s\"%s" : "\"%s\"%s", name, "");
        }
    }
    if (!r->font) { /* none supported: SERIF */
        chosen = generic_families[0].name;
        FcPattern *m = best_match(f, family_pattern(generic_families[0].font, generic_families[0].generic), &w);
        r->font = m ? open_font(f, m) : NULL;
        if (m)
            FcPatternDestroy(m);
    }
    char msg[1024] = "", used[72];
    printable(chosen, used, sizeof used);
    if (bad_style) {
        printable(style, name, sizeof name);
        put(msg, sizeof msg, "FontStyle style \"%s\" is not PLAIN, BOLD, ITALIC or BOLDITALIC; PLAIN is used%s",
            name, "");
    }
    if (unknown_count)
        put(msg, sizeof msg, msg[0] ? "; font family %s" : "FontStyle: font family %s", unknown, "");
    if (unknown_count)
        put(msg, sizeof msg, unknown_count > 1 ? " are not installed; %s is used%s" : " is not installed; %s is used%s",
            used, "");
    if (!r->font)
        put(msg, sizeof msg, msg[0] ? "; no outline font could be opened for %s; the Text is not drawn%s"
                                    : "FontStyle: no outline font could be opened for %s; the Text is not drawn%s",
            used, "");
    r->warning = msg[0] ? str_dup(msg) : NULL;
}

Font *fonts_find(Fonts *f, const char *const *family, size_t family_count, const char *style,
                 const char *language, DiagList *diags, const char *file, const Node *statement)
{
    if (!start(f)) {
        if (diags && !f->told_broken)
            scene_diag(diags, DIAG_WARNING, file, statement, "Text: fontconfig or FreeType did not start; not drawn");
        f->told_broken = f->told_broken || diags;
        return NULL;
    }
    /* past FONTS_MAX_REQUESTS distinct ones, each is the default's */
    static const char *const serif[] = { "SERIF" };
    if (f->nrequests >= FONTS_MAX_REQUESTS) {
        family = serif;
        family_count = 1;
        style = language = "";
    }
    char *key = request_key(family, family_count, style, language);
    if (!key)
        return NULL;
    Request *r = NULL;
    for (size_t k = 0; k < f->nrequests && !r; k++)
        if (strcmp(f->requests[k].key, key) == 0)
            r = &f->requests[k];
    if (r) {
        free(key);
    } else {
        if (!GROW(f->requests, f->requests_cap, f->nrequests + 1, 4)) {
            free(key);
            return NULL;
        }
        r = &f->requests[f->nrequests++];
        *r = (Request){ .key = key };
        resolve(f, r, family, family_count, style, language);
    }
    if (r->warning && diags) {
        scene_diag(diags, DIAG_WARNING, file, statement, "%s", r->warning);
        free(r->warning);
        r->warning = NULL;
    }
    return r->font;
}

const char *font_family(const Font *font) { return font->family; }

bool fonts_first_warning(Fonts *f, const Node *n)
{
    /* a set of node keys, open addressing (0 marks a free slot: scene
     * serials start at 1); its order reaches nothing */
    uint64_t key = node_key(n);
    if (2 * (f->nwarned + 1) > f->warned_cap) {
        size_t cap = f->warned_cap ? 2 * f->warned_cap : 64;
        uint64_t *table = calloc(cap, sizeof *table);
        if (!table)
            return true; /* told again later, at worst */
        for (size_t k = 0; k < f->warned_cap; k++)
            if (f->warned[k]) {
                size_t j = (size_t)(f->warned[k] * 0x9e3779b97f4a7c15u >> 20) & (cap - 1);
                while (table[j])
                    j = (j + 1) & (cap - 1);
                table[j] = f->warned[k];
            }
        free(f->warned);
        f->warned = table;
        f->warned_cap = cap;
    }
    size_t j = (size_t)(key * 0x9e3779b97f4a7c15u >> 20) & (f->warned_cap - 1);
    for (; f->warned[j]; j = (j + 1) & (f->warned_cap - 1))
        if (f->warned[j] == key)
            return false;
    f->warned[j] = key;
    f->nwarned++;
    return true;
}

/* ---- Glyphs ---- */

static Glyph *make_glyph(Font *font, FT_UInt index)
{
    Glyph *g = calloc(1, sizeof *g);
    if (!g)
        return NULL;
    FT_Face face = font->face;
    double em = font->units_per_em;
    /* unhinted, in font units: the same outline at every size and run */
    if (FT_Load_Glyph(face, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) != 0)
        return g; /* a broken glyph: nothing drawn, no advance */
    FT_GlyphSlot slot = face->glyph;
    double bold = 0;
    if (slot->format == FT_GLYPH_FORMAT_OUTLINE) {
        FT_Outline *o = &slot->outline;
        if (font->embolden) {
            /* FreeType's own synthetic bold strength: a 24th of the em */
            bold = floor(em / 24);
            FT_Outline_Embolden(o, (FT_Pos)bold);
        }
        if (font->slant) {
            FT_Matrix m = { (FT_Fixed)lround(font->matrix.xx * 65536), (FT_Fixed)lround(font->matrix.xy * 65536),
                            (FT_Fixed)lround(font->matrix.yx * 65536), (FT_Fixed)lround(font->matrix.yy * 65536) };
            FT_Outline_Transform(o, &m);
        }
        GlyphShape shape;
        if (glyph_shape(o, em, &shape)) {
            g->points = shape.points;
            g->point_count = shape.point_count;
            g->triangles = shape.triangles;
            g->index_count = shape.index_count;
        }
    }
    const FT_Glyph_Metrics *mt = &slot->metrics;
    g->advance = (float)(((double)mt->horiAdvance + bold) / em);
    g->vadvance = (float)(((double)mt->vertAdvance + bold) / em);
    for (uint32_t k = 0; k < g->point_count; k++) {
        float x = g->points[2 * k], y = g->points[2 * k + 1];
        if (k == 0 || x < g->ink[0])
            g->ink[0] = x;
        if (k == 0 || y < g->ink[1])
            g->ink[1] = y;
        if (k == 0 || x > g->ink[2])
            g->ink[2] = x;
        if (k == 0 || y > g->ink[3])
            g->ink[3] = y;
    }
    /* the ink's top left is at (vertBearingX, -vertBearingY) from the
     * vertical origin, and (the ink drawn, which synthetic bold grows)
     * at (ink[0], ink[3]) from the horizontal one */
    double ink_left = g->point_count ? g->ink[0] : (double)mt->horiBearingX / em;
    double ink_top = g->point_count ? g->ink[3] : (double)mt->horiBearingY / em;
    g->vorigin[0] = (float)((double)mt->vertBearingX / em - ink_left);
    g->vorigin[1] = (float)(-(double)mt->vertBearingY / em - ink_top);
    return g;
}

const Glyph *font_glyph(Font *font, uint32_t codepoint)
{
    FT_UInt index = FT_Get_Char_Index(font->face, codepoint);
    if (index >= font->glyph_count)
        index = 0;
    if (!font->glyphs[index])
        font->glyphs[index] = make_glyph(font, index);
    return font->glyphs[index];
}
