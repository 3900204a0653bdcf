/* PNG files through libpng (image_io.h: image_write_png_rgb8). libpng
 * reports errors by longjmp from its error callback, caught here. */
#include "image_io.h"

#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <string.h>

typedef struct {
    jmp_buf jump;
    char message[256];
} PngErrors;

static void on_error(png_structp png, png_const_charp message)
{
    PngErrors *e = png_get_error_ptr(png);
    snprintf(e->message, sizeof e->message, "%s", message);
    longjmp(e->jump, 1);
}

static void on_warning(png_structp png, png_const_charp message)
{
    (void)png;
    (void)message; /* nothing a snapshot's caller can act on */
}

/* "cannot write PATH: WHY" into err (which may be NULL, or errn 0). */
static bool fail(char *err, size_t errn, const char *path, const char *why)
{
    if (err && errn)
        snprintf(err, errn, "cannot write %s: %s", path, why);
    return false;
}

bool image_write_png_rgb8(const char *path, const unsigned char *rgb, int width, int height, char *err,
                          size_t errn)
{
    if (!path || !*path)
        return fail(err, errn, "(no path)", "no output path");
    if (!rgb)
        return fail(err, errn, path, "no pixels");
    if (width <= 0 || height <= 0) {
        char size[64];
        snprintf(size, sizeof size, "bad image size %dx%d", width, height);
        return fail(err, errn, path, size);
    }
    FILE *volatile out = fopen(path, "wb");
    if (!out)
        return fail(err, errn, path, strerror(errno));
    PngErrors errors = { .message = "" };
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        png_destroy_write_struct(png ? &png : NULL, NULL);
        fclose(out);
        return fail(err, errn, path, "out of memory");
    }
    if (setjmp(errors.jump)) {
        png_destroy_write_struct(&png, &info);
        fclose(out);
        return fail(err, errn, path, errors.message);
    }
    png_init_io(png, out);
    png_set_compression_level(png, 1);
    /* one filter, Up: half the time of libpng's per-row choice among all
     * five, and as small on rendered frames (issue 15) */
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_oFFs(png, info, 0, 0, PNG_OFFSET_PIXEL); /* as OpenImageIO wrote it */
    png_write_info(png, info);
    for (int y = 0; y < height; y++)
        png_write_row(png, rgb + (size_t)y * (size_t)width * 3);
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    if (ferror(out)) {
        fclose(out);
        return fail(err, errn, path, "write error");
    }
    if (fclose(out) != 0)
        return fail(err, errn, path, strerror(errno));
    return true;
}
