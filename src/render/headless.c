/* The headless library's renderer (headless.h). */
#include "headless.h"

#include "image_io.h"

static bool read_image(void *user, const char *path, unsigned char **pixels, int *w, int *h, int *channels,
                       char *why, size_t whyn)
{
    (void)user;
    return image_read_u8(path, pixels, w, h, channels, why, whyn);
}

const ImageReader headless_image_reader = { read_image, NULL };

Renderer *headless_renderer_new(char *err, size_t errn)
{
    Renderer *r = renderer_new(err, errn);
    if (r)
        renderer_set_image_reader(r, &headless_image_reader);
    return r;
}
