/* Image files: PNG snapshots written through libpng (png_write.c, in
 * the static vrml_png), image files read through OpenImageIO
 * (image_io.cpp, the shared library vrml_image_oiio).
 *
 * OpenImageIO is C++ only; image_io.cpp is an extern "C" shim that catches
 * every exception and reports it as an error string. Loading it costs
 * ~0.45 s of process start and ~120 MB (OIIO pulls ~260 shared
 * libraries), so no program links it: the image step loads it when a
 * world first reads an image file (image_library.h; issue 15, DESIGN 7).
 *
 * Errors: each function returns false and, when err is not NULL and errn
 * is not 0, writes a NUL-terminated message (truncated to errn bytes). */
#ifndef VRML_IMAGE_IO_H
#define VRML_IMAGE_IO_H

#include <stdbool.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Writes 8-bit RGB pixels (width*height*3 bytes, rows top to bottom, no
 * padding) as a PNG file at zlib compression level 1, every row filtered
 * Up, whatever the path's extension, with an oFFs chunk of 0 0 pixels as
 * OpenImageIO 2.4 wrote. No gamma or colour-space conversion, and no
 * chunk that varies between runs (no time stamp, no software name): the
 * same pixels give the same file bytes. The file is written in place (not
 * atomically). */
bool image_write_png_rgb8(const char *path, const unsigned char *rgb,
                          int width, int height, char *err, size_t errn);

/* Reads the first subimage of any file OIIO can read, converted to 8 bits
 * per channel, rows top to bottom, channels interleaved. Images with more
 * than 4 channels are cut to their first 4. Alpha is returned as stored
 * (unassociated, not premultiplied). On success *pixels is a malloc'd
 * buffer of (*w)*(*h)*(*channels) bytes that the caller frees; on failure
 * *pixels is NULL and *w, *h, *channels are 0. */
bool image_read_u8(const char *path, unsigned char **pixels, int *w, int *h,
                   int *channels, char *err, size_t errn);

#ifdef __cplusplus
}
#endif

#endif
