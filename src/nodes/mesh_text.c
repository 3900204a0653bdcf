/* Text (6.47) laid out by its FontStyle (6.20): flat glyph triangles in
 * the Z = 0 plane, facing +Z, two-sided.
 *
 * Decisions where the spec leaves room (README "Text"):
 * - size is the em square: a glyph's outline is scaled so that the em is
 *   size high.
 * - A line's edges, in both directions, are its glyphs' ink (the
 *   triangles drawn), not their advance boxes: BEGIN puts the first ink
 *   at the origin, MIDDLE centres the ink, a length or maxExtent is the
 *   span of the ink. A line with no ink (spaces) spans its advances.
 * - length and maxExtent scale the glyphs along the major direction
 *   (6.47.1 allows scaling or spacing); the minor direction keeps size.
 * - Characters advance by their natural advance, without kerning.
 *   Vertical text (horizontal FALSE) uses the font's vertical metrics,
 *   glyphs centred on the column.
 * - Texture coordinates (6.47.3) come from the final positions: (0, 0) at
 *   the first string's origin (its pen start after justification, on its
 *   baseline), one unit per size, S along +X and T along +Y.
 * - C0 control characters take no room and draw nothing; bytes that are
 *   not UTF-8 draw the missing glyph (U+FFFD).
 * - Bounds: at most TEXT_MAX_GLYPHS characters and lines, and glyphs of
 *   at most TEXT_MAX_POINTS vertices in all, are drawn (glyphs differ a
 *   hundredfold in size); size, spacing, length and maxExtent are taken as
 *   at most TEXT_MAX_MEASURE, and a value out of its range (6.20: size
 *   > 0, spacing >= 0) as its default. */
#include "mesh.h"

#include "catalog.h"
#include "fonts.h"

#include "../core/alloc.h"
#include "../core/utf8.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TEXT_MAX_GLYPHS 100000
#define TEXT_MAX_POINTS 2000000
#define TEXT_MAX_MEASURE 1e6

/* What one Text may still draw. */
typedef struct {
    size_t glyphs, points;
    bool cut;               /* something drawable was left out */
} Budget;

typedef enum { JUSTIFY_FIRST, JUSTIFY_BEGIN, JUSTIFY_MIDDLE, JUSTIFY_END } Justify;

typedef struct {
    const char *const *family;
    size_t family_count;
    const char *style, *language;
    bool horizontal, left_to_right, top_to_bottom;
    Justify major, minor;
    double size, spacing;
} Style;

typedef struct {
    const Glyph *glyph;
    double x, y;            /* its horizontal origin, ems, in the line */
} Placed;

typedef struct {
    size_t first, count;    /* its glyphs: placed[first .. first+count) */
    double lo, hi;          /* along the major direction, ems */
    double across_lo, across_hi; /* across it, ems, from its axis */
    bool inked;
    double scale;           /* along the major direction (length,
                               maxExtent) */
    double shift;           /* the major justification, local units */
    double offset;          /* its axis across: the minor position before
                               the block's justification, local units */
} Line;

static double measure(float v, double def, bool positive)
{
    if (!(v >= 0) || (positive && v == 0))
        return def; /* NaN, or out of range (6.20.1) */
    return v > TEXT_MAX_MEASURE ? TEXT_MAX_MEASURE : v;
}

/* 6.20.3's values; VRML 1.0's LEFT, CENTER and RIGHT, which worlds
 * still use, are read as BEGIN, MIDDLE and END (*old set). */
static Justify justify_of(const char *s, Justify def, bool *bad, bool *old)
{
    static const char *const names[] = { "FIRST", "BEGIN", "MIDDLE", "END" };
    static const char *const old_names[] = { "LEFT", "CENTER", "RIGHT" };
    if (!s[0])
        return def; /* 6.20.3: "" is the default */
    for (int k = 0; k < 4; k++)
        if (strcmp(s, names[k]) == 0)
            return (Justify)k;
    for (int k = 0; k < 3; k++)
        if (strcmp(s, old_names[k]) == 0) {
            *old = true;
            return (Justify)(k + 1);
        }
    *bad = true;
    return def;
}

static const char *const default_family[] = { "SERIF" };

static void read_style(const Node *text, const MeshEnv *env, Style *st)
{
    *st = (Style){ default_family, 1, "PLAIN", "", true, true, true, JUSTIFY_BEGIN, JUSTIFY_FIRST, 1, 1 };
    const Node *fs = mesh_resolve(text->values[F_Text_fontStyle].u.node);
    if (!fs || fs->type->standard != STANDARD_FontStyle)
        return; /* another kind there was warned of when read */
    const MFArray *family = &fs->values[F_FontStyle_family].u.mf;
    if (family->count) {
        st->family = (const char *const *)family->data;
        st->family_count = family->count;
    }
    st->style = fs->values[F_FontStyle_style].u.s;
    st->language = fs->values[F_FontStyle_language].u.s;
    st->horizontal = fs->values[F_FontStyle_horizontal].u.b;
    st->left_to_right = fs->values[F_FontStyle_leftToRight].u.b;
    st->top_to_bottom = fs->values[F_FontStyle_topToBottom].u.b;
    st->size = measure(fs->values[F_FontStyle_size].u.f, 1, true);
    st->spacing = measure(fs->values[F_FontStyle_spacing].u.f, 1, false);
    const MFArray *justify = &fs->values[F_FontStyle_justify].u.mf;
    const char *const *j = justify->data;
    bool bad = false, old = false;
    if (justify->count > 0)
        st->major = justify_of(j[0], JUSTIFY_BEGIN, &bad, &old);
    if (justify->count > 1)
        st->minor = justify_of(j[1], JUSTIFY_FIRST, &bad, &old);
    if ((bad || old) && env->diags && fonts_first_warning(env->fonts, fs))
        scene_diag(env->diags, DIAG_WARNING, env->file, fs,
                   bad ? "FontStyle justify: only FIRST, BEGIN, MIDDLE and END are defined (6.20.3); the default is "
                         "used for another value"
                       : "FontStyle justify: LEFT, CENTER and RIGHT are VRML 1.0's; read as BEGIN, MIDDLE and END");
}

/* Puts one string's glyphs in a line (6.20.3): along +X or -X
 * (horizontal), -Y or +Y (vertical), each by its natural advance. */
static bool place_line(Font *font, const Style *st, const char *s, Placed **placed, size_t *nplaced,
                       size_t *cap, Budget *budget, Line *line)
{
    line->first = *nplaced;
    double pen = 0;
    size_t n = strlen(s);
    for (size_t pos = 0; pos < n && !budget->cut;) {
        uint32_t cp;
        utf8_next(s, n, &pos, &cp);
        if (cp < 0x20 || cp == 0x7f)
            continue;
        const Glyph *g = font_glyph(font, cp);
        if (!g)
            return false;
        if (budget->glyphs == 0 || g->point_count > budget->points) {
            budget->cut = true;
            break;
        }
        if (!GROW(*placed, *cap, *nplaced + 1, 64))
            return false;
        budget->glyphs--;
        budget->points -= g->point_count;
        Placed *p = &(*placed)[(*nplaced)++];
        p->glyph = g;
        if (st->horizontal) {
            if (!st->left_to_right)
                pen -= g->advance;
            p->x = pen;
            p->y = 0;
            if (st->left_to_right)
                pen += g->advance;
        } else {
            /* the cell's top: where the pen is going down, one advance
             * above it going up */
            double top = st->top_to_bottom ? pen : pen + g->vadvance;
            p->x = g->vorigin[0];
            p->y = top + g->vorigin[1];
            pen += st->top_to_bottom ? -g->vadvance : g->vadvance;
        }
        if (g->index_count == 0)
            continue;
        /* along and across the line */
        double a0 = st->horizontal ? p->x + g->ink[0] : p->y + g->ink[1];
        double a1 = st->horizontal ? p->x + g->ink[2] : p->y + g->ink[3];
        double c0 = st->horizontal ? p->y + g->ink[1] : p->x + g->ink[0];
        double c1 = st->horizontal ? p->y + g->ink[3] : p->x + g->ink[2];
        if (!line->inked) {
            line->lo = a0;
            line->hi = a1;
            line->across_lo = c0;
            line->across_hi = c1;
            line->inked = true;
        }
        line->lo = fmin(line->lo, a0);
        line->hi = fmax(line->hi, a1);
        line->across_lo = fmin(line->across_lo, c0);
        line->across_hi = fmax(line->across_hi, c1);
    }
    line->count = *nplaced - line->first;
    if (!line->inked) {
        line->lo = fmin(0, pen);
        line->hi = fmax(0, pen);
    }
    return true;
}

/* Tables 6.2 and 6.3: where each line's ends go. forward: the lines
 * advance toward +major. */
static double major_shift(Justify j, bool forward, double lo, double hi)
{
    switch (j) {
    case JUSTIFY_MIDDLE:
        return -(lo + hi) / 2;
    case JUSTIFY_END:
        return forward ? -hi : -lo;
    default: /* FIRST and BEGIN */
        return forward ? -lo : -hi;
    }
}

/* Tables 6.4 and 6.5: where the block of lines goes. up: the lines
 * advance toward +Y (horizontal) or +X (vertical) across. */
static double minor_shift(const Style *st, const Line *lines, size_t n, bool up)
{
    double size = st->size;
    if (n == 0)
        return 0;
    const Line *first = &lines[0], *last = &lines[n - 1];
#define LO(l) ((l)->inked ? (l)->across_lo * size + (l)->offset : (l)->offset)
#define HI(l) ((l)->inked ? (l)->across_hi * size + (l)->offset : (l)->offset)
    switch (st->minor) {
    case JUSTIFY_FIRST: /* the first baseline on the X axis; in vertical
                           text FIRST is BEGIN */
        if (st->horizontal)
            return 0;
        return up ? -LO(first) : -HI(first);
    case JUSTIFY_BEGIN:
        return up ? -LO(first) : -HI(first);
    case JUSTIFY_END:
        return up ? -HI(last) : -LO(last);
    case JUSTIFY_MIDDLE: {
        double lo = INFINITY, hi = -INFINITY;
        bool any = false;
        for (size_t k = 0; k < n; k++)
            if (lines[k].inked) {
                lo = fmin(lo, LO(&lines[k]));
                hi = fmax(hi, HI(&lines[k]));
                any = true;
            }
        if (!any) {
            lo = fmin(first->offset, last->offset);
            hi = fmax(first->offset, last->offset);
        }
        return -(lo + hi) / 2;
    }
    }
#undef LO
#undef HI
    return 0;
}

bool mesh_build_text(const Node *n, const MeshEnv *env, Mesh *out)
{
    const MFArray *strings = &n->values[F_Text_string].u.mf;
    if (strings->count == 0 || !env->fonts)
        return true;
    Style st;
    read_style(n, env, &st);
    Font *font = fonts_find(env->fonts, st.family, st.family_count, st.style, st.language, env->diags, env->file,
                            env->statement);
    if (!font)
        return true; /* warned of by fonts_find */
    const char *const *s = strings->data;
    size_t max_lines = strings->count < TEXT_MAX_GLYPHS ? strings->count : TEXT_MAX_GLYPHS;
    Line *lines = calloc(max_lines, sizeof *lines);
    Placed *placed = NULL;
    size_t nplaced = 0, placed_cap = 0, nlines = 0;
    Budget budget = { TEXT_MAX_GLYPHS, TEXT_MAX_POINTS, false };
    bool ok = lines != NULL;
    /* a line costs as a character does: many empty strings are bounded */
    for (; ok && nlines < strings->count && !budget.cut; nlines++) {
        if (budget.glyphs == 0 || nlines == max_lines) {
            budget.cut = true;
            break;
        }
        budget.glyphs--;
        ok = place_line(font, &st, s[nlines], &placed, &nplaced, &placed_cap, &budget, &lines[nlines]);
    }
    if (ok && budget.cut && env->diags && fonts_first_warning(env->fonts, n))
        scene_diag(env->diags, DIAG_WARNING, env->file, env->statement,
                   "Text: more than %d characters and lines, or glyphs of more than %d vertices; the rest is not drawn",
                   TEXT_MAX_GLYPHS, TEXT_MAX_POINTS);
    double size = st.size;
    if (!ok)
        nlines = 0;
    /* 6.47.1: each line stretched or compressed to its length, then all
     * compressed together when the longest passes maxExtent */
    size_t nlength;
    const float *length = mesh_floats(n, F_Text_length, &nlength);
    double longest = 0;
    for (size_t k = 0; k < nlines; k++) {
        Line *l = &lines[k];
        double natural = (l->hi - l->lo) * size, want = k < nlength ? measure(length[k], 0, false) : 0;
        l->scale = want > 0 && natural > 0 ? want / natural : 1;
        longest = fmax(longest, natural * l->scale);
    }
    double max_extent = measure(n->values[F_Text_maxExtent].u.f, 0, false);
    bool forward = st.horizontal ? st.left_to_right : !st.top_to_bottom;
    bool up = st.horizontal ? !st.top_to_bottom : st.left_to_right;
    double step = (up ? 1 : -1) * size * st.spacing;
    for (size_t k = 0; k < nlines; k++) {
        Line *l = &lines[k];
        if (max_extent > 0 && longest > max_extent)
            l->scale *= max_extent / longest;
        double f = size * l->scale;
        l->shift = major_shift(st.major, forward, l->lo * f, l->hi * f);
        l->offset = (double)k * step;
    }
    double across = minor_shift(&st, lines, nlines, up);
    /* 6.47.3: the texture's origin is the first string's */
    double origin_major = nlines ? lines[0].shift : 0, origin_minor = across;
    double ox = st.horizontal ? origin_major : origin_minor, oy = st.horizontal ? origin_minor : origin_major;
    MeshBuilder b;
    mesh_builder_init(&b, true, false, true);
    size_t vertices = 0, indices = 0;
    for (size_t g = 0; g < nplaced; g++) {
        vertices += placed[g].glyph->point_count;
        indices += placed[g].glyph->index_count;
    }
    if (ok)
        mesh_builder_reserve(&b, vertices, indices);
    static const float normal[3] = { 0, 0, 1 };
    for (size_t k = 0; k < nlines && !b.failed; k++) {
        const Line *l = &lines[k];
        double along = size * l->scale, side = l->offset + across;
        for (size_t g = l->first; g < l->first + l->count && !b.failed; g++) {
            const Placed *p = &placed[g];
            const Glyph *gl = p->glyph;
            uint32_t base = b.vertex_count;
            for (uint32_t v = 0; v < gl->point_count; v++) {
                double gx = p->x + gl->points[2 * v], gy = p->y + gl->points[2 * v + 1];
                double x = st.horizontal ? gx * along + l->shift : gx * size + side;
                double y = st.horizontal ? gy * size + side : gy * along + l->shift;
                float pos[3] = { (float)x, (float)y, 0 };
                float tc[2] = { (float)((x - ox) / size), (float)((y - oy) / size) };
                mesh_builder_vertex(&b, pos, normal, NULL, tc);
            }
            for (uint32_t t = 0; t < gl->index_count; t++)
                mesh_builder_index(&b, base + gl->triangles[t]);
        }
    }
    free(lines);
    free(placed);
    if (!ok) {
        mesh_builder_discard(&b);
        return false;
    }
    /* two-sided (6.47.1): never culled */
    return mesh_builder_finish(&b, MESH_TRIANGLES, false, true, true, out);
}
