/* Warnings for what the runtime does not implement yet (unimplemented.h):
 * one per type, at its first statement, only for the parts a command uses,
 * never for PROTO definitions nothing instantiates. */
#include "test_util.h"

#include "../src/nodes/unimplemented.h"

/* The warnings unimplemented_warn adds for text, with uses. */
static void warn_text(Parsed *p, const char *text, unsigned uses)
{
    parsed_text(p, text);
    assert_non_null(p->scene);
    assert_int_equal(p->diags.count, 0);
    Unimplemented u = { 0 };
    unimplemented_warn(&u, p->scene, 0, uses, &p->diags);
}

static void expect_warning_in(const Diag *d, const char *file, int line, int col, const char *starts)
{
    if (d->line != line || d->col != col || strncmp(d->message, starts, strlen(starts)) != 0)
        fprintf(stderr, "wanted %d:%d '%s...', got %d:%d '%s'\n", line, col, starts, d->line, d->col, d->message);
    assert_int_equal(d->severity, DIAG_WARNING);
    assert_int_equal(d->line, line);
    assert_int_equal(d->col, col);
    assert_string_equal(d->file, file);
    assert_memory_equal(d->message, starts, strlen(starts));
}

static void expect_warning(const Diag *d, int line, int col, const char *starts)
{
    expect_warning_in(d, "t.wrl", line, col, starts);
}

static void test_once_per_type_at_first(void **state)
{
    (void)state;
    Parsed p;
    warn_text(&p,
              "#VRML V2.0 utf8\n"
              "Shape { geometry Box {} }\n"
              "Sound { source AudioClip {} }\n"
              "Sound { }\n"
              "Inline { url \"elsewhere.wrl\" }\n"
              "Inline { url \"elsewhere.wrl\" }\n",
              MISSING_ANY);
    /* Inline is read now (issue 11), Text drawn (issue 12) */
    assert_int_equal(p.diags.count, 2);
    expect_warning(&p.diags.items[0], 3, 1, "Sound is not implemented yet");
    expect_warning(&p.diags.items[1], 3, 16, "AudioClip is not implemented yet");
    parsed_free(&p);
}

static void test_proto_definitions_only_when_instantiated(void **state)
{
    (void)state;
    Parsed p;
    warn_text(&p,
              "#VRML V2.0 utf8\n"
              "PROTO Unused [] { Sound {} }\n"
              "PROTO Label [] { Sound {} }\n"
              "PROTO Clip [] { AudioClip {} }\n"
              "Group {}\n"
              "Label {}\n",
              MISSING_ANY);
    /* the instance on line 6 makes the Sound; Clip is never used */
    assert_int_equal(p.diags.count, 1);
    expect_warning(&p.diags.items[0], 6, 1, "Sound is not implemented yet");
    parsed_free(&p);
}

/* An instance's copies are made after its field values, but the
 * instance's statement comes first in the file: the Sound of its body is
 * told of there, not at the Sound of its field value. */
static void test_first_statement_in_file_order(void **state)
{
    (void)state;
    Parsed p;
    warn_text(&p,
              "#VRML V2.0 utf8\n"
              "PROTO Labelled [ field SFNode extra NULL ] { Sound {} }\n"
              "Labelled {\n"
              "  extra Sound {}\n"
              "}\n",
              MISSING_ANY);
    assert_int_equal(p.diags.count, 1);
    expect_warning(&p.diags.items[0], 3, 1, "Sound is not implemented yet");
    parsed_free(&p);
}

static void test_only_the_parts_used(void **state)
{
    (void)state;
    const char *world = "#VRML V2.0 utf8\n"
                        "Shape { geometry Text {} }\n"
                        "DEF S Script { url \"javascript: function initialize() {}\" }\n"
                        "Sound { source AudioClip {} }\n"
                        "Inline { url \"next.wrl\" }\n"
                        "TouchSensor {}\n"
                        "Shape { appearance Appearance { texture MovieTexture {} } geometry Box {} }\n";
    Parsed p;
    /* a trace: only what changes the events sent */
    warn_text(&p, world, MISSING_EVENTS);
    /* Scripts run (issue 9), sensors sense (issue 10), movies play (issue 12) */
    assert_int_equal(p.diags.count, 1);
    expect_warning(&p.diags.items[0], 4, 16, "AudioClip is not implemented yet");
    parsed_free(&p);
    /* a snapshot, with no sound: no Sound; Text is drawn (issue 12) */
    warn_text(&p, world, MISSING_DRAW | MISSING_EVENTS);
    assert_int_equal(p.diags.count, 1);
    expect_warning(&p.diags.items[0], 4, 16, "AudioClip is not implemented yet");
    parsed_free(&p);
    /* a check: everything */
    warn_text(&p, world, MISSING_ANY);
    assert_int_equal(p.diags.count, 2);
    expect_warning(&p.diags.items[0], 4, 1, "Sound is not implemented yet");
    expect_warning(&p.diags.items[1], 4, 16, "AudioClip is not implemented yet");
    parsed_free(&p);
}

/* 6.5: Background's colours and panorama are drawn (issue 12): no
 * warning for either. */
static void test_background_panorama_drawn(void **state)
{
    (void)state;
    Parsed p;
    warn_text(&p,
              "#VRML V2.0 utf8\n"
              "Background { skyColor [ 0 0 1 ] }\n"
              "Background { topUrl \"sky.png\" }\n",
              MISSING_ANY);
    assert_int_equal(p.diags.count, 0);
    parsed_free(&p);
    warn_text(&p, "#VRML V2.0 utf8\nBackground { groundColor [ 0 1 0 ] }\nViewpoint {}\n", MISSING_ANY);
    assert_int_equal(p.diags.count, 0);
    parsed_free(&p);
}

/* Nodes a running world gains (scene_absorb): only types not warned of yet,
 * and only from the first new node on. */
static void test_nodes_gained_later(void **state)
{
    (void)state;
    Parsed p;
    warn_text(&p, "#VRML V2.0 utf8\nSound {}\n", MISSING_ANY);
    Unimplemented u = { 0 };
    unimplemented_warn(&u, p.scene, 0, MISSING_ANY, &p.diags);
    assert_int_equal(p.diags.count, 2); /* warn_text's and this one's */
    size_t first = p.scene->node_count;
    const char *more = "#VRML V2.0 utf8\nGroup {}\nSound { source AudioClip {} }\n";
    Scene *gained = vrml_parse_memory(&p.reg, "more.wrl", more, strlen(more), &p.diags);
    assert_non_null(gained);
    Value roots;
    assert_true(scene_absorb(p.scene, gained, &roots));
    assert_int_equal(roots.u.mf.count, 2);
    value_free(&roots);
    unimplemented_warn(&u, p.scene, first, MISSING_ANY, &p.diags);
    assert_int_equal(p.diags.count, 3);
    expect_warning_in(&p.diags.items[2], "more.wrl", 3, 16, "AudioClip is not implemented yet");
    /* nothing new: nothing more */
    unimplemented_warn(&u, p.scene, 0, MISSING_ANY, &p.diags);
    assert_int_equal(p.diags.count, 3);
    parsed_free(&p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_once_per_type_at_first),
        cmocka_unit_test(test_proto_definitions_only_when_instantiated),
        cmocka_unit_test(test_first_statement_in_file_order),
        cmocka_unit_test(test_only_the_parts_used),
        cmocka_unit_test(test_background_panorama_drawn),
        cmocka_unit_test(test_nodes_gained_later),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
