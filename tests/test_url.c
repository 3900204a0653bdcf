/* URLs (issue 11): resolution against RFC 3986 5.4's own examples, local
 * paths, data: URLs by RFC 2397's, and the URL loader's refusals (the
 * sandbox, protocols, the download cap), none of which needs a network. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "../src/core/url.h"
#include "../src/core/url_loader.h"

#include <stdlib.h>
#include <string.h>

static void expect_resolved(const char *base, const char *ref, const char *want)
{
    char *fragment = NULL, *got = url_resolve(base, ref, &fragment);
    assert_non_null(got);
    if (strcmp(got, want) != 0)
        fail_msg("'%s' against '%s': '%s', wanted '%s'", ref, base ? base : "(none)", got, want);
    free(got);
    free(fragment);
}

/* RFC 3986 5.4.1, every normal example (fragments are split off). */
static void test_rfc3986_normal(void **state)
{
    (void)state;
    const char *b = "http://a/b/c/d;p?q";
    const char *cases[][2] = {
        { "g:h", "g:h" },           { "g", "http://a/b/c/g" },     { "./g", "http://a/b/c/g" },
        { "g/", "http://a/b/c/g/" }, { "/g", "http://a/g" },         { "//g", "http://g" },
        { "?y", "http://a/b/c/d;p?y" }, { "g?y", "http://a/b/c/g?y" }, { "#s", "http://a/b/c/d;p?q" },
        { "g#s", "http://a/b/c/g" }, { "g?y#s", "http://a/b/c/g?y" }, { ";x", "http://a/b/c/;x" },
        { "g;x", "http://a/b/c/g;x" }, { "g;x?y#s", "http://a/b/c/g;x?y" }, { "", "http://a/b/c/d;p?q" },
        { ".", "http://a/b/c/" },    { "./", "http://a/b/c/" },     { "..", "http://a/b/" },
        { "../", "http://a/b/" },    { "../g", "http://a/b/g" },    { "../..", "http://a/" },
        { "../../", "http://a/" },   { "../../g", "http://a/g" },
    };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++)
        expect_resolved(b, cases[k][0], cases[k][1]);
}

/* RFC 3986 5.4.2, the abnormal examples (strict parsing). */
static void test_rfc3986_abnormal(void **state)
{
    (void)state;
    const char *b = "http://a/b/c/d;p?q";
    const char *cases[][2] = {
        { "../../../g", "http://a/g" }, { "../../../../g", "http://a/g" }, { "/./g", "http://a/g" },
        { "/../g", "http://a/g" },     { "g.", "http://a/b/c/g." },       { ".g", "http://a/b/c/.g" },
        { "g..", "http://a/b/c/g.." }, { "..g", "http://a/b/c/..g" },     { "./../g", "http://a/b/g" },
        { "./g/.", "http://a/b/c/g/" }, { "g/./h", "http://a/b/c/g/h" },  { "g/../h", "http://a/b/c/h" },
        { "g;x=1/./y", "http://a/b/c/g;x=1/y" }, { "g;x=1/../y", "http://a/b/c/y" },
        { "g?y/./x", "http://a/b/c/g?y/./x" },   { "g?y/../x", "http://a/b/c/g?y/../x" },
        { "http:g", "http:g" },
    };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++)
        expect_resolved(b, cases[k][0], cases[k][1]);
}

/* 4.5.3 for files: the base's folder; one file, one name. */
static void test_local_paths(void **state)
{
    (void)state;
    expect_resolved("worlds/a.wrl", "parts/b.wrl", "worlds/parts/b.wrl");
    expect_resolved("worlds/sub/a.wrl", "../b.wrl", "worlds/b.wrl");
    expect_resolved("a.wrl", "../../b.wrl", "../../b.wrl");
    expect_resolved("/x/a.wrl", "../../../b.wrl", "/b.wrl");
    expect_resolved("w/a.wrl", "./p/./q/../r.wrl", "w/p/r.wrl");
    expect_resolved("w/a.wrl", "/abs/b.wrl", "/abs/b.wrl");
    expect_resolved(NULL, "b.wrl", "b.wrl");
    expect_resolved("w/a.wrl", ".", "w");
    expect_resolved("a.wrl", "x/..", ".");
    /* a drive letter in a file's world is a path, not a scheme */
    expect_resolved("w/a.wrl", "C:\\tex.png", "w/C:\\tex.png");
    expect_resolved("w/a.wrl", "file:///tmp/x%20y.wrl", "/tmp/x y.wrl");
    expect_resolved("w/a.wrl", "file:b.wrl", "w/b.wrl");
    /* a network world's relative and absolute paths are the server's;
     * spaces are escaped */
    expect_resolved("http://h.org/w/a.wrl", "my tex.png", "http://h.org/w/my%20tex.png");
    expect_resolved("https://h.org/w/a.wrl", "/etc/passwd", "https://h.org/etc/passwd");
    char *fragment = NULL, *got = url_resolve("w/a.wrl", "protos.wrl#Ball", &fragment);
    assert_string_equal(got, "w/protos.wrl");
    assert_string_equal(fragment, "Ball");
    free(got);
    free(fragment);
}

static void test_kinds(void **state)
{
    (void)state;
    assert_int_equal(url_kind("HTTP://x/y"), URL_HTTP);
    assert_int_equal(url_kind("https://x/y"), URL_HTTP);
    assert_int_equal(url_kind("File:///y"), URL_FILE);
    assert_int_equal(url_kind("data:,x"), URL_DATA);
    assert_int_equal(url_kind("javascript:f()"), URL_SCRIPT);
    assert_int_equal(url_kind("vrmlscript:f()"), URL_SCRIPT);
    assert_int_equal(url_kind("ftp://x/y"), URL_OTHER);
    assert_int_equal(url_kind("C:\\worlds\\a.wrl"), URL_LOCAL); /* a drive */
    assert_int_equal(url_kind("a/b:c.wrl"), URL_LOCAL);
    assert_int_equal(url_kind("1abc:x"), URL_LOCAL); /* a scheme starts with a letter */
}

static void expect_data(const char *url, const char *want, size_t size)
{
    char *data = NULL, why[200];
    size_t got = 0;
    assert_true(url_data_decode(url, &data, &got, why, sizeof why));
    assert_int_equal(got, size);
    assert_memory_equal(data, want, size);
    free(data);
}

/* RFC 2397's examples, and bytes that are not text. */
static void test_data_urls(void **state)
{
    (void)state;
    expect_data("data:,A%20brief%20note", "A brief note", 12);
    expect_data("data:text/plain;charset=iso-8859-7,%be%fg%be", "\xbe%fg\xbe", 5);
    expect_data("data:text/plain;base64,SGVsbG8sIFdvcmxkIQ==", "Hello, World!", 13);
    expect_data("data:application/octet-stream;base64,AP8A", "\0\xff\0", 3);
    expect_data("data:,a%00b", "a\0b", 3);
    char *data = NULL, why[200];
    size_t size;
    assert_false(url_data_decode("data:text/plain", &data, &size, why, sizeof why));
    assert_non_null(strstr(why, "malformed data: URL"));
    assert_false(url_data_decode("data:;base64,SGV*", &data, &size, why, sizeof why));
    assert_null(data);
}

static bool load(UrlLoader *u, const char *base, const char *ref, Resource *r, char *why)
{
    return loader_load(&u->loader, base, ref, r, why, 300);
}

/* What the URL loader refuses before any network: a network file's local
 * references (the sandbox), Script code, other protocols, and downloads
 * past the cap. */
static void test_loader_refusals(void **state)
{
    (void)state;
    UrlOptions o;
    url_options_default(&o);
    o.max_downloads = 0;
    UrlLoader u;
    assert_true(url_loader_init(&u, &o));
    Resource r;
    char why[300];
    assert_false(load(&u, "http://h.org/w.wrl", "file:///etc/passwd", &r, why));
    assert_non_null(strstr(why, "a world from the network may not read local files"));
    assert_false(load(&u, "https://h.org/w.wrl", "FILE:/etc/passwd", &r, why));
    assert_non_null(strstr(why, "may not read local files"));
    assert_false(load(&u, NULL, "javascript:function f() {}", &r, why));
    assert_non_null(strstr(why, "Script code"));
    assert_false(load(&u, NULL, "gopher://h.org/w.wrl", &r, why));
    assert_string_equal(why, "unknown protocol 'gopher:'");
    assert_false(load(&u, NULL, "http://h.org/w.wrl", &r, why));
    assert_non_null(strstr(why, "more than 0 downloads"));
    /* data: reads nothing: allowed from the network */
    assert_true(load(&u, "http://h.org/w.wrl", "data:,%23VRML%20V2.0%20utf8", &r, why));
    assert_int_equal(r.size, 15);
    assert_memory_equal(r.data, "#VRML V2.0 utf8", 15);
    resource_free(&r);
    /* a local world reads local files, by the local rule */
    assert_true(load(&u, "worlds/a.wrl", "../b.wrl", &r, why));
    assert_string_equal(r.path, "b.wrl");
    resource_free(&r);
    url_loader_free(&u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rfc3986_normal), cmocka_unit_test(test_rfc3986_abnormal),
        cmocka_unit_test(test_local_paths),    cmocka_unit_test(test_kinds),
        cmocka_unit_test(test_data_urls),      cmocka_unit_test(test_loader_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
