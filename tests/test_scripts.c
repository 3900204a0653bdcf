/* Script nodes outside the golden traces: what `vrml check` says of a
 * Script's code (it compiles each, without running it), and the engine
 * interface's own promises (js_engine.h). */
#include "test_util.h"

#include "../src/script/js_engine.h"
#include "../src/script/scripting.h"

static void expect(const Diag *d, int line, int col, const char *text)
{
    if (d->line != line || d->col != col || strcmp(d->message, text) != 0)
        fprintf(stderr, "wanted %d:%d '%s', got %d:%d '%s'\n", line, col, text, d->line, d->col, d->message);
    assert_int_equal(d->severity, DIAG_WARNING);
    assert_int_equal(d->line, line);
    assert_int_equal(d->col, col);
    assert_string_equal(d->message, text);
}

/* check: code that does not compile is a warning at the Script's
 * statement with its line in the code; a Script without url is one too;
 * code that compiles says nothing, and nothing runs (the loop). */
static void test_check_compiles_each_script(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, "#VRML V2.0 utf8\n"
                    "DEF Good Script { url \"javascript: function initialize() { while (true) {} }\" }\n"
                    "DEF Bad Script { url \"javascript:\n"
                    "  function ok() {}\n"
                    "  function broken( {\" }\n"
                    "Script { }\n"
                    "DEF J Script { url [ \"J.class\" \"javascript: function f() { return 1; }\" ] }\n");
    assert_non_null(p.scene);
    DiagList d;
    diag_init(&d);
    scripting_check(p.scene, NULL, &d);
    assert_int_equal(d.count, 3);
    /* at the Script keyword (3:9), the line in its code; the message is
     * the engine's own */
    const char *bad = d.items[0].message;
    expect(&d.items[0], 3, 9, bad);
    assert_memory_equal(bad, "Script Bad: compile: SyntaxError: ", 34);
    assert_string_equal(bad + strlen(bad) - 16, " (script line 3)");
    expect(&d.items[1], 6, 1, "Script Script: it has no url, so it does nothing");
    expect(&d.items[2], 7, 7, "Script J: Java is not supported: 'J.class' skipped");
    diag_free(&d);
    parsed_free(&p);
}

static double no_clock(void *user)
{
    (void)user;
    return 0;
}

static int node_field(void *u, Node *n, const char *name, bool w, ValueType *t)
{
    (void)u, (void)n, (void)name, (void)w, (void)t;
    return -1;
}
static Node *node_of(void *u, uint32_t h) { (void)u, (void)h; return NULL; }
static uint32_t handle_of(void *u, const Node *n) { (void)u, (void)n; return 0; }
static void print_line(void *u, const char *text) { (void)u, (void)text; }

static const JsHooks hooks = { .node_field = node_field, .node_of = node_of, .handle_of = handle_of,
                               .print = print_line };

/* js_engine.h: a call that never returns is stopped at the timeout and
 * the engine stays usable; values cross both ways as copies; a slot
 * assigned the wrong type is an error at that line. */
static void test_engine_calls(void **state)
{
    (void)state;
    JsLimits limits = { 0.2, 64u << 20, no_clock, NULL };
    JsEngine *e = js_engine_new(&limits);
    assert_non_null(e);
    JsError err;
    JsScript *s = js_script_new(e, &hooks, NULL, &err);
    assert_non_null(s);
    Value v;
    value_init(&v, VT_SFVec3f);
    v.u.v[0] = 1, v.u.v[1] = 2, v.u.v[2] = 3;
    int out = js_script_declare(s, "out", VT_SFVec3f, &v, true);
    Value zero;
    value_init(&zero, VT_SFFloat);
    int num = js_script_declare(s, "num", VT_SFFloat, &zero, false);
    assert_int_equal(out, 0);
    assert_int_equal(num, 1);
    const char *code = "function spin() { while (true) {} }\n"
                       "function twice(v, t) { out = v.multiply(2); out.z = t; }\n"
                       "function wrong() {\n  num = 'text';\n}\n";
    assert_true(js_script_compile(s, code, strlen(code), "T", &err));
    assert_int_equal(js_script_call(s, "spin", NULL, 0, &err), JS_FAILED);
    assert_string_equal(err.message, "ran longer than 0.2 s and was stopped");
    assert_int_equal(err.line, 1);
    assert_int_equal(js_script_call(s, "absent", NULL, 0, &err), JS_NO_FUNCTION);
    js_script_clear_assigned(s);
    assert_int_equal(js_script_call(s, "twice", &v, 7.5, &err), JS_OK);
    assert_true(js_script_assigned(s, out));
    Value got;
    assert_true(js_script_slot(s, out, &got));
    assert_int_equal(got.type, VT_SFVec3f);
    assert_true(got.u.v[0] == 2.0f && got.u.v[1] == 4.0f && got.u.v[2] == 7.5f);
    value_free(&got);
    assert_true(v.u.v[0] == 1.0f); /* the argument was a copy */
    assert_int_equal(js_script_call(s, "wrong", NULL, 0, &err), JS_FAILED);
    assert_int_equal(err.line, 4);
    assert_non_null(strstr(err.message, "cannot assign to SFFloat 'num': a string is not SFFloat"));
    js_script_free(s);
    js_engine_free(e);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_check_compiles_each_script),
        cmocka_unit_test(test_engine_calls),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
