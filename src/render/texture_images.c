/* Texture pixels without GL (texture_images.h). */
#include "texture_images.h"

#include "../core/resource.h"
#include "../nodes/catalog.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Whether some pixel's alpha is below 255: a texture with an alpha
 * channel that is everywhere opaque draws as an opaque one. */
static bool translucent(const TextureImage *t)
{
    size_t n = (size_t)t->width * (size_t)t->height;
    for (size_t k = 0; k < n; k++)
        if (t->rgba[4 * k + 3] != 255)
            return true;
    return false;
}

/* Rows already bottom to top, each pixel an int with the high byte first
 * (5.5). */
bool texture_image_pixels(const Node *t, TextureImage *out)
{
    memset(out, 0, sizeof *out);
    const Image *img = &t->values[F_PixelTexture_image].u.img;
    if (img->width <= 0 || img->height <= 0 || img->components < 1)
        return false;
    size_t n = (size_t)img->width * (size_t)img->height;
    out->rgba = malloc(n * 4);
    if (!out->rgba)
        return false;
    int c = img->components;
    for (size_t k = 0; k < n; k++) {
        uint32_t p = img->pixels[k];
        unsigned char b[4] = { 0, 0, 0, 0 };
        for (int j = 0; j < c; j++)
            b[j] = (unsigned char)(p >> (8 * (c - 1 - j)));
        unsigned char *o = out->rgba + 4 * k;
        if (c <= 2) {
            o[0] = o[1] = o[2] = b[0];
            o[3] = c == 2 ? b[1] : 255;
        } else {
            o[0] = b[0], o[1] = b[1], o[2] = b[2];
            o[3] = c == 4 ? b[3] : 255;
        }
    }
    out->width = img->width;
    out->height = img->height;
    out->components = c;
    out->translucent = translucent(out);
    return true;
}

/* Image files list rows top to bottom: they are turned over. */
bool texture_image_file(const Node *t, const char *base, const ImageReader *reader, TextureImage *out, char *why,
                        size_t whyn)
{
    memset(out, 0, sizeof *out);
    const Value *urls = &t->values[F_ImageTexture_url];
    for (size_t k = 0; k < urls->u.mf.count; k++) {
        const char *url = ((char **)urls->u.mf.data)[k];
        char *fragment = NULL;
        char *path = resource_resolve_local(base, url, &fragment);
        free(fragment);
        if (!path) {
            if (k == 0)
                snprintf(why, whyn, "\"%s\" is not a local file", url);
            continue;
        }
        unsigned char *px = NULL;
        int w = 0, h = 0, c = 0;
        char err[256] = "no image reader";
        bool ok = reader && reader->read && reader->read(reader->user, path, &px, &w, &h, &c, err, sizeof err);
        free(path);
        if (!ok || w <= 0 || h <= 0 || c < 1 || c > 4) {
            if (k == 0 && ok)
                snprintf(why, whyn, "\"%s\": not a 1 to 4 channel image", url);
            else if (k == 0)
                snprintf(why, whyn, "%s", err); /* it names the file */
            free(px);
            continue;
        }
        out->rgba = malloc((size_t)w * (size_t)h * 4);
        if (!out->rgba) {
            free(px);
            return false;
        }
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                const unsigned char *i = px + ((size_t)(h - 1 - y) * (size_t)w + (size_t)x) * (size_t)c;
                unsigned char *o = out->rgba + ((size_t)y * (size_t)w + (size_t)x) * 4;
                o[0] = i[0];
                o[1] = c >= 3 ? i[1] : i[0];
                o[2] = c >= 3 ? i[2] : i[0];
                o[3] = c == 2 ? i[1] : c == 4 ? i[3] : 255;
            }
        free(px);
        out->width = w;
        out->height = h;
        out->components = c;
        out->translucent = translucent(out);
        return true;
    }
    return false;
}

void texture_image_free(TextureImage *t)
{
    free(t->rgba);
    memset(t, 0, sizeof *t);
}
