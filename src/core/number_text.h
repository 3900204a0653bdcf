/* Numbers as printf writes "%.6g", "%.6f" and "%d", byte for byte, into a
 * TextBuffer, without printf for the common cases (issue 15: the
 * snapshot log formats a few hundred thousand numbers a line). A value
 * whose 7th significant digit lies within 1e-6 of a rounding tie, or
 * whose magnitude the fast path cannot scale exactly enough, is left to
 * snprintf, so the output is always printf's. */
#ifndef VRML_NUMBER_TEXT_H
#define VRML_NUMBER_TEXT_H

#include "text_buffer.h"

#include <stdint.h>

void text_g6(TextBuffer *b, double v);
void text_f6(TextBuffer *b, double v);
void text_int(TextBuffer *b, int64_t v);

#endif
