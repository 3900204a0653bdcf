/* Text and FontStyle (6.47, 6.20) as meshes: placement by the tables of
 * 6.20.3, length and maxExtent (6.47.1), texture coordinates (6.47.3),
 * glyph shapes against FreeType's own outline read here independently,
 * fonts and their warnings, and the bounds. Layout decisions tested here
 * are those mesh_text.c states: size is the em, a line's edges are its
 * ink. Rendered placement is tested by render/text_placement.py. */
#include "test_util.h"

#include "mesh_text.h"
#include "../src/nodes/glyph_shape.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_BBOX_H
#include FT_OUTLINE_H

#include <math.h>
#include <stdlib.h>

#define SERIF_FILE "/usr/share/fonts/truetype/dejavu/DejaVuSerif.ttf"
#define EPS 1e-4

typedef struct {
    Fonts *fonts;
    DiagList warnings;
} Env;

static int env_setup(void **state)
{
    Env *e = calloc(1, sizeof *e);
    e->fonts = fonts_new();
    diag_init(&e->warnings);
    *state = e;
    return 0;
}

static int env_teardown(void **state)
{
    Env *e = *state;
    fonts_free(e->fonts);
    diag_free(&e->warnings);
    free(e);
    return 0;
}

/* The mesh of `Text { body }`; warnings go to e->warnings. */
static Mesh text_mesh(Env *e, const char *body)
{
    size_t size = strlen(body) + 64;
    char *shape = malloc(size);
    snprintf(shape, size, "Shape { geometry Text { %s } }\n", body);
    Mesh m;
    assert_true(mesh_from_text_with(shape, e->fonts, &e->warnings, &m));
    free(shape);
    return m;
}

typedef struct {
    double lo[2], hi[2];
    size_t count;
} Box;

/* The box of the vertices with y in [ylo, yhi]. */
static Box box_in(const Mesh *m, double ylo, double yhi)
{
    Box b = { { INFINITY, INFINITY }, { -INFINITY, -INFINITY }, 0 };
    for (uint32_t k = 0; k < m->vertex_count; k++) {
        const float *p = &m->positions[3 * k];
        if (p[1] < ylo || p[1] > yhi)
            continue;
        for (int a = 0; a < 2; a++) {
            b.lo[a] = fmin(b.lo[a], p[a]);
            b.hi[a] = fmax(b.hi[a], p[a]);
        }
        b.count++;
    }
    return b;
}

static Box box_of(const Mesh *m) { return box_in(m, -INFINITY, INFINITY); }

static double mesh_area(const Mesh *m)
{
    double area = 0;
    for (uint32_t t = 0; t + 2 < m->index_count; t += 3) {
        const float *a = &m->positions[3 * m->indices[t]], *b = &m->positions[3 * m->indices[t + 1]],
                    *c = &m->positions[3 * m->indices[t + 2]];
        double z = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        assert_true(z > 0); /* counter-clockwise from +Z */
        area += z / 2;
    }
    return area;
}

static void near(double got, double want, double eps)
{
    if (fabs(got - want) > eps)
        fprintf(stderr, "got %.7f, wanted %.7f (within %g)\n", got, want, eps);
    assert_true(fabs(got - want) <= eps);
}

/* ---- FreeType read directly: the reference outlines ---- */

typedef struct {
    FT_Library lib;
    FT_Face face;
} Reference;

static void reference_open(Reference *r)
{
    assert_int_equal(FT_Init_FreeType(&r->lib), 0);
    assert_int_equal(FT_New_Face(r->lib, SERIF_FILE, 0, &r->face), 0);
    assert_true(r->face->units_per_EM > 0);
}

static void reference_close(Reference *r)
{
    FT_Done_Face(r->face);
    FT_Done_FreeType(r->lib);
}

static void reference_glyph(Reference *r, uint32_t cp)
{
    FT_UInt gi = FT_Get_Char_Index(r->face, cp);
    assert_true(gi > 0);
    assert_int_equal(FT_Load_Glyph(r->face, gi, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP), 0);
}

/* The glyph's exact ink box in ems. */
static void reference_box(Reference *r, uint32_t cp, double box[4])
{
    reference_glyph(r, cp);
    FT_BBox b;
    FT_Outline_Get_BBox(&r->face->glyph->outline, &b);
    double em = r->face->units_per_EM;
    box[0] = b.xMin / em;
    box[1] = b.yMin / em;
    box[2] = b.xMax / em;
    box[3] = b.yMax / em;
}

static double reference_advance(Reference *r, uint32_t cp)
{
    reference_glyph(r, cp);
    return (double)r->face->glyph->metrics.horiAdvance / r->face->units_per_EM;
}

/* The area the outline encloses (nonzero; the contours of a glyph never
 * cross, so the signed areas' sum), by the shoelace formula over its
 * curves cut in 256 pieces each. */
typedef struct {
    double area, x, y;
} Shoelace;

static void shoelace_to(Shoelace *s, double x, double y)
{
    s->area += (s->x * y - x * s->y) / 2;
    s->x = x;
    s->y = y;
}

static int sl_move(const FT_Vector *to, void *u)
{
    Shoelace *s = u;
    s->x = (double)to->x;
    s->y = (double)to->y;
    return 0;
}

static int sl_line(const FT_Vector *to, void *u)
{
    shoelace_to(u, (double)to->x, (double)to->y);
    return 0;
}

static int sl_conic(const FT_Vector *c, const FT_Vector *to, void *u)
{
    Shoelace *s = u;
    double x0 = s->x, y0 = s->y;
    for (int k = 1; k <= 256; k++) {
        double t = k / 256.0, v = 1 - t;
        shoelace_to(s, v * v * x0 + 2 * v * t * (double)c->x + t * t * (double)to->x,
                    v * v * y0 + 2 * v * t * (double)c->y + t * t * (double)to->y);
    }
    return 0;
}

static int sl_cubic(const FT_Vector *a, const FT_Vector *b, const FT_Vector *to, void *u)
{
    Shoelace *s = u;
    double x0 = s->x, y0 = s->y;
    for (int k = 1; k <= 256; k++) {
        double t = k / 256.0, v = 1 - t;
        shoelace_to(s,
                    v * v * v * x0 + 3 * v * v * t * (double)a->x + 3 * v * t * t * (double)b->x +
                        t * t * t * (double)to->x,
                    v * v * v * y0 + 3 * v * v * t * (double)a->y + 3 * v * t * t * (double)b->y +
                        t * t * t * (double)to->y);
    }
    return 0;
}

static double reference_area(Reference *r, uint32_t cp)
{
    reference_glyph(r, cp);
    Shoelace s = { 0 };
    const FT_Outline_Funcs f = { sl_move, sl_line, sl_conic, sl_cubic, 0, 0 };
    assert_int_equal(FT_Outline_Decompose(&r->face->glyph->outline, &f, &s), 0);
    double em = r->face->units_per_EM;
    return fabs(s.area) / (em * em);
}

/* ---- Tests ---- */

/* 6.20.1: size is the nominal height; here the em square. "H" is
 * straight lines: its mesh box is FreeType's exact box, scaled. BEGIN
 * puts the ink's left edge at the origin; FIRST the baseline on it. */
static void test_size_scales_the_em(void **state)
{
    Env *e = *state;
    Reference r;
    reference_open(&r);
    double h[4];
    reference_box(&r, 'H', h);
    Mesh m = text_mesh(e, "string \"H\" fontStyle FontStyle { size 2.5 }");
    Box b = box_of(&m);
    near(b.lo[0], 0, EPS);
    near(b.hi[0], (h[2] - h[0]) * 2.5, EPS);
    near(b.lo[1], h[1] * 2.5, EPS);
    near(b.hi[1], h[3] * 2.5, EPS);
    assert_false(m.solid); /* 6.47.1: two-sided */
    for (uint32_t k = 0; k < m.vertex_count; k++) {
        assert_true(m.positions[3 * k + 2] == 0);
        assert_true(m.normals[3 * k + 2] == 1);
    }
    mesh_free(&m);
    reference_close(&r);
}

/* Holes and curves: the triangles cover what the outline encloses, the
 * counter of an "O", "8" and "B" left out. */
static void test_glyph_area_matches_outline(void **state)
{
    Env *e = *state;
    Reference r;
    reference_open(&r);
    const char *glyphs = "O8BgA";
    for (const char *c = glyphs; *c; c++) {
        char body[64];
        snprintf(body, sizeof body, "string \"%c\"", *c);
        Mesh m = text_mesh(e, body);
        double want = reference_area(&r, (uint32_t)*c), got = mesh_area(&m);
        /* the flattening's chords cut corners by well under half a percent */
        near(got / want, 1, 0.005);
        mesh_free(&m);
    }
    reference_close(&r);
}

/* 6.47.1: a line with length set spans exactly that length; others keep
 * their natural width. */
static void test_length_stretches_each_line(void **state)
{
    Env *e = *state;
    Mesh m = text_mesh(e, "string \"HELLO\" length 6");
    Box b = box_of(&m);
    near(b.hi[0] - b.lo[0], 6, EPS);
    mesh_free(&m);
    m = text_mesh(e, "string \"HI\" length 0.5");
    b = box_of(&m);
    near(b.hi[0] - b.lo[0], 0.5, EPS);
    mesh_free(&m);
    Mesh natural = text_mesh(e, "string \"HI\"");
    double w = box_of(&natural).hi[0];
    mesh_free(&natural);
    /* the second line on its baseline at -1, its top at -0.27: below -0.1 */
    m = text_mesh(e, "string [\"HI\" \"HI\"] length [0 4]");
    Box first = box_in(&m, -0.1, INFINITY), second = box_in(&m, -INFINITY, -0.1);
    near(first.hi[0] - first.lo[0], w, EPS);
    near(second.hi[0] - second.lo[0], 4, EPS);
    mesh_free(&m);
}

/* 6.47.1: maxExtent compresses every line by the longest's ratio, and
 * does nothing to text shorter than it. */
static void test_max_extent_compresses(void **state)
{
    Env *e = *state;
    Mesh m1 = text_mesh(e, "string \"HHHHHHHH\""), m2 = text_mesh(e, "string \"HH\"");
    double w1 = box_of(&m1).hi[0], w2 = box_of(&m2).hi[0];
    mesh_free(&m1);
    mesh_free(&m2);
    Mesh m = text_mesh(e, "string [\"HHHHHHHH\" \"HH\"] maxExtent 3");
    Box first = box_in(&m, -0.1, INFINITY), second = box_in(&m, -INFINITY, -0.1);
    near(first.hi[0] - first.lo[0], 3, EPS);
    near(second.hi[0] - second.lo[0], w2 * 3 / w1, EPS);
    mesh_free(&m);
    m = text_mesh(e, "string \"HH\" maxExtent 30");
    near(box_of(&m).hi[0], w2, EPS);
    mesh_free(&m);
    /* with length: the lengths first, then the compression */
    m = text_mesh(e, "string [\"HH\" \"HH\"] length [8 2] maxExtent 4");
    first = box_in(&m, -0.1, INFINITY);
    second = box_in(&m, -INFINITY, -0.1);
    near(first.hi[0] - first.lo[0], 4, EPS);
    near(second.hi[0] - second.lo[0], 1, EPS);
    mesh_free(&m);
}

/* Table 6.2: the major alignment of each line. */
static void test_major_justification(void **state)
{
    Env *e = *state;
    Mesh m = text_mesh(e, "string [\"HELLO\" \"HI\"] fontStyle FontStyle { justify \"MIDDLE\" }");
    Box first = box_in(&m, -0.1, INFINITY), second = box_in(&m, -INFINITY, -0.1);
    near(first.lo[0] + first.hi[0], 0, EPS);
    near(second.lo[0] + second.hi[0], 0, EPS);
    mesh_free(&m);
    m = text_mesh(e, "string [\"HELLO\" \"HI\"] fontStyle FontStyle { justify \"END\" }");
    first = box_in(&m, -0.1, INFINITY);
    second = box_in(&m, -INFINITY, -0.1);
    near(first.hi[0], 0, EPS);
    near(second.hi[0], 0, EPS);
    mesh_free(&m);
    /* leftToRight FALSE: BEGIN is the right edge, END the left */
    m = text_mesh(e, "string \"HELLO\" fontStyle FontStyle { leftToRight FALSE }");
    near(box_of(&m).hi[0], 0, EPS);
    mesh_free(&m);
    m = text_mesh(e, "string \"HELLO\" fontStyle FontStyle { leftToRight FALSE justify \"END\" }");
    near(box_of(&m).lo[0], 0, EPS);
    mesh_free(&m);
    /* "" is BEGIN; FIRST is BEGIN along the line */
    Mesh begin = text_mesh(e, "string \"HELLO\""), empty = text_mesh(e, "string \"HELLO\" fontStyle FontStyle { justify \"\" }"),
         first_major = text_mesh(e, "string \"HELLO\" fontStyle FontStyle { justify [\"FIRST\" \"FIRST\"] }");
    assert_int_equal(begin.vertex_count, empty.vertex_count);
    assert_memory_equal(begin.positions, empty.positions, begin.vertex_count * 3 * sizeof(float));
    assert_memory_equal(begin.positions, first_major.positions, begin.vertex_count * 3 * sizeof(float));
    mesh_free(&begin);
    mesh_free(&empty);
    mesh_free(&first_major);
}

/* 6.20.3: leftToRight FALSE advances the characters toward -X: "HI"
 * right to left is "IH" left to right, moved. */
static void test_right_to_left_order(void **state)
{
    Env *e = *state;
    Mesh rtl = text_mesh(e, "string \"HI\" fontStyle FontStyle { leftToRight FALSE }"), ltr = text_mesh(e, "string \"IH\"");
    Box a = box_of(&rtl), b = box_of(&ltr);
    near(a.hi[0] - a.lo[0], b.hi[0] - b.lo[0], EPS);
    assert_int_equal(rtl.vertex_count, ltr.vertex_count);
    /* the same vertices, up to the move, in some order */
    for (uint32_t k = 0; k < rtl.vertex_count; k++) {
        double x = rtl.positions[3 * k] - a.lo[0], y = rtl.positions[3 * k + 1];
        bool found = false;
        for (uint32_t j = 0; j < ltr.vertex_count && !found; j++)
            found = fabs(ltr.positions[3 * j] - b.lo[0] - x) < EPS && fabs(ltr.positions[3 * j + 1] - y) < EPS;
        assert_true(found);
    }
    mesh_free(&rtl);
    mesh_free(&ltr);
}

/* 6.20.1: baselines size * spacing apart, downward when topToBottom,
 * upward when not; Table 6.4: the block's minor alignment. */
static void test_lines_and_minor_justification(void **state)
{
    Env *e = *state;
    Reference r;
    reference_open(&r);
    double h[4], g[4];
    reference_box(&r, 'H', h);
    reference_box(&r, 'g', g);
    reference_close(&r);
    Mesh m = text_mesh(e, "string [\"H\" \"H\"] fontStyle FontStyle { size 1.5 spacing 2 }");
    Box b = box_of(&m);
    near(b.hi[1], h[3] * 1.5, EPS);       /* FIRST: the first baseline at 0 */
    near(b.lo[1], h[1] * 1.5 - 3, EPS);   /* the second 1.5 * 2 below */
    mesh_free(&m);
    m = text_mesh(e, "string [\"H\" \"H\"] fontStyle FontStyle { size 1.5 spacing 2 topToBottom FALSE }");
    b = box_of(&m);
    near(b.lo[1], h[1] * 1.5, EPS);
    near(b.hi[1], h[3] * 1.5 + 3, EPS);
    mesh_free(&m);
    /* spacing 0: the lines on one another */
    m = text_mesh(e, "string [\"H\" \"H\"] fontStyle FontStyle { spacing 0 }");
    b = box_of(&m);
    near(b.hi[1] - b.lo[1], h[3] - h[1], EPS);
    mesh_free(&m);
    /* spacing 0: the lines still go down, for the minor alignment too */
    m = text_mesh(e, "string [\"H\" \"H\"] fontStyle FontStyle { spacing 0 justify [\"BEGIN\" \"BEGIN\"] }");
    b = box_of(&m);
    near(b.hi[1], 0, EPS);
    mesh_free(&m);
    m = text_mesh(e, "string [\"H\" \"H\"] fontStyle FontStyle { spacing 0 justify [\"BEGIN\" \"END\"] }");
    b = box_of(&m);
    near(b.lo[1], 0, EPS);
    mesh_free(&m);
    /* BEGIN: the first line's top at 0; END: the last line's bottom */
    m = text_mesh(e, "string [\"H\" \"g\"] fontStyle FontStyle { justify [\"BEGIN\" \"BEGIN\"] }");
    b = box_of(&m);
    near(b.hi[1], 0, EPS);
    near(b.lo[1], -h[3] - 1 + g[1], EPS);
    mesh_free(&m);
    m = text_mesh(e, "string [\"H\" \"g\"] fontStyle FontStyle { justify [\"BEGIN\" \"END\"] }");
    b = box_of(&m);
    near(b.lo[1], 0, EPS);
    near(b.hi[1], h[3] + 1 - g[1], EPS);
    mesh_free(&m);
    m = text_mesh(e, "string [\"H\" \"g\"] fontStyle FontStyle { justify [\"BEGIN\" \"MIDDLE\"] }");
    b = box_of(&m);
    near(b.lo[1] + b.hi[1], 0, EPS);
    mesh_free(&m);
    /* topToBottom FALSE: BEGIN is the first line's bottom */
    m = text_mesh(e, "string [\"H\" \"g\"] fontStyle FontStyle { justify [\"BEGIN\" \"BEGIN\"] topToBottom FALSE }");
    b = box_of(&m);
    near(b.lo[1], 0, EPS);
    mesh_free(&m);
}

/* 6.20.3 vertical text: characters down the column, columns toward +X;
 * Table 6.3 (BEGIN: the top at 0) and 6.5 (FIRST as BEGIN: the first
 * column's left edge at 0). */
static void test_vertical_text(void **state)
{
    Env *e = *state;
    Mesh one = text_mesh(e, "string \"H\" fontStyle FontStyle { horizontal FALSE }");
    Box h = box_of(&one);
    near(h.hi[1], 0, EPS);
    near(h.lo[0], 0, EPS);
    mesh_free(&one);
    Mesh m = text_mesh(e, "string \"HH\" fontStyle FontStyle { horizontal FALSE }");
    Box b = box_of(&m);
    near(b.hi[1], 0, EPS);
    assert_true(b.lo[1] < h.lo[1] - (h.hi[1] - h.lo[1])); /* two glyphs down */
    near(b.hi[0] - b.lo[0], h.hi[0] - h.lo[0], EPS);        /* one above the other */
    mesh_free(&m);
    m = text_mesh(e, "string [\"H\" \"H\"] fontStyle FontStyle { horizontal FALSE spacing 1.5 }");
    b = box_of(&m);
    near(b.lo[0], 0, EPS);
    near(b.hi[0], h.hi[0] + 1.5, EPS);
    mesh_free(&m);
    /* length along the column */
    m = text_mesh(e, "string \"HH\" length 5 fontStyle FontStyle { horizontal FALSE }");
    b = box_of(&m);
    near(b.hi[1] - b.lo[1], 5, EPS);
    mesh_free(&m);
    /* topToBottom FALSE: upward, BEGIN the bottom at 0 */
    m = text_mesh(e, "string \"HH\" fontStyle FontStyle { horizontal FALSE topToBottom FALSE }");
    near(box_of(&m).lo[1], 0, EPS);
    mesh_free(&m);
}

/* 6.47.3: the texture's origin at the first string's origin, the font
 * height one unit, S to the right and T up. */
static void test_texture_coordinates(void **state)
{
    Env *e = *state;
    Reference r;
    reference_open(&r);
    double h[4];
    reference_box(&r, 'H', h);
    double advance = reference_advance(&r, 'H');
    reference_close(&r);
    Mesh m = text_mesh(e, "string [\"HH\" \"H\"] fontStyle FontStyle { size 2 }");
    assert_non_null(m.texcoords);
    /* the pen starts at -h[0] * 2 (the ink's left edge is at 0) */
    for (uint32_t k = 0; k < m.vertex_count; k++) {
        near(m.texcoords[2 * k], (m.positions[3 * k] + h[0] * 2) / 2, EPS);
        near(m.texcoords[2 * k + 1], m.positions[3 * k + 1] / 2, EPS);
    }
    mesh_free(&m);
    /* MIDDLE: the origin moves with the first string */
    m = text_mesh(e, "string \"HH\" fontStyle FontStyle { justify \"MIDDLE\" }");
    double start = -(h[0] + advance + h[2]) / 2; /* the pen's start */
    for (uint32_t k = 0; k < m.vertex_count; k++)
        near(m.texcoords[2 * k], m.positions[3 * k] - start, EPS);
    mesh_free(&m);
}

/* UTF-8 (6.47.2): a two-byte character is its own glyph; bytes that are
 * not UTF-8 draw U+FFFD; control characters take no room. */
static void test_utf8_strings(void **state)
{
    Env *e = *state;
    Mesh plain = text_mesh(e, "string \"e\""), accented = text_mesh(e, "string \"\xc3\xa9\"");
    assert_true(box_of(&accented).hi[1] > box_of(&plain).hi[1] + 0.1);
    mesh_free(&plain);
    mesh_free(&accented);
    Mesh bad = text_mesh(e, "string \"\xff\""), replacement = text_mesh(e, "string \"\xef\xbf\xbd\"");
    assert_true(bad.vertex_count > 0);
    assert_int_equal(bad.vertex_count, replacement.vertex_count);
    assert_memory_equal(bad.positions, replacement.positions, bad.vertex_count * 3 * sizeof(float));
    mesh_free(&bad);
    mesh_free(&replacement);
    Mesh a = text_mesh(e, "string \"AB\""), tab = text_mesh(e, "string \"A\tB\"");
    assert_int_equal(a.vertex_count, tab.vertex_count);
    assert_memory_equal(a.positions, tab.positions, a.vertex_count * 3 * sizeof(float));
    mesh_free(&a);
    mesh_free(&tab);
}

static bool same_mesh(const Mesh *a, const Mesh *b)
{
    return a->vertex_count == b->vertex_count &&
           memcmp(a->positions, b->positions, a->vertex_count * 3 * sizeof(float)) == 0;
}

static bool warned(const Env *e, const char *fragment)
{
    for (size_t k = 0; k < e->warnings.count; k++)
        if (strstr(e->warnings.items[k].message, fragment))
            return true;
    return false;
}

/* 6.20.2: the first supported family; unknown ones warned of once and
 * passed over; none supported: SERIF. Styles and their fallback. */
static void test_families_and_styles(void **state)
{
    Env *e = *state;
    Mesh serif = text_mesh(e, "string \"Hag\""), sans = text_mesh(e, "string \"Hag\" fontStyle FontStyle { family \"SANS\" }"),
         mono = text_mesh(e, "string \"Hag\" fontStyle FontStyle { family \"TYPEWRITER\" }");
    assert_int_equal(e->warnings.count, 0);
    assert_false(same_mesh(&serif, &sans));
    assert_false(same_mesh(&serif, &mono));
    assert_false(same_mesh(&sans, &mono));
    Mesh m = text_mesh(e, "string \"Hag\" fontStyle FontStyle { family [\"No Such Font\" \"SANS\"] }");
    assert_true(same_mesh(&m, &sans));
    assert_int_equal(e->warnings.count, 1);
    assert_true(warned(e, "\"No Such Font\" is not installed; SANS is used"));
    assert_int_equal(e->warnings.items[0].line, 2);
    mesh_free(&m);
    /* asked again: not warned again */
    m = text_mesh(e, "string \"Hag\" fontStyle FontStyle { family [\"No Such Font\" \"SANS\"] }");
    assert_int_equal(e->warnings.count, 1);
    mesh_free(&m);
    m = text_mesh(e, "string \"Hag\" fontStyle FontStyle { family [\"No Such Font\" \"Nor This\"] }");
    assert_true(same_mesh(&m, &serif));
    assert_true(warned(e, "\"No Such Font\", \"Nor This\" are not installed; SERIF is used"));
    mesh_free(&m);
    /* a family installed by name, and case-sensitive generic names */
    m = text_mesh(e, "string \"Hag\" fontStyle FontStyle { family \"DejaVu Sans\" }");
    assert_true(same_mesh(&m, &sans));
    mesh_free(&m);
    size_t before = e->warnings.count;
    m = text_mesh(e, "string \"Hag\" fontStyle FontStyle { family \"sans\" }");
    assert_int_equal(e->warnings.count, before + 1);
    mesh_free(&m);
    /* "" is PLAIN; BOLD is wider; an unknown style is PLAIN, warned of */
    Mesh empty_style = text_mesh(e, "string \"Hag\" fontStyle FontStyle { style \"\" family [] }");
    assert_true(same_mesh(&empty_style, &serif));
    mesh_free(&empty_style);
    Mesh bold = text_mesh(e, "string \"Hag\" fontStyle FontStyle { style \"BOLD\" }");
    assert_true(box_of(&bold).hi[0] > box_of(&serif).hi[0]);
    Mesh italic = text_mesh(e, "string \"Hag\" fontStyle FontStyle { style \"ITALIC\" }"),
         bold_italic = text_mesh(e, "string \"Hag\" fontStyle FontStyle { style \"BOLDITALIC\" }");
    assert_false(same_mesh(&italic, &serif));
    assert_false(same_mesh(&bold_italic, &bold));
    assert_false(same_mesh(&bold_italic, &italic));
    m = text_mesh(e, "string \"Hag\" fontStyle FontStyle { style \"HEAVY\" }");
    assert_true(same_mesh(&m, &serif));
    assert_true(warned(e, "style \"HEAVY\" is not PLAIN, BOLD, ITALIC or BOLDITALIC"));
    mesh_free(&m);
    mesh_free(&bold);
    mesh_free(&italic);
    mesh_free(&bold_italic);
    mesh_free(&serif);
    mesh_free(&sans);
    mesh_free(&mono);
}

/* Bad values: bounded, defaulted, never a crash. */
static void test_bounds_and_bad_values(void **state)
{
    Env *e = *state;
    Mesh m = text_mesh(e, "string []");
    assert_int_equal(m.vertex_count, 0);
    mesh_free(&m);
    m = text_mesh(e, "string [\"\" \"   \"]");
    assert_int_equal(m.vertex_count, 0);
    mesh_free(&m);
    /* size out of range (6.20.1: > 0) is the default */
    Mesh one = text_mesh(e, "string \"H\""), zero = text_mesh(e, "string \"H\" fontStyle FontStyle { size 0 }"),
         negative = text_mesh(e, "string \"H\" fontStyle FontStyle { size -2 }");
    assert_true(same_mesh(&one, &zero));
    assert_true(same_mesh(&one, &negative));
    mesh_free(&one);
    mesh_free(&zero);
    mesh_free(&negative);
    /* a huge length is bounded */
    m = text_mesh(e, "string \"HI\" length 1e30");
    near(box_of(&m).hi[0], 1e6, 1);
    mesh_free(&m);
    /* a bad justify value: the default, warned of; VRML 1.0's names read
     * as 6.20.3's, warned of too */
    size_t before = e->warnings.count;
    m = text_mesh(e, "string \"HI\" fontStyle FontStyle { justify \"SIDEWAYS\" }");
    near(box_of(&m).lo[0], 0, EPS);
    assert_int_equal(e->warnings.count, before + 1);
    mesh_free(&m);
    m = text_mesh(e, "string \"HI\" fontStyle FontStyle { justify [\"CENTER\" \"BEGIN\"] }");
    near(box_of(&m).lo[0] + box_of(&m).hi[0], 0, EPS);
    near(box_of(&m).hi[1], 0, EPS);
    assert_int_equal(e->warnings.count, before + 2);
    assert_true(warned(e, "LEFT, CENTER and RIGHT are VRML 1.0's"));
    mesh_free(&m);
    /* more characters than drawn: the first 100,000, and a warning */
    size_t n = 150000;
    char *body = malloc(n + 16);
    strcpy(body, "string \"");
    memset(body + 8, '-', n); /* a hyphen: a few vertices */
    strcpy(body + 8 + n, "\"");
    m = text_mesh(e, body);
    assert_true(warned(e, "more than 100000 characters and lines"));
    Mesh i = text_mesh(e, "string \"-\"");
    /* the line counts as one of the 100,000 */
    assert_true(i.vertex_count * 99999 < 2000000);
    assert_int_equal(m.vertex_count, i.vertex_count * 99999);
    mesh_free(&i);
    mesh_free(&m);
    free(body);
    /* the same node built again (a Script's string): not warned again */
    Parsed parsed;
    parsed_text(&parsed, "#VRML V2.0 utf8\nText { string \"x\" fontStyle FontStyle { justify \"SIDEWAYS\" } }\n");
    before = e->warnings.count;
    for (int k = 0; k < 3; k++) {
        assert_true(mesh_build(top_node(parsed.scene, 0), e->fonts, &m, &e->warnings, "t.wrl"));
        mesh_free(&m);
    }
    assert_int_equal(e->warnings.count, before + 1);
    parsed_free(&parsed);
    /* glyphs of many vertices: bounded by the vertices, 2,000,000 */
    n = 20000;
    body = malloc(3 * n + 64);
    char *p = body + sprintf(body, "fontStyle FontStyle { family \"SANS\" } string \"");
    for (size_t k = 0; k < n; k++)
        p += sprintf(p, "\xe2\x98\x83"); /* U+2603, hundreds of vertices */
    strcpy(p, "\"");
    m = text_mesh(e, body);
    assert_true(m.vertex_count > 1000000 && m.vertex_count <= 2000000);
    assert_true(warned(e, "glyphs of more than 2000000 vertices"));
    mesh_free(&m);
    free(body);
    /* a family list of thousands of unknown names: the first 16 tried */
    n = 5000;
    body = malloc(16 * n + 64);
    p = body + sprintf(body, "string \"H\" fontStyle FontStyle { family [");
    for (size_t k = 0; k < n; k++)
        p += sprintf(p, "\"Nope%zu\" ", k);
    strcpy(p, "] }");
    m = text_mesh(e, body);
    assert_true(warned(e, "\"Nope15\" are not installed; SERIF is used"));
    assert_false(warned(e, "Nope16"));
    mesh_free(&m);
    free(body);
}

/* A contour that passes through its own start point: a corner like any
 * other (FreeType ends each contour back at its start, and only that
 * last point is the closing one). Two triangles of area 0.5 each, in
 * ems of 100 units. */
static void test_contour_through_its_start(void **state)
{
    (void)state;
    FT_Vector points[] = { { 0, 0 }, { 100, 0 }, { 100, 100 }, { 0, 0 }, { -100, 0 }, { -100, -100 } };
    char tags[] = { 1, 1, 1, 1, 1, 1 };
    short ends[] = { 5 };
    FT_Outline o = { .n_contours = 1, .n_points = 6, .points = points, .tags = tags, .contours = ends };
    GlyphShape shape;
    assert_true(glyph_shape(&o, 100, &shape));
    double area = 0;
    for (uint32_t t = 0; t < shape.index_count; t += 3) {
        const float *a = &shape.points[2 * shape.triangles[t]], *b = &shape.points[2 * shape.triangles[t + 1]],
                    *c = &shape.points[2 * shape.triangles[t + 2]];
        area += ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
    }
    near(area, 1.0, 1e-6);
    free(shape.points);
    free(shape.triangles);
}

/* No Fonts: Text is empty, nothing else breaks. */
static void test_without_fonts(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, "#VRML V2.0 utf8\nText { string \"A\" }\n");
    Mesh m;
    assert_true(mesh_build(top_node(p.scene, 0), NULL, &m, NULL, NULL));
    assert_int_equal(m.vertex_count, 0);
    parsed_free(&p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_size_scales_the_em, env_setup, env_teardown),
        cmocka_unit_test_setup_teardown(test_glyph_area_matches_outline, env_setup, env_teardown),
        cmocka_unit_test_setup_teardown(test_length_stretches_each_line, env_setup, env_teardown),
        cmocka_unit_test_setup_teardown(test_max_extent_compresses, env_setup, env_teardown),
        cmocka_unit_test_setup_teardown(test_major_justification, env_setup, env_teardown),
        cmocka_unit_test_setup_teardown(test_right_to_left_order, env_setup, env_teardown),
        cmocka_unit_test_setup_teardown(test_lines_and_minor_justification, env_setup, env_teardown),
        cmocka_unit_test_setup_teardown(test_vertical_text, env_setup, env_teardown),
        cmocka_unit_test_setup_teardown(test_texture_coordinates, env_setup, env_teardown),
        cmocka_unit_test_setup_teardown(test_utf8_strings, env_setup, env_teardown),
        cmocka_unit_test_setup_teardown(test_families_and_styles, env_setup, env_teardown),
        cmocka_unit_test_setup_teardown(test_bounds_and_bad_values, env_setup, env_teardown),
        cmocka_unit_test(test_without_fonts),
        cmocka_unit_test(test_contour_through_its_start),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
