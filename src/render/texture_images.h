/* The pixels of a texture node, made without GL before they are uploaded
 * (textures.h): a PixelTexture's SFImage (6.33) or an ImageTexture's file
 * (6.22), as RGBA rows bottom to top (GL's t = 0 first). Image files are
 * read by a reader the host gives (the headless library gives one over
 * OpenImageIO), so GL drawing does not link an image library. */
#ifndef VRML_TEXTURE_IMAGES_H
#define VRML_TEXTURE_IMAGES_H

#include "../core/scene.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct {
    unsigned char *rgba;  /* width * height * 4, owned */
    int width, height;
    int components;       /* 1 to 4 (Table 4.5) */
    bool translucent;     /* some alpha below 255 */
} TextureImage;

/* Reads an image file as 1 to 4 8-bit channels, rows top to bottom
 * (image_io.h's image_read_u8 does); false with why. */
typedef bool (*ImageReadFn)(void *user, const char *path, unsigned char **pixels, int *w, int *h, int *channels,
                            char *why, size_t whyn);
typedef struct {
    ImageReadFn read;
    void *user;
} ImageReader;

/* 6.33 PixelTexture: false when the image is empty or memory runs out. */
bool texture_image_pixels(const Node *t, TextureImage *out);
/* 6.22 ImageTexture: the first of its URLs that reads as an image, local
 * files relative to base (4.5.3: inside a PROTO too, the file that
 * instantiates it). Without one, why the first URL failed goes to why;
 * without a reader, none reads. */
bool texture_image_file(const Node *t, const char *base, const ImageReader *reader, TextureImage *out, char *why,
                        size_t whyn);
void texture_image_free(TextureImage *t);

#endif
