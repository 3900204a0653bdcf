/* Renders a world's frames to PNG files: libvrml's views, with libpng.
 *
 *   vrml_render WORLD OUT_PREFIX [FRAMES [STEP]]   (defaults 4 and 0.5)
 *
 * writes OUT_PREFIX0000.png ... at the times 0, STEP, ... Build:
 *   cc render.c -o vrml_render $(pkg-config --cflags --libs vrml libpng) */
#include <vrml/vrml.h>

#include <png.h>
#include <stdio.h>
#include <stdlib.h>

#define WIDTH 320
#define HEIGHT 240

static int write_png(const char *path, const unsigned char *rgb)
{
    FILE *f = fopen(path, "wb");
    png_structp png = f ? png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL) : NULL;
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info || setjmp(png_jmpbuf(png))) {
        if (png)
            png_destroy_write_struct(&png, &info);
        if (f)
            fclose(f);
        return -1;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, WIDTH, HEIGHT, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < HEIGHT; y++)
        png_write_row(png, rgb + (size_t)y * WIDTH * 3);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return fclose(f) == 0 ? 0 : -1;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: vrml_render WORLD OUT_PREFIX [FRAMES [STEP]]\n");
        return 2;
    }
    int frames = argc > 3 ? atoi(argv[3]) : 4;
    double step = argc > 4 ? atof(argv[4]) : 0.5;
    char *error = NULL;
    vrml_world *world = vrml_world_open(argv[1], &error);
    vrml_view *view = world ? vrml_view_new(WIDTH, HEIGHT, &error) : NULL;
    if (!view) {
        fprintf(stderr, "%s\n", error);
        vrml_free(error);
        vrml_world_close(world);
        return 1;
    }
    unsigned char *rgb = malloc(WIDTH * HEIGHT * 3);
    int rc = rgb ? 0 : 1;
    for (int k = 0; k < frames && rc == 0; k++) {
        char path[4096];
        snprintf(path, sizeof path, "%s%04d.png", argv[2], k);
        if (vrml_world_advance(world, k * step) != 0 || vrml_view_render(view, world, rgb) != 0 ||
            write_png(path, rgb) != 0) {
            fprintf(stderr, "vrml_render: frame %d failed\n", k);
            rc = 1;
        }
    }
    free(rgb);
    vrml_view_free(view);
    vrml_world_close(world);
    return rc;
}
