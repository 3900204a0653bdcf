/* Image files through OpenImageIO, behind a C API.
 *
 * OpenImageIO is C++ only; image_io.cpp is an extern "C" shim that catches
 * every exception and reports it as an error string. Linking it costs
 * ~0.4 s of process start (OIIO pulls ~260 shared libraries), so it lives
 * in its own library (vrml_image) that only the commands that write or
 * read images link (DESIGN 7).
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
 * padding) as a PNG file at zlib compression level 1, whatever the path's
 * extension. No gamma or colour-space conversion, and no chunk that varies
 * between runs (no time stamp, no software name): the same pixels give
 * the same file bytes. The file is written in place (not atomically). */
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
