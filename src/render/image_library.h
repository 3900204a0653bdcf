/* OpenImageIO, loaded when a world first reads an image file: the shared
 * library vrml_image_oiio (image_io.cpp) is opened then, so that a
 * process drawing worlds without textures never pays its ~0.45 s and
 * ~120 MB (issue 15); plugin.h says where it is looked for. */
#ifndef VRML_IMAGE_LIBRARY_H
#define VRML_IMAGE_LIBRARY_H

#include <stdbool.h>
#include <stddef.h>

#define IMAGE_LIBRARY_NAME "libvrml_image_oiio.so"

typedef bool (*ImageReadU8)(const char *path, unsigned char **pixels, int *w, int *h, int *channels, char *err,
                            size_t errn);

typedef struct {
    const char *name; /* IMAGE_LIBRARY_NAME, or another for tests */
    void *handle;     /* dlopen's, once opened */
    ImageReadU8 read; /* its image_read_u8 */
    bool failed;      /* it could not be opened: why says why, each time */
    char why[512];
} ImageLibrary;

void image_library_init(ImageLibrary *l, const char *name);
void image_library_free(ImageLibrary *l);
/* image_read_u8 (image_io.h) through the library, opened at the first
 * call; false with err ("cannot load ...: ...") when it cannot be. */
bool image_library_read(ImageLibrary *l, const char *path, unsigned char **pixels, int *w, int *h, int *channels,
                        char *err, size_t errn);

#endif
