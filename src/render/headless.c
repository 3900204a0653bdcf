/* The headless library's renderer and image step (headless.h). */
#include "headless.h"

#include <string.h>

static bool read_image(void *user, const char *path, unsigned char **pixels, int *w, int *h, int *channels,
                       char *why, size_t whyn)
{
    return image_library_read(user, path, pixels, w, h, channels, why, whyn);
}

bool headless_init(Headless *h, const Loader *loader, DiagList *diags)
{
    memset(h, 0, sizeof *h);
    h->renderer = renderer_new(diags);
    if (!h->renderer)
        return false;
    image_library_init(&h->library, IMAGE_LIBRARY_NAME);
    ImageReader files = { read_image, &h->library };
    texture_images_init(&h->images, loader, &files);
    renderer_set_images(h->renderer, &h->images);
    return true;
}

void headless_free(Headless *h)
{
    renderer_free(h->renderer);
    texture_images_free(&h->images);
    image_library_free(&h->library);
    memset(h, 0, sizeof *h);
}

bool headless_draw(Headless *h, const Frame *f, int width, int height, DiagList *diags)
{
    texture_images_update(&h->images, f, diags);
    return renderer_draw(h->renderer, f, width, height, diags);
}
