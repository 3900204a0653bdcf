/* The OpenImageIO shim (src/render/image_io.h): PNG round trip, file
 * determinism within and across processes, the PNG chunks written, error
 * paths, and reads of hand-built PNGs (grey, RGBA with straight alpha,
 * 16-bit), and frame-sized images written and read back.
 *
 * Run as `test_image_io --write PATH` it only writes the reference image
 * (the cross-process determinism check runs itself that way). */
#define _POSIX_C_SOURCE 200809L
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include <zlib.h>

#include "../src/render/image_io.h"

extern char **environ;

/* OIIO 2.4 bug: on a truncated PNG, PNGInput::PngReadCallback builds a
 * std::string error message and then png_error() longjmps past its
 * destructor, leaking ~31 bytes per such read. Not ours; tell LeakSanitizer
 * (VRML_SANITIZE builds) to ignore exactly that. The fast unwinder stops
 * in libstdc++ (no frame pointers), so ask for full allocation stacks or
 * the suppression cannot see the OIIO frame. Unused without sanitizers. */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void) {
    return "leak:PngReadCallback\n";
}
const char *__asan_default_options(void);
const char *__asan_default_options(void) {
    return "fast_unwind_on_malloc=0";
}

static const char *self_path;
static char tmpdir[4096];

/* 3x2, every pixel a distinct colour, channels distinct too. */
static const unsigned char REF[3 * 2 * 3] = {
    255, 0, 0,     0, 255, 0,     0, 0, 255,
    1, 2, 3,       128, 64, 32,   250, 251, 252,
};

static void path_in_tmp(char *out, size_t n, const char *name) {
    snprintf(out, n, "%s/%s", tmpdir, name);
}

static unsigned char *slurp(const char *path, size_t *n) {
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 4096, len = 0;
    unsigned char *b = malloc(cap);
    size_t k;
    while (b && (k = fread(b + len, 1, cap - len, f)) > 0) {
        len += k;
        if (len == cap) {
            cap *= 2;
            unsigned char *nb = realloc(b, cap);
            if (!nb) {
                free(b);
                b = NULL;
            }
            b = nb;
        }
    }
    fclose(f);
    *n = len;
    return b;
}

static void write_file(const char *path, const void *data, size_t n) {
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(data, 1, n, f), n);
    assert_int_equal(fclose(f), 0);
}

static void write_ref(const char *path) {
    char err[512] = "";
    bool ok = image_write_png_rgb8(path, REF, 3, 2, err, sizeof err);
    if (!ok)
        fail_msg("write %s: %s", path, err);
}

static void assert_files_equal(const char *a, const char *b) {
    size_t na = 0, nb = 0;
    unsigned char *da = slurp(a, &na), *db = slurp(b, &nb);
    assert_non_null(da);
    assert_non_null(db);
    assert_true(na > 8);
    assert_int_equal(na, nb);
    assert_memory_equal(da, db, na);
    free(da);
    free(db);
}

static void test_round_trip(void **state) {
    (void)state;
    char p[4200];
    path_in_tmp(p, sizeof p, "ref.png");
    write_ref(p);

    unsigned char *px = NULL;
    int w = -1, h = -1, c = -1;
    char err[512] = "";
    if (!image_read_u8(p, &px, &w, &h, &c, err, sizeof err))
        fail_msg("read: %s", err);
    assert_int_equal(w, 3);
    assert_int_equal(h, 2);
    assert_int_equal(c, 3);
    assert_non_null(px);
    assert_memory_equal(px, REF, sizeof REF);
    free(px);
}

/* The PNG signature, chunk by chunk; fails on a bad CRC. */
typedef struct { char type[5]; uint32_t len; const unsigned char *data; } Chunk;

static size_t parse_chunks(const unsigned char *d, size_t n, Chunk *out, size_t max) {
    static const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    assert_true(n >= 8);
    assert_memory_equal(d, sig, 8);
    size_t i = 8, k = 0;
    while (i + 12 <= n && k < max) {
        uint32_t len = ((uint32_t)d[i] << 24) | ((uint32_t)d[i + 1] << 16) |
                       ((uint32_t)d[i + 2] << 8) | d[i + 3];
        assert_true(i + 12 + len <= n);
        memcpy(out[k].type, d + i + 4, 4);
        out[k].type[4] = '\0';
        out[k].len = len;
        out[k].data = d + i + 8;
        uint32_t crc = ((uint32_t)d[i + 8 + len] << 24) | ((uint32_t)d[i + 9 + len] << 16) |
                       ((uint32_t)d[i + 10 + len] << 8) | d[i + 11 + len];
        assert_int_equal(crc, (uint32_t)crc32(0L, d + i + 4, len + 4));
        k++;
        i += 12 + len;
    }
    assert_int_equal(i, n);
    return k;
}

/* Only IHDR, IDAT, IEND and OIIO's constant oFFs (image origin 0,0):
 * no time stamp, text (software names), gamma or colour-space chunks.
 * The zlib stream header says "fastest" (levels 0-1), so the
 * png:compressionLevel attribute took effect. */
static void test_chunks(void **state) {
    (void)state;
    char p[4200];
    path_in_tmp(p, sizeof p, "chunks.png");
    write_ref(p);
    size_t n = 0;
    unsigned char *d = slurp(p, &n);
    assert_non_null(d);
    Chunk ch[64];
    size_t k = parse_chunks(d, n, ch, 64);
    assert_true(k >= 3);
    assert_string_equal(ch[0].type, "IHDR");
    assert_int_equal(ch[0].len, 13);
    /* 3x2, bit depth 8, colour type 2 (RGB), no interlace */
    static const unsigned char ihdr[13] = {0, 0, 0, 3, 0, 0, 0, 2, 8, 2, 0, 0, 0};
    assert_memory_equal(ch[0].data, ihdr, 13);
    assert_string_equal(ch[k - 1].type, "IEND");
    bool saw_idat = false;
    for (size_t i = 1; i + 1 < k; i++) {
        if (strcmp(ch[i].type, "IDAT") == 0) {
            if (!saw_idat) {
                assert_true(ch[i].len >= 2);
                unsigned cmf = ch[i].data[0], flg = ch[i].data[1];
                assert_int_equal(cmf & 15, 8);  /* deflate */
                assert_int_equal((cmf * 256 + flg) % 31, 0);
                assert_int_equal(flg >> 6, 0);  /* FLEVEL 0: fastest */
            }
            saw_idat = true;
        } else if (strcmp(ch[i].type, "oFFs") == 0) {
            static const unsigned char zero[9] = {0};
            assert_int_equal(ch[i].len, 9);
            assert_memory_equal(ch[i].data, zero, 9);
        } else {
            fail_msg("unexpected chunk %s", ch[i].type);
        }
    }
    assert_true(saw_idat);
    free(d);
}

static void test_deterministic_in_process(void **state) {
    (void)state;
    char a[4200], b[4200];
    path_in_tmp(a, sizeof a, "det_a.png");
    path_in_tmp(b, sizeof b, "det_b.png");
    write_ref(a);
    write_ref(b);
    assert_files_equal(a, b);
    /* Overwriting an existing file gives the same bytes again. */
    write_ref(a);
    assert_files_equal(a, b);
}

/* A second process (with OIIO told to use one thread) writes the same
 * bytes. */
static void test_deterministic_across_processes(void **state) {
    (void)state;
    char a[4200], b[4200];
    path_in_tmp(a, sizeof a, "proc_a.png");
    path_in_tmp(b, sizeof b, "proc_b.png");
    write_ref(a);

    size_t ne = 0;
    while (environ[ne])
        ne++;
    char **env = calloc(ne + 2, sizeof *env);
    assert_non_null(env);
    size_t j = 0;
    for (size_t i = 0; i < ne; i++)
        if (strncmp(environ[i], "OPENIMAGEIO_OPTIONS=", 20) != 0)
            env[j++] = environ[i];
    env[j++] = "OPENIMAGEIO_OPTIONS=threads=1";
    env[j] = NULL;

    char *argv[] = {(char *)self_path, "--write", b, NULL};
    pid_t pid;
    int rc = posix_spawn(&pid, self_path, NULL, NULL, argv, env);
    free(env);
    assert_int_equal(rc, 0);
    int status = 0;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    assert_true(WIFEXITED(status));
    assert_int_equal(WEXITSTATUS(status), 0);
    assert_files_equal(a, b);
}

/* The format is PNG whatever the extension says. */
static void test_extension_ignored(void **state) {
    (void)state;
    char a[4200], b[4200];
    path_in_tmp(a, sizeof a, "ext.png");
    path_in_tmp(b, sizeof b, "ext.tif");
    write_ref(a);
    write_ref(b);
    assert_files_equal(a, b);
}

static void test_write_missing_dir(void **state) {
    (void)state;
    char p[4200];
    path_in_tmp(p, sizeof p, "no/such/dir/out.png");
    char err[512];
    memset(err, 'x', sizeof err);
    err[sizeof err - 1] = '\0';
    err[0] = '\0';
    assert_false(image_write_png_rgb8(p, REF, 3, 2, err, sizeof err));
    assert_true(strlen(err) > 0);
    assert_non_null(strstr(err, "out.png"));
    print_message("missing dir: %s\n", err);

    /* A short or absent error buffer is fine. */
    char tiny[8];
    assert_false(image_write_png_rgb8(p, REF, 3, 2, tiny, sizeof tiny));
    assert_true(strlen(tiny) < sizeof tiny);
    assert_false(image_write_png_rgb8(p, REF, 3, 2, NULL, 0));
    assert_false(image_write_png_rgb8(p, REF, 3, 2, tiny, 0));
}

static void test_write_bad_args(void **state) {
    (void)state;
    char p[4200];
    path_in_tmp(p, sizeof p, "bad.png");
    char err[256] = "";
    assert_false(image_write_png_rgb8(p, REF, 0, 2, err, sizeof err));
    assert_true(strlen(err) > 0);
    assert_false(image_write_png_rgb8(p, REF, 3, -1, err, sizeof err));
    assert_false(image_write_png_rgb8(p, NULL, 3, 2, err, sizeof err));
    assert_false(image_write_png_rgb8(NULL, REF, 3, 2, err, sizeof err));
    assert_false(image_write_png_rgb8("", REF, 3, 2, err, sizeof err));
}

static void expect_read_fails(const char *path) {
    unsigned char *px = (unsigned char *)"sentinel";
    int w = 7, h = 7, c = 7;
    char err[512] = "";
    assert_false(image_read_u8(path, &px, &w, &h, &c, err, sizeof err));
    assert_null(px);
    assert_int_equal(w, 0);
    assert_int_equal(h, 0);
    assert_int_equal(c, 0);
    assert_true(strlen(err) > 0);
    print_message("%s: %s\n", path, err);
}

static void test_read_errors(void **state) {
    (void)state;
    char p[4200];
    path_in_tmp(p, sizeof p, "not_an_image.txt");
    const char text[] = "#VRML V2.0 utf8\nShape { geometry Box {} }\n";
    write_file(p, text, sizeof text - 1);
    expect_read_fails(p);

    /* Text wearing a .png name. */
    path_in_tmp(p, sizeof p, "fake.png");
    write_file(p, text, sizeof text - 1);
    expect_read_fails(p);

    /* A PNG cut short in its pixel data. */
    char full[4200];
    path_in_tmp(full, sizeof full, "whole.png");
    write_ref(full);
    size_t n = 0;
    unsigned char *d = slurp(full, &n);
    assert_non_null(d);
    path_in_tmp(p, sizeof p, "truncated.png");
    write_file(p, d, 8 + 25 + 21 + 10);  /* signature, IHDR, oFFs, a bit of IDAT */
    free(d);
    expect_read_fails(p);

    path_in_tmp(p, sizeof p, "does_not_exist.png");
    expect_read_fails(p);

    path_in_tmp(p, sizeof p, "empty.png");
    write_file(p, "", 0);
    expect_read_fails(p);

    unsigned char *px;
    int w, h, c;
    char err[64];
    assert_false(image_read_u8(NULL, &px, &w, &h, &c, err, sizeof err));
    assert_false(image_read_u8(p, NULL, &w, &h, &c, err, sizeof err));
}

/* ---- hand-built PNGs, for the reader's channel and depth handling ---- */

static void put32(unsigned char *p, uint32_t v) {
    p[0] = (unsigned char)(v >> 24);
    p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8);
    p[3] = (unsigned char)v;
}

static size_t put_chunk(unsigned char *out, const char *type, const unsigned char *data,
                        uint32_t len) {
    put32(out, len);
    memcpy(out + 4, type, 4);
    if (len)
        memcpy(out + 8, data, len);
    put32(out + 8 + len, (uint32_t)crc32(0L, out + 4, len + 4));
    return 12 + (size_t)len;
}

/* rows: each w*bpp bytes, filter type 0 is prepended here. */
static void make_png(const char *path, int w, int h, int depth, int colour_type,
                     const unsigned char *rows, size_t row_bytes) {
    size_t raw_n = (size_t)h * (row_bytes + 1);
    unsigned char *raw = malloc(raw_n);
    assert_non_null(raw);
    for (int y = 0; y < h; y++) {
        raw[(size_t)y * (row_bytes + 1)] = 0;
        memcpy(raw + (size_t)y * (row_bytes + 1) + 1, rows + (size_t)y * row_bytes, row_bytes);
    }
    uLongf zn = compressBound((uLong)raw_n);
    unsigned char *z = malloc(zn);
    assert_non_null(z);
    assert_int_equal(compress2(z, &zn, raw, (uLong)raw_n, 6), Z_OK);

    unsigned char *file = malloc(8 + 25 + 12 + zn + 12);
    assert_non_null(file);
    static const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    memcpy(file, sig, 8);
    size_t n = 8;
    unsigned char ihdr[13];
    put32(ihdr, (uint32_t)w);
    put32(ihdr + 4, (uint32_t)h);
    ihdr[8] = (unsigned char)depth;
    ihdr[9] = (unsigned char)colour_type;
    ihdr[10] = ihdr[11] = ihdr[12] = 0;
    n += put_chunk(file + n, "IHDR", ihdr, 13);
    n += put_chunk(file + n, "IDAT", z, (uint32_t)zn);
    n += put_chunk(file + n, "IEND", NULL, 0);
    write_file(path, file, n);
    free(file);
    free(z);
    free(raw);
}

static unsigned char *read_ok(const char *path, int *w, int *h, int *c) {
    unsigned char *px = NULL;
    char err[512] = "";
    if (!image_read_u8(path, &px, w, h, c, err, sizeof err))
        fail_msg("read %s: %s", path, err);
    assert_non_null(px);
    return px;
}

static void test_read_grey(void **state) {
    (void)state;
    char p[4200];
    path_in_tmp(p, sizeof p, "grey.png");
    const unsigned char g[2 * 2] = {0, 85, 170, 255};
    make_png(p, 2, 2, 8, 0, g, 2);
    int w, h, c;
    unsigned char *px = read_ok(p, &w, &h, &c);
    assert_int_equal(w, 2);
    assert_int_equal(h, 2);
    assert_int_equal(c, 1);
    assert_memory_equal(px, g, sizeof g);
    free(px);
}

/* PNG alpha is straight; the reader must not premultiply (OIIO's default
 * for PNG is to associate alpha on read). */
static void test_read_rgba_straight_alpha(void **state) {
    (void)state;
    char p[4200];
    path_in_tmp(p, sizeof p, "rgba.png");
    const unsigned char px4[3 * 4] = {
        200, 100, 50, 128,
        10, 20, 30, 0,
        255, 255, 255, 255,
    };
    make_png(p, 3, 1, 8, 6, px4, 12);
    int w, h, c;
    unsigned char *px = read_ok(p, &w, &h, &c);
    assert_int_equal(w, 3);
    assert_int_equal(h, 1);
    assert_int_equal(c, 4);
    assert_memory_equal(px, px4, sizeof px4);
    free(px);

    path_in_tmp(p, sizeof p, "grey_alpha.png");
    const unsigned char ga[2 * 2] = {200, 64, 7, 255};
    make_png(p, 2, 1, 8, 4, ga, 4);
    px = read_ok(p, &w, &h, &c);
    assert_int_equal(c, 2);
    assert_memory_equal(px, ga, sizeof ga);
    free(px);
}

/* 16-bit samples come back scaled to 8 bits: v*257 -> v. Rows top down. */
static void test_read_16bit(void **state) {
    (void)state;
    char p[4200];
    path_in_tmp(p, sizeof p, "rgb16.png");
    const unsigned char want[2 * 3] = {0, 128, 255, 1, 2, 3};  /* 1x2: top row, bottom row */
    unsigned char rows[2 * 6];
    for (int i = 0; i < 6; i++) {
        unsigned v = want[i] * 257u;
        rows[2 * i] = (unsigned char)(v >> 8);
        rows[2 * i + 1] = (unsigned char)v;
    }
    make_png(p, 1, 2, 16, 2, rows, 6);
    int w, h, c;
    unsigned char *px = read_ok(p, &w, &h, &c);
    assert_int_equal(w, 1);
    assert_int_equal(h, 2);
    assert_int_equal(c, 3);
    assert_memory_equal(px, want, sizeof want);
    free(px);
}

/* Frame-sized images survive a write and a read byte for byte: one like
 * a render (smooth shading, flat background), one of noise, which does
 * not compress (its file is the larger). Their write time is a
 * benchmark's (bench_snap's full snapshot), not a test's. */
static void test_png_640x480_round_trip(void **state) {
    (void)state;
    enum { W = 640, H = 480 };
    unsigned char *smooth = malloc((size_t)W * H * 3), *noise = malloc((size_t)W * H * 3);
    assert_non_null(smooth);
    assert_non_null(noise);
    uint32_t r = 12345;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            unsigned char *s = smooth + ((size_t)y * W + x) * 3;
            int dx = x - W / 2, dy = y - H / 2;
            bool in = dx * dx + dy * dy < 180 * 180;
            s[0] = in ? (unsigned char)(x * 255 / W) : 20;
            s[1] = in ? (unsigned char)(y * 255 / H) : 20;
            s[2] = in ? 128 : 40;
            for (int k = 0; k < 3; k++) {
                r = r * 1664525u + 1013904223u;
                noise[((size_t)y * W + x) * 3 + k] = (unsigned char)(r >> 24);
            }
        }
    char p[4200];
    path_in_tmp(p, sizeof p, "frame.png");
    char err[512];
    unsigned char *imgs[2] = {smooth, noise};
    size_t bytes[2];
    for (int i = 0; i < 2; i++) {
        if (!image_write_png_rgb8(p, imgs[i], W, H, err, sizeof err))
            fail_msg("%s", err);
        unsigned char *d = slurp(p, &bytes[i]);
        free(d);
        unsigned char *back = NULL;
        int w = 0, h = 0, c = 0;
        if (!image_read_u8(p, &back, &w, &h, &c, err, sizeof err))
            fail_msg("%s", err);
        assert_int_equal(w, W);
        assert_int_equal(h, H);
        assert_int_equal(c, 3);
        assert_memory_equal(back, imgs[i], (size_t)W * H * 3);
        free(back);
    }
    assert_true(bytes[0] < bytes[1] / 4);
    free(smooth);
    free(noise);
}

static int make_tmpdir(void **state) {
    (void)state;
    const char *base = getenv("TMPDIR");
    if (!base || !*base)
        base = "/tmp";
    snprintf(tmpdir, sizeof tmpdir, "%s/vrml_image_io_XXXXXX", base);
    return mkdtemp(tmpdir) ? 0 : -1;
}

static int remove_tmpdir(void **state) {
    (void)state;
    static const char *names[] = {
        "ref.png", "chunks.png", "det_a.png", "det_b.png", "proc_a.png", "proc_b.png",
        "ext.png", "ext.tif", "bad.png", "not_an_image.txt", "fake.png", "whole.png",
        "truncated.png", "empty.png", "grey.png", "rgba.png", "grey_alpha.png", "rgb16.png",
        "frame.png",
    };
    char p[4200];
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        path_in_tmp(p, sizeof p, names[i]);
        remove(p);
    }
    return rmdir(tmpdir) == 0 ? 0 : -1;
}

int main(int argc, char **argv) {
    if (argc == 3 && strcmp(argv[1], "--write") == 0) {
        char err[512];
        if (!image_write_png_rgb8(argv[2], REF, 3, 2, err, sizeof err)) {
            fprintf(stderr, "%s\n", err);
            return 1;
        }
        return 0;
    }
    /* Found through PATH, argv[0] is no path to spawn: use the kernel's. */
    self_path = strchr(argv[0], '/') ? argv[0] : "/proc/self/exe";
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_chunks),
        cmocka_unit_test(test_deterministic_in_process),
        cmocka_unit_test(test_deterministic_across_processes),
        cmocka_unit_test(test_extension_ignored),
        cmocka_unit_test(test_write_missing_dir),
        cmocka_unit_test(test_write_bad_args),
        cmocka_unit_test(test_read_errors),
        cmocka_unit_test(test_read_grey),
        cmocka_unit_test(test_read_rgba_straight_alpha),
        cmocka_unit_test(test_read_16bit),
        cmocka_unit_test(test_png_640x480_round_trip),
    };
    return cmocka_run_group_tests(tests, make_tmpdir, remove_tmpdir);
}
