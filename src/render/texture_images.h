/* The pixels of the texture nodes a frame draws, made without GL before
 * the frame is drawn: a PixelTexture's SFImage (6.33) or an ImageTexture's
 * file (6.22), found by the world's loader (loader.h) and decoded by an
 * image reader the host gives (the headless library's reads through
 * OpenImageIO), so that GL drawing does no file work and links no image
 * library. Pixels are RGBA rows bottom to top (GL's t = 0 first).
 *
 * Kept by node_key and made again when the node changes; a texture none
 * of whose URLs reads is kept as none and warned of once, at its
 * statement. An image larger than the GPU takes (max_size) is halved
 * until it fits. The pixels go once the GPU has them (one image step
 * feeds one renderer); the GPU cache forgets an entry when it drops its
 * texture, so that the next frame's step makes the pixels again. Entries
 * no frame asked for in TEXTURE_IMAGES_IDLE_FRAMES frames are dropped. */
#ifndef VRML_TEXTURE_IMAGES_H
#define VRML_TEXTURE_IMAGES_H

#include "../core/diag.h"
#include "../core/loader.h"
#include "../nodes/scene_walk.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define TEXTURE_IMAGES_IDLE_FRAMES 32

typedef struct {
    unsigned char *rgba;  /* width * height * 4, owned; NULL once uploaded */
    int width, height;
    int components;       /* 1 to 4 (Table 4.5) */
    bool translucent;     /* some alpha below 255 */
} TextureImage;

/* Reads the image file at path as 1 to 4 8-bit channels, rows top to
 * bottom (*pixels malloc'd); false with why. */
typedef bool (*ImageReadFn)(void *user, const char *path, unsigned char **pixels, int *w, int *h, int *channels,
                            char *why, size_t whyn);
typedef struct {
    ImageReadFn read;
    void *user;
} ImageReader;

typedef struct {
    uint64_t key;         /* node_key of the texture node */
    uint32_t signature;   /* its change count when made */
    unsigned last_used;
    bool ok;              /* false: none of its URLs reads */
    TextureImage image;
} TextureEntry;

typedef struct {
    TextureEntry *items;
    size_t count, cap;
    unsigned frame;
    const Loader *loader; /* NULL: loader_local */
    ImageReader reader;   /* NULL read: no ImageTexture reads */
    int max_size;         /* the GPU's largest texture side; 0: no limit */
} TextureImages;

void texture_images_init(TextureImages *ti, const Loader *loader, const ImageReader *reader);
void texture_images_free(TextureImages *ti);

/* Makes the pixels of every PixelTexture and ImageTexture f draws, and
 * of its Background's panorama, that are missing or out of date
 * (warnings to diags, at the node's statement), and drops those idle too
 * long. */
void texture_images_update(TextureImages *ti, const Frame *f, DiagList *diags);
/* The pixels of texture node t as the last update made them, or NULL
 * (not made, or none could be had); *signature: t's change count then. */
TextureImage *texture_images_get(TextureImages *ti, const Node *t, uint32_t *signature);
TextureImage *texture_images_get_key(TextureImages *ti, uint64_t key, uint32_t *signature);

/* The bound Background's panorama (6.5): each face with URLs is made by
 * texture_images_update as an image texture is (made again when its URLs
 * change), kept under texture_images_face_key (the face in the key's top
 * byte, above the scene serials, which stay far below 2^24). */
typedef enum { FACE_BACK, FACE_BOTTOM, FACE_FRONT, FACE_LEFT, FACE_RIGHT, FACE_TOP, BACKGROUND_FACES } BackgroundFace;
uint64_t texture_images_face_key(const Node *background, int face);
/* The GPU has the image's pixels: they are freed (what else is known
 * stays). */
void texture_image_uploaded(TextureImage *img);
/* The GPU dropped the texture of node key: the entry goes, and a frame
 * that draws it again makes its pixels again. */
void texture_images_forget(TextureImages *ti, uint64_t key);

#endif
