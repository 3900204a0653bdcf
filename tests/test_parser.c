#define _POSIX_C_SOURCE 200809L /* mkdtemp, mkstemp, truncate */
/* Parser behaviour against the grammar (Annex A) and concepts (4.6-4.10).
 * Each expectation comes from the spec text, worked by hand. */
#include "test_util.h"

#include <stdlib.h>
#include <unistd.h>
#include <zlib.h>

#define HDR "#VRML V2.0 utf8\n"

static void test_header(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, "#VRML V2.0 utf8 anything here is ignored\n");
    assert_non_null(p.scene);
    assert_int_equal(p.scene->statements.count, 0);
    parsed_free(&p);
    expect_error("#VRML V1.0 ascii\nSeparator {}\n", 1, "found '#VRML V1.0 ascii'");
    expect_error("", 1, "found an empty file");
    expect_error("#X3D V3.0 utf8\n", 1, "expected the header '#VRML V2.0 utf8'");
    expect_error("#VRML V2.0 utf16\n", 1, "found '#VRML V2.0 utf16'");
}

/* A.1.2: commas and CR are whitespace, '#' starts a comment. */
static void test_whitespace_comments_crlf(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, "#VRML V2.0 utf8\r\n# comment { [\r\nTransform{translation 1,2,3#c\r\n"
                    "scale 2 2 2}\r\nBad");
    /* the error on line 4 (CRLF counted once) proves the line counting */
    const Diag *d = first_diag(&p, DIAG_ERROR);
    assert_non_null(d);
    assert_int_equal(d->line, 5);
    assert_int_equal(d->col, 1);
    parsed_free(&p);
    parsed_text(&p, HDR "Transform{translation 1,2,3#c\r\nscale 2,2 2}");
    assert_non_null(p.scene);
    const Node *t = top_node(p.scene, 0);
    const Value *tr = field_of(t, "translation");
    assert_true(tr->u.v[0] == 1.0f && tr->u.v[1] == 2.0f && tr->u.v[2] == 3.0f);
    assert_true(field_of(t, "scale")->u.v[1] == 2.0f);
    parsed_free(&p);
    /* old Mac line ends: a lone CR ends a line */
    parsed_text(&p, "#VRML V2.0 utf8\rGroup {}\r\rWrong {}");
    d = first_diag(&p, DIAG_ERROR);
    assert_non_null(d);
    assert_int_equal(d->line, 4);
    parsed_free(&p);
}

static void test_numbers_and_types(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, HDR
                "Switch { whichChoice 0x1F }\n"
                "Switch { whichChoice -0XA }\n"
                "Sphere { radius .5e1 }\n"
                "TimeSensor { cycleInterval 1e-3 startTime 1234567890.125 loop TRUE }\n"
                "Material { diffuseColor +1. 0.5 -0 }\n");
    assert_non_null(p.scene);
    assert_int_equal(field_of(top_node(p.scene, 0), "whichChoice")->u.i, 31);
    assert_int_equal(field_of(top_node(p.scene, 1), "whichChoice")->u.i, -10);
    assert_true(field_of(top_node(p.scene, 2), "radius")->u.f == 5.0f);
    const Node *ts = top_node(p.scene, 3);
    assert_true(field_of(ts, "cycleInterval")->u.t == 1e-3);
    assert_true(field_of(ts, "startTime")->u.t == 1234567890.125);
    assert_true(field_of(ts, "loop")->u.b);
    const Value *c = field_of(top_node(p.scene, 4), "diffuseColor");
    assert_true(c->u.v[0] == 1.0f && c->u.v[1] == 0.5f && c->u.v[2] == 0.0f);
    parsed_free(&p);
    expect_error(HDR "Switch { whichChoice 1.5 }", 2, "expected an integer");
    expect_error(HDR "Switch { whichChoice 2147483648 }", 2, "out of range");
    expect_error(HDR "Sphere { radius 1e39 }", 2, "out of range");
    expect_error(HDR "Sphere { radius 1x }", 2, "expected a number");
    expect_error(HDR "Sphere { radius TRUE }", 2, "expected a number (SFFloat), found 'TRUE'");
    expect_error(HDR "TimeSensor { loop 1 }", 2, "expected TRUE or FALSE");
}

/* 5.9: \" and \\ are the escapes; strings may span lines and hold '#'. */
static void test_strings(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, HDR "WorldInfo { title \"a \\\"q\\\" \\\\ # b\nc\" info [ \"x\" \"\" ] }\nBad");
    const Diag *d = first_diag(&p, DIAG_ERROR);
    assert_non_null(d);
    assert_int_equal(d->line, 4); /* the newline inside the string counts */
    parsed_free(&p);
    parsed_text(&p, HDR "WorldInfo { title \"a \\\"q\\\" \\\\ # b\nc\" info [ \"x\" \"\" ] }");
    const Node *w = top_node(p.scene, 0);
    assert_string_equal(field_of(w, "title")->u.s, "a \"q\" \\ # b\nc");
    const Value *info = field_of(w, "info");
    assert_int_equal(info->u.mf.count, 2);
    assert_string_equal(((char **)info->u.mf.data)[0], "x");
    assert_string_equal(((char **)info->u.mf.data)[1], "");
    parsed_free(&p);
    expect_error(HDR "WorldInfo { title \"open", 2, "unterminated string");
}

/* A.4: an MF value is one SF value or a bracketed list. */
static void test_mf_with_and_without_brackets(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, HDR "Coordinate { point 1 2 3 }\nCoordinate { point [ 1 2 3, 4 5 6 ] }\n"
                        "Coordinate { point [] }\nIndexedFaceSet { coordIndex [0 1 2 -1] }\n");
    assert_non_null(p.scene);
    const Value *a = field_of(top_node(p.scene, 0), "point");
    assert_int_equal(a->u.mf.count, 1);
    const Value *b = field_of(top_node(p.scene, 1), "point");
    assert_int_equal(b->u.mf.count, 2);
    assert_true(((float *)b->u.mf.data)[5] == 6.0f);
    assert_int_equal(field_of(top_node(p.scene, 2), "point")->u.mf.count, 0);
    const Value *ci = field_of(top_node(p.scene, 3), "coordIndex");
    assert_int_equal(ci->u.mf.count, 4);
    assert_int_equal(((int32_t *)ci->u.mf.data)[3], -1);
    parsed_free(&p);
    expect_error(HDR "Coordinate { point [ 1 2 3, 4 5 ] }", 2, "expected a number (SFVec3f), found ']'");
    expect_error(HDR "Coordinate { point [ 1 2 3", 2, "expected ']', found end of file");
}

/* 5.5: SFImage width height components pixels. */
static void test_sfimage(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, HDR "PixelTexture { image 2 1 3 0xFF0000 0x00ff00 }");
    assert_non_null(p.scene);
    const Value *img = field_of(top_node(p.scene, 0), "image");
    assert_int_equal(img->u.img.width, 2);
    assert_int_equal(img->u.img.height, 1);
    assert_int_equal(img->u.img.components, 3);
    assert_int_equal(img->u.img.pixels[0], 0xFF0000);
    assert_int_equal(img->u.img.pixels[1], 0x00FF00);
    parsed_free(&p);
    expect_error(HDR "PixelTexture { image 2 2 1 0xFF 0x00 0x10 }", 2, "expected an SFImage pixel");
    expect_error(HDR "PixelTexture { image 1 1 5 0 }", 2, "components 0-4");
    /* a huge size in a short file fails on the missing pixels, at once */
    expect_error(HDR "PixelTexture { image 100000 100000 4 0 }", 2, "expected an SFImage pixel");
}

/* 4.6.2: USE is the same node, not a copy; USE needs a DEF before it. */
static void test_def_use(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, HDR "DEF M Material { diffuseColor 1 0 0 }\n"
                        "Shape { appearance Appearance { material USE M } }\n"
                        "DEF M Material {}\n"
                        "Shape { appearance Appearance { material USE M } }\n");
    assert_non_null(p.scene);
    const Node *m1 = top_node(p.scene, 0), *m2 = top_node(p.scene, 2);
    const Node *a1 = field_of(top_node(p.scene, 1), "appearance")->u.node;
    const Node *a2 = field_of(top_node(p.scene, 3), "appearance")->u.node;
    assert_ptr_equal(field_of(a1, "material")->u.node, m1);
    /* a later DEF of the same name hides the earlier one */
    assert_ptr_equal(field_of(a2, "material")->u.node, m2);
    parsed_free(&p);
    expect_error(HDR "Group { children USE Nope }", 2, "USE of unknown node name 'Nope'");
    expect_error(HDR "Group { children [ USE G ] }\nDEF G Group {}", 2, "unknown node name 'G'");
}

static void test_unknown_and_misplaced(void **state)
{
    (void)state;
    expect_error(HDR "Transform {\n  translate 1 2 3\n}", 3, "unknown field 'translate' in Transform");
    expect_error(HDR "Frobnicator {}", 2, "unknown node type 'Frobnicator'");
    expect_error(HDR "Transform { [ }", 2, "expected a field name or '}' in Transform, found '['");
    expect_error(HDR "Transform { children [ Group {} }", 2, "expected a node");
    Parsed p;
    /* a node where the spec does not allow its kind is a warning */
    parsed_text(&p, HDR "Group { children Box {} }\nShape { geometry Material {} }");
    assert_non_null(p.scene);
    const Diag *w = first_diag(&p, DIAG_WARNING);
    assert_non_null(w);
    assert_int_equal(w->line, 2);
    assert_non_null(strstr(w->message, "Box node is not allowed in Group.children"));
    assert_int_equal(p.diags.warnings, 2);
    parsed_free(&p);
}

/* 4.10.2: ROUTE ends exist, eventOut -> eventIn, types equal; set_x and
 * x_changed name the ends of exposedField x. */
static void test_routes(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, HDR "DEF T TimeSensor {}\nDEF I ScalarInterpolator {}\nDEF L PointLight {}\n"
                        "ROUTE T.fraction_changed TO I.set_fraction\n"
                        "ROUTE I.value_changed TO L.set_intensity\n"
                        "ROUTE I.value_changed TO L.intensity\n"
                        "ROUTE L.intensity_changed TO L.ambientIntensity\n");
    assert_non_null(p.scene);
    assert_int_equal(p.scene->route_count, 4);
    const Route *r = p.scene->statements.items[4].u.route;
    assert_ptr_equal(r->to, top_node(p.scene, 2));
    assert_string_equal(r->to->type->fields[r->to_field].name, "intensity");
    parsed_free(&p);
    const char *nodes = HDR "DEF T TimeSensor {}\nDEF L PointLight {}\n";
    char buf[512];
    snprintf(buf, sizeof buf, "%sROUTE T.fraction_changed TO L.set_on\n", nodes);
    expect_error(buf, 4, "ROUTE type mismatch: T.fraction_changed is SFFloat, L.set_on is SFBool");
    snprintf(buf, sizeof buf, "%sROUTE T.set_startTime TO L.set_on\n", nodes);
    expect_error(buf, 4, "has no eventOut 'set_startTime'");
    snprintf(buf, sizeof buf, "%sROUTE T.isActive TO L.isActive\n", nodes);
    expect_error(buf, 4, "has no eventIn 'isActive'");
    snprintf(buf, sizeof buf, "%sROUTE X.isActive TO L.on\n", nodes);
    expect_error(buf, 4, "unknown node name 'X'");
    snprintf(buf, sizeof buf, "%sROUTE T.isActive FROM L.on\n", nodes);
    expect_error(buf, 4, "expected TO");
    expect_error(HDR "DEF S Script { field SFBool f TRUE }\nDEF L PointLight {}\nROUTE S.f TO L.on",
                 4, "expected an eventOut of S (Script), found field 'f'");
}

/* 4.8: PROTO declarations, IS, instances that own a copy of the body. */
static void test_proto_instances(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, HDR
                "PROTO Lamp [ exposedField SFFloat level 0.5 field SFColor tint 1 1 0 ] {\n"
                "  DEF Inner PointLight { intensity IS level color IS tint }\n"
                "}\n"
                "DEF A Lamp { level 0.25 }\n"
                "DEF B Lamp {}\n"
                "ROUTE A.level_changed TO B.set_level\n");
    assert_non_null(p.scene);
    Node *a = top_node(p.scene, 0), *b = top_node(p.scene, 1);
    assert_non_null(a->instance);
    assert_non_null(b->instance);
    Node *la = a->instance->roots[0], *lb = b->instance->roots[0];
    assert_ptr_not_equal(la, lb); /* each instance owns its copy */
    assert_string_equal(la->type->name, "PointLight");
    assert_true(field_of(la, "intensity")->u.f == 0.25f);
    assert_true(field_of(lb, "intensity")->u.f == 0.5f);
    assert_true(field_of(lb, "color")->u.v[2] == 0.0f);
    /* the instance's kind is its first body node's: a children node */
    assert_true(node_kinds(a) & NK_CHILD);
    assert_int_equal(a->instance->link_count, 2);
    parsed_free(&p);
}

static void test_proto_nested_and_instance_of_instance(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, HDR
                "PROTO Inner [ field SFFloat r 1 ] { Sphere { radius IS r } }\n"
                "PROTO Outer [ field SFFloat size 2 ] {\n"
                "  PROTO Local [ field SFFloat r 3 ] { Inner { r IS r } }\n"
                "  Shape { geometry Local { r IS size } }\n"
                "}\n"
                "Outer { size 7 }\n");
    assert_non_null(p.scene);
    Node *o = top_node(p.scene, 0);
    Node *shape = o->instance->roots[0];
    Node *local = field_of(shape, "geometry")->u.node;
    assert_non_null(local->instance);
    Node *inner = local->instance->roots[0];
    Node *sphere = inner->instance->roots[0];
    assert_string_equal(sphere->type->name, "Sphere");
    assert_true(field_of(sphere, "radius")->u.f == 7.0f);
    /* Outer's kind comes through two levels to Sphere's: geometry only in
     * Local; Outer itself is a Shape */
    assert_true(node_kinds(local) & NK_GEOMETRY);
    parsed_free(&p);
}

static void test_proto_errors(void **state)
{
    (void)state;
    expect_error(HDR "PROTO P [ field SFBool b TRUE ] { Group { children IS b } }", 2, "incompatible PROTO interface");
    expect_error(HDR "PROTO P [ eventIn SFFloat e ] { Sphere { radius IS e } }", 2, "incompatible PROTO interface");
    expect_error(HDR "PROTO P [ ] { Group { children IS nothing } }", 2, "no interface member 'nothing'");
    expect_error(HDR "PROTO P [ field SFBool x TRUE\n field SFInt32 x 1 ] { Group {} }", 3, "conflicts");
    expect_error(HDR "PROTO P [ ] { }", 2, "has no node in its body");
    expect_error(HDR "PROTO P [ ] { Group {} }\nP { x 1 }", 3, "unknown field 'x' in P");
    expect_error(HDR "Group { children IS x }", 2, "IS is only allowed inside a PROTO body");
    /* a PROTO's body has its own DEF names */
    expect_error(HDR "DEF G Group {}\nPROTO P [ ] { Group { children USE G } }", 3, "unknown node name 'G'");
}

/* A PROTO that instantiates itself: a diagnostic, never a stack overflow. */
static void test_proto_self_instantiation_bounded(void **state)
{
    (void)state;
    /* reported where the body instantiates it again */
    expect_error(HDR "PROTO Loop [ ] { Group { children Loop {} } }\nLoop {}", 2, "PROTO Loop expands more than 64 levels deep");
    /* exponential expansion: 10^6 Shapes and their Groups are past the
     * bound, reported at the instance being expanded when it is reached */
    expect_error(HDR
                 "PROTO A [] { Group { children [ Shape {} Shape {} Shape {} Shape {} Shape {} Shape {} Shape {} Shape {} Shape {} Shape {} ] } }\n"
                 "PROTO B [] { Group { children [ A {} A {} A {} A {} A {} A {} A {} A {} A {} A {} ] } }\n"
                 "PROTO C [] { Group { children [ B {} B {} B {} B {} B {} B {} B {} B {} B {} B {} ] } }\n"
                 "PROTO D [] { Group { children [ C {} C {} C {} C {} C {} C {} C {} C {} C {} C {} ] } }\n"
                 "PROTO E [] { Group { children [ D {} D {} D {} D {} D {} D {} D {} D {} D {} D {} ] } }\n"
                 "PROTO F [] { Group { children [ E {} E {} E {} E {} E {} E {} E {} E {} E {} E {} ] } }\n"
                 "F {}\n", 3, "PROTO expansion makes more than 1000000 nodes");
}

static void test_nesting_bound(void **state)
{
    (void)state;
    size_t depth = 5000;
    char *text = malloc(depth * 24 + 64);
    assert_non_null(text);
    char *p = text + sprintf(text, HDR);
    for (size_t k = 0; k < depth; k++)
        p += sprintf(p, "Group { children ");
    strcpy(p, "\n");
    expect_error(text, 2, "nesting deeper than 200 levels");
    /* PROTOs declared inside PROTO bodies count too */
    p = text + sprintf(text, HDR);
    for (size_t k = 0; k < depth; k++)
        p += sprintf(p, "PROTO A [] { ");
    strcpy(p, "\n");
    expect_error(text, 2, "nesting deeper than 200 levels");
    free(text);
}

/* 6.40: Script declarations; exposedField is not allowed. */
static void test_script(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, HDR "DEF S Script {\n"
                        "  eventIn SFFloat set_x\n  eventOut SFFloat x_out\n"
                        "  field SFNode self USE S\n  field MFFloat data [1 2]\n"
                        "  url \"javascript: function set_x(v) { x_out = v; }\"\n}\n"
                        "DEF T Script { field SFInt32 n 3 }\n"
                        "ROUTE S.x_out TO S.set_x\n");
    assert_non_null(p.scene);
    Node *s = top_node(p.scene, 0), *t = top_node(p.scene, 1);
    assert_ptr_equal(field_of(s, "self")->u.node, s);
    assert_int_equal(field_of(s, "data")->u.mf.count, 2);
    assert_int_equal(node_type_field(t->type, "set_x"), -1); /* types are per node */
    assert_int_equal(field_of(t, "n")->u.i, 3);
    parsed_free(&p);
    expect_error(HDR "Script {\n  exposedField SFBool v TRUE\n}", 3, "cannot declare an exposedField");
    expect_error(HDR "Script { eventIn SFBool a eventOut SFBool a }", 2, "conflicts");
    expect_error(HDR "Script { field SFBool url TRUE }", 2, "conflicts");
}

/* 4.9: EXTERNPROTO from #name in the same file and from a local file. */
static void test_externproto(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, HDR "PROTO Real [ field SFFloat r 2 ] { Sphere { radius IS r } }\n"
                        "EXTERNPROTO Alias [ field SFFloat r ] [ \"#Real\" ]\n"
                        "Shape { geometry Alias {} }\n");
    assert_non_null(p.scene);
    Node *g = field_of(top_node(p.scene, 0), "geometry")->u.node;
    assert_non_null(g->instance);
    assert_true(field_of(g->instance->roots[0], "radius")->u.f == 2.0f);
    parsed_free(&p);

    char dir[] = "/tmp/vrml-ext-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char lib[300], world[300];
    snprintf(lib, sizeof lib, "%s/lib.wrl", dir);
    snprintf(world, sizeof world, "%s/world.wrl", dir);
    FILE *f = fopen(lib, "w");
    assert_non_null(f);
    fputs(HDR "PROTO First [ field SFFloat h 1 ] { Box { size 1 IS h 1 } }\n", f);
    fclose(f);
    f = fopen(lib, "w");
    fputs(HDR "PROTO First [ field SFVec3f s 1 1 1 ] { Box { size IS s } }\n"
              "PROTO Second [ field SFFloat h 4 ] { Cylinder { height IS h } }\n", f);
    fclose(f);
    f = fopen(world, "w");
    fputs(HDR "EXTERNPROTO E1 [ field SFVec3f s ] \"lib.wrl\"\n"
              "EXTERNPROTO E2 [ field SFFloat h ] [ \"missing.wrl\" \"lib.wrl#Second\" ]\n"
              "EXTERNPROTO E3 [ field SFInt32 h ] \"lib.wrl#Second\"\n"
              "Shape { geometry E1 { s 1 2 3 } }\nShape { geometry E2 {} }\nShape { geometry E3 {} }\n", f);
    fclose(f);
    parsed_file(&p, world);
    assert_non_null(p.scene);
    Node *e1 = field_of(top_node(p.scene, 0), "geometry")->u.node;
    assert_true(field_of(e1->instance->roots[0], "size")->u.v[1] == 2.0f);
    Node *e2 = field_of(top_node(p.scene, 1), "geometry")->u.node;
    assert_true(field_of(e2->instance->roots[0], "height")->u.f == 4.0f);
    /* E3's interface does not match Second's: a warning, no body */
    Node *e3 = field_of(top_node(p.scene, 2), "geometry")->u.node;
    assert_null(e3->instance);
    const Diag *w = first_diag(&p, DIAG_WARNING);
    assert_non_null(w);
    assert_int_equal(w->line, 4);
    assert_non_null(strstr(w->message, "EXTERNPROTO E3 has no usable definition"));
    parsed_free(&p);

    /* a fragment that names an EXTERNPROTO that resolves to nothing: the
     * warning says so (not that the URL list is empty) */
    f = fopen(lib, "w");
    fputs(HDR "EXTERNPROTO Nowhere [ field SFFloat h ] \"absent.wrl\"\n", f);
    fclose(f);
    f = fopen(world, "w");
    fputs(HDR "EXTERNPROTO E4 [ field SFFloat h ] \"lib.wrl#Nowhere\"\nShape { geometry E4 {} }\n", f);
    fclose(f);
    parsed_file(&p, world);
    assert_non_null(p.scene);
    /* lib.wrl's own warning (the file is part of the world), then E4's */
    assert_int_equal(p.diags.warnings, 2);
    assert_non_null(strstr(p.diags.items[0].file, "lib.wrl"));
    assert_non_null(strstr(p.diags.items[0].message, "EXTERNPROTO Nowhere has no usable definition"));
    w = &p.diags.items[1];
    if (!strstr(w->message, "holds EXTERNPROTO Nowhere, which has no usable definition itself"))
        fprintf(stderr, "%s\n", w->message);
    assert_non_null(strstr(w->message, "holds EXTERNPROTO Nowhere, which has no usable definition itself"));
    parsed_free(&p);

    /* 4.9.3: without a fragment, the file's first PROTO, EXTERNPROTOs
     * excluded */
    f = fopen(lib, "w");
    fputs(HDR "EXTERNPROTO Nowhere [ field SFFloat h ] \"absent.wrl\"\n"
              "PROTO Real [ field SFFloat h 5 ] { Cylinder { height IS h } }\n", f);
    fclose(f);
    f = fopen(world, "w");
    fputs(HDR "EXTERNPROTO E5 [ field SFFloat h ] \"lib.wrl\"\nShape { geometry E5 {} }\n", f);
    fclose(f);
    parsed_file(&p, world);
    assert_non_null(p.scene);
    Node *e5 = field_of(top_node(p.scene, 0), "geometry")->u.node;
    assert_non_null(e5->instance);
    assert_true(field_of(e5->instance->roots[0], "height")->u.f == 5.0f);
    parsed_free(&p);
    unlink(lib);
    unlink(world);
    rmdir(dir);
}

/* Input may be gzip whatever its name says. */
static void test_gzip_input(void **state)
{
    (void)state;
    char path[] = "/tmp/vrml-gz-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    gzFile gz = gzopen(path, "wb");
    assert_non_null(gz);
    gzputs(gz, HDR "Transform { translation 4 5 6 }\n");
    gzclose(gz);
    Parsed p;
    parsed_file(&p, path);
    assert_non_null(p.scene);
    assert_true(field_of(top_node(p.scene, 0), "translation")->u.v[2] == 6.0f);
    parsed_free(&p);
    /* a truncated gzip stream is an error, not a short world */
    FILE *f = fopen(path, "r+b");
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    fclose(f);
    assert_int_equal(truncate(path, size - 12), 0);
    parsed_file(&p, path);
    assert_null(p.scene);
    parsed_free(&p);
    unlink(path);
    /* bytes in memory (a loader's data) are inflated too, gzip members one
     * after the other (RFC 1952 2.2) */
    const char *parts[2] = { HDR "Transform { translation 1 2 3 }\n", "Transform { translation 7 8 9 }\n" };
    unsigned char packed[1024];
    size_t used = 0;
    for (int k = 0; k < 2; k++) {
        z_stream z = { 0 };
        assert_int_equal(deflateInit2(&z, 6, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY), Z_OK);
        z.next_in = (Bytef *)parts[k];
        z.avail_in = (uInt)strlen(parts[k]);
        z.next_out = packed + used;
        z.avail_out = (uInt)(sizeof packed - used);
        assert_int_equal(deflate(&z, Z_FINISH), Z_STREAM_END);
        used = sizeof packed - z.avail_out;
        deflateEnd(&z);
    }
    parsed_bytes(&p, "packed.wrl", (const char *)packed, used);
    assert_non_null(p.scene);
    assert_true(field_of(top_node(p.scene, 1), "translation")->u.v[2] == 9.0f);
    parsed_free(&p);
    parsed_bytes(&p, "cut.wrl", (const char *)packed, used - 30);
    assert_null(p.scene);
    parsed_free(&p);
}

static Scene *parse_at(Parsed *p, const char *dir, const char *name)
{
    char path[400];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    parsed_file(p, path);
    return p->scene;
}

static void remove_files(const char *dir)
{
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

/* A file's EXTERNPROTOs naming it again, under other spellings of its
 * path (./s.wrl, ././s.wrl...), are loops, not new files; files that name
 * one library three times each, level after level, read each file once:
 * neither grows with 3^depth. Past PARSE_MAX_FILES files, a warning. */
static void test_externproto_files_read_once(void **state)
{
    (void)state;
    char dir[] = "/tmp/vrml-once-XXXXXX";
    assert_non_null(mkdtemp(dir));
    write_file(dir, "s.wrl", HDR "EXTERNPROTO A1 [] \"./s.wrl#Z\"\nEXTERNPROTO A2 [] \"./s.wrl#Z\"\n"
                              "EXTERNPROTO A3 [] \"./s.wrl#Z\"\nPROTO Z [] { Group {} }\n");
    Parsed p;
    assert_non_null(parse_at(&p, dir, "s.wrl"));
    assert_int_equal(p.diags.warnings, 3);
    assert_non_null(strstr(p.diags.items[0].message, "already being read (a loop of EXTERNPROTOs)"));
    parsed_free(&p);
    /* L0 names L1 three times, L1 names L2 three times, ... L14 holds Z */
    for (int k = 0; k < 15; k++) {
        char name[32], text[400];
        snprintf(name, sizeof name, "L%d.wrl", k);
        if (k == 14)
            snprintf(text, sizeof text, HDR "PROTO Z [] { Group {} }\n");
        else
            snprintf(text, sizeof text,
                     HDR "EXTERNPROTO A [] \"L%d.wrl#Z\"\nEXTERNPROTO B [] \"L%d.wrl#Z\"\n"
                         "EXTERNPROTO C [] \"L%d.wrl#Z\"\nPROTO Z [] { A {} }\nZ {}\n",
                     k + 1, k + 1, k + 1);
        write_file(dir, name, text);
    }
    assert_non_null(parse_at(&p, dir, "L0.wrl"));
    assert_int_equal(p.diags.count, 0);
    assert_int_equal(p.scene->external_count, 14); /* L1 .. L14, once each */
    parsed_free(&p);
    /* PARSE_MAX_FILES + 4 files, one EXTERNPROTO each */
    char *text = malloc(64 * (PARSE_MAX_FILES + 4) + 64);
    assert_non_null(text);
    size_t len = (size_t)sprintf(text, HDR);
    for (int k = 0; k < PARSE_MAX_FILES + 4; k++) {
        char name[32];
        snprintf(name, sizeof name, "f%d.wrl", k);
        write_file(dir, name, HDR "PROTO Z [] { Group {} }\n");
        len += (size_t)sprintf(text + len, "EXTERNPROTO E%d [] \"f%d.wrl\"\n", k, k);
    }
    write_file(dir, "many.wrl", text);
    free(text);
    assert_non_null(parse_at(&p, dir, "many.wrl"));
    assert_int_equal(p.scene->external_count, PARSE_MAX_FILES);
    assert_int_equal(p.diags.warnings, 4);
    assert_non_null(strstr(p.diags.items[0].message, "read more than 256 files"));
    parsed_free(&p);
    remove_files(dir);
}

/* ".//D/abs/lib.wrl" from a world in the current folder is D/abs/lib.wrl
 * under it, not the absolute /D/abs/lib.wrl: two files, read apart. */
static void test_externproto_file_keys_apart(void **state)
{
    (void)state;
    char dir[] = "/tmp/vrml-key-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char cmd[200], nested[200], text[600];
    snprintf(cmd, sizeof cmd, "mkdir -p '%s/abs' '%s/%s/abs'", dir, dir, dir + 1);
    assert_int_equal(system(cmd), 0);
    write_file(dir, "abs/lib.wrl", HDR "PROTO P [ field SFFloat a 1 ] { Group {} }\n");
    snprintf(nested, sizeof nested, "%s/abs/lib.wrl", dir + 1);
    write_file(dir, nested, HDR "PROTO P [ field SFFloat b 1 ] { Group {} }\n");
    snprintf(text, sizeof text,
             HDR "EXTERNPROTO A [ field SFFloat a ] \"%s/abs/lib.wrl\"\n"
                 "EXTERNPROTO B [ field SFFloat b ] \".//%s/abs/lib.wrl\"\n",
             dir, dir + 1);
    write_file(dir, "main.wrl", text);
    char here[400];
    assert_non_null(getcwd(here, sizeof here));
    assert_int_equal(chdir(dir), 0);
    Parsed p;
    parsed_file(&p, "main.wrl");
    assert_int_equal(chdir(here), 0);
    assert_non_null(p.scene);
    diag_print(&p.diags, stderr);
    assert_int_equal(p.diags.count, 0);
    parsed_free(&p);
    remove_files(dir);
}

/* A path as given is a file name: '#' and ':' in it are not a fragment
 * and a scheme. */
static void test_file_name_taken_as_given(void **state)
{
    (void)state;
    char dir[] = "/tmp/vrml-name-XXXXXX";
    assert_non_null(mkdtemp(dir));
    write_file(dir, "a#b.wrl", HDR "Group {}\n");
    write_file(dir, "ab:c.wrl", HDR "Group {}\n");
    Parsed p;
    assert_non_null(parse_at(&p, dir, "a#b.wrl"));
    parsed_free(&p);
    assert_non_null(parse_at(&p, dir, "ab:c.wrl"));
    parsed_free(&p);
    remove_files(dir);
}

/* 4.8: node type names are unique in a file; a PROTO body has its own
 * (4.8.3). */
static void test_proto_names_unique(void **state)
{
    (void)state;
    expect_error(HDR "PROTO A [] { Group {} }\nPROTO A [] { Shape {} }\n", 3, "defined already, on line 2");
    expect_error(HDR "PROTO Group [] { Shape {} }\n", 2, "Group is a built-in node type");
    expect_error(HDR "EXTERNPROTO Box [] \"x.wrl\"\n", 2, "Box is a built-in node type");
    expect_error(HDR "PROTO A [] { Group {} }\nEXTERNPROTO A [] \"x.wrl\"\n", 3, "defined already");
    Parsed p;
    parsed_text(&p, HDR "PROTO A [] { Group {} }\nPROTO B [] { PROTO A [] { Shape {} } A {} }\nB {}\n");
    assert_non_null(p.scene);
    parsed_free(&p);
}

/* The catalogue's defaults, parsed: spot checks against nodesRef.md. */
static void test_catalogue_defaults(void **state)
{
    (void)state;
    Registry reg;
    DiagList d;
    registry_init(&reg);
    diag_init(&d);
    assert_true(catalog_register(&reg, &d));
    assert_int_equal(reg.count, 54);
    const NodeType *vp = registry_find(&reg, "Viewpoint");
    assert_true(vp->fields[node_type_field(vp, "fieldOfView")].default_value.u.f == 0.785398f);
    const NodeType *ni = registry_find(&reg, "NavigationInfo");
    const Value *av = &ni->fields[node_type_field(ni, "avatarSize")].default_value;
    assert_int_equal(av->u.mf.count, 3);
    assert_true(((float *)av->u.mf.data)[1] == 1.6f);
    const Value *ty = &ni->fields[node_type_field(ni, "type")].default_value;
    assert_string_equal(((char **)ty->u.mf.data)[1], "ANY");
    const NodeType *ex = registry_find(&reg, "Extrusion");
    assert_int_equal(ex->fields[node_type_field(ex, "crossSection")].default_value.u.mf.count, 5);
    assert_int_equal(ex->fields[node_type_field(ex, "orientation")].default_value.u.mf.count, 1);
    const NodeType *tr = registry_find(&reg, "Transform");
    const Value *rot = &tr->fields[node_type_field(tr, "rotation")].default_value;
    assert_true(rot->u.v[2] == 1.0f && rot->u.v[3] == 0.0f);
    assert_true(tr->kinds & NK_CHILD);
    const NodeType *box = registry_find(&reg, "Box");
    assert_true(box->kinds == NK_GEOMETRY);
    const NodeType *mt = registry_find(&reg, "MovieTexture");
    assert_true((mt->kinds & NK_TEXTURE) && (mt->kinds & NK_SOUND_SOURCE));
    const NodeType *sp = registry_find(&reg, "SpotLight");
    assert_true(sp->fields[node_type_field(sp, "beamWidth")].default_value.u.f == 1.570796f);
    assert_true(sp->fields[node_type_field(sp, "cutOffAngle")].default_value.u.f == 0.785398f);
    assert_int_equal(sp->field_count, 10);
    registry_free(&reg);
    diag_free(&d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_header),
        cmocka_unit_test(test_whitespace_comments_crlf),
        cmocka_unit_test(test_numbers_and_types),
        cmocka_unit_test(test_strings),
        cmocka_unit_test(test_mf_with_and_without_brackets),
        cmocka_unit_test(test_sfimage),
        cmocka_unit_test(test_def_use),
        cmocka_unit_test(test_unknown_and_misplaced),
        cmocka_unit_test(test_routes),
        cmocka_unit_test(test_proto_instances),
        cmocka_unit_test(test_proto_nested_and_instance_of_instance),
        cmocka_unit_test(test_proto_errors),
        cmocka_unit_test(test_proto_self_instantiation_bounded),
        cmocka_unit_test(test_nesting_bound),
        cmocka_unit_test(test_script),
        cmocka_unit_test(test_externproto),
        cmocka_unit_test(test_externproto_files_read_once),
        cmocka_unit_test(test_externproto_file_keys_apart),
        cmocka_unit_test(test_file_name_taken_as_given),
        cmocka_unit_test(test_proto_names_unique),
        cmocka_unit_test(test_gzip_input),
        cmocka_unit_test(test_catalogue_defaults),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
