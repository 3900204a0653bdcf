#define _POSIX_C_SOURCE 200809L /* open_memstream */
/* The canonical writer: exact expected text, written by hand from the
 * rules in writer.h (catalogue order, defaults left out, shortest
 * round-trip numbers, two-space indent). */
#include "test_util.h"

#include "../src/core/writer.h"

#include <stdlib.h>

static char *print_text(const char *text)
{
    Parsed p;
    parsed_text(&p, text);
    if (!p.scene)
        diag_print(&p.diags, stderr);
    assert_non_null(p.scene);
    char *buf = NULL;
    size_t len;
    FILE *f = open_memstream(&buf, &len);
    assert_true(vrml_write(p.scene, f));
    fclose(f);
    parsed_free(&p);
    return buf;
}

static void expect_print(const char *in, const char *want)
{
    char *got = print_text(in);
    if (strcmp(got, want) != 0)
        fprintf(stderr, "--- wanted:\n%s--- got:\n%s---\n", want, got);
    assert_string_equal(got, want);
    free(got);
}

static void test_fields_and_defaults(void **state)
{
    (void)state;
    expect_print("#VRML V2.0 utf8\n"
                 "Transform { scale 1 1 1 children [ Shape { geometry Box { size 2 2 2 } } ]"
                 " translation 0.1 -0 1e-3 rotation 0 1 0 1.5707963 }\n",
                 "#VRML V2.0 utf8\n"
                 "Transform {\n"
                 "  children [\n"
                 "    Shape {\n"
                 "      geometry Box {}\n"
                 "    }\n"
                 "  ]\n"
                 "  rotation 0 1 0 1.5707963\n" /* 8 digits read back to the same float */
                 "  translation 0.1 -0 0.001\n"
                 "}\n");
}

static void test_values(void **state)
{
    (void)state;
    expect_print("#VRML V2.0 utf8\n"
                 "WorldInfo { title \"say \\\"hi\\\" \\\\ ok\" info [\"a\"] }\n"
                 "PixelTexture { image 2 1 2 0xFF00 0x1 repeatS FALSE }\n"
                 "Coordinate { point [ 0.333333333 0 0, 1 2 3 ] }\n"
                 "IndexedLineSet { coordIndex [ 0 1 2 3 4 5 6 7 8 9 ] }\n"
                 "TimeSensor { startTime 1234567890.5 }\n",
                 "#VRML V2.0 utf8\n"
                 "WorldInfo {\n"
                 "  info [ \"a\" ]\n"
                 "  title \"say \\\"hi\\\" \\\\ ok\"\n"
                 "}\n"
                 "PixelTexture {\n"
                 "  image 2 1 2 0xFF00 0x0001\n"
                 "  repeatS FALSE\n"
                 "}\n"
                 "Coordinate {\n"
                 "  point [ 0.33333334 0 0, 1 2 3 ]\n" /* 8 digits suffice */
                 "}\n"
                 "IndexedLineSet {\n"
                 "  coordIndex [\n"
                 "    0, 1, 2, 3, 4, 5, 6, 7,\n"
                 "    8, 9\n"
                 "  ]\n"
                 "}\n"
                 "TimeSensor {\n"
                 "  startTime 1234567890.5\n"
                 "}\n");
}

static void test_def_use_proto_route_script(void **state)
{
    (void)state;
    expect_print("#VRML V2.0 utf8\n"
                 "PROTO Lamp [ exposedField SFFloat level 1 eventIn SFBool set_on ] {\n"
                 "  PointLight { intensity IS level set_on IS set_on }\n"
                 "}\n"
                 "EXTERNPROTO Far [ field SFFloat x ] \"urn:nowhere\"\n"
                 "DEF L Lamp { level 0.5 }\n"
                 "DEF S Script { eventOut SFFloat out field SFNode me USE S url \"vrmlscript:x\" }\n"
                 "Group { children [ DEF G Group {} USE G ] ROUTE S.out TO L.set_level }\n",
                 "#VRML V2.0 utf8\n"
                 "PROTO Lamp [\n"
                 "  exposedField SFFloat level 1\n"
                 "  eventIn SFBool set_on\n"
                 "] {\n"
                 "  PointLight {\n"
                 "    intensity IS level\n"
                 "    set_on IS set_on\n"
                 "  }\n"
                 "}\n"
                 "EXTERNPROTO Far [\n"
                 "  field SFFloat x\n"
                 "] [ \"urn:nowhere\" ]\n"
                 "DEF L Lamp {\n"
                 "  level 0.5\n"
                 "}\n"
                 "DEF S Script {\n"
                 "  url [ \"vrmlscript:x\" ]\n"
                 "  eventOut SFFloat out\n"
                 "  field SFNode me USE S\n"
                 "}\n"
                 "Group {\n"
                 "  children [\n"
                 "    DEF G Group {}\n"
                 "    USE G\n"
                 "  ]\n"
                 "  ROUTE S.out TO L.level\n"
                 "}\n");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fields_and_defaults),
        cmocka_unit_test(test_values),
        cmocka_unit_test(test_def_use_proto_route_script),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
