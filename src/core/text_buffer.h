/* Text built in memory: one growing buffer the writers append to and hand
 * to fwrite once, instead of a locked stdio call per character (the
 * snapshot log writes megabytes a line, issue 15). A failed allocation
 * sets `failed` and later appends do nothing, so a writer checks once at
 * the end. */
#ifndef VRML_TEXT_BUFFER_H
#define VRML_TEXT_BUFFER_H

#include <stdbool.h>
#include <stddef.h>

typedef struct {
    char *data; /* not NUL-terminated */
    size_t len, cap;
    bool failed;
} TextBuffer;

void text_init(TextBuffer *b);
void text_free(TextBuffer *b);
/* Empties b, keeping its memory (and clearing failed). */
void text_clear(TextBuffer *b);
/* Room for n more bytes at b->data + b->len; false (and failed) when
 * out of memory. */
bool text_reserve(TextBuffer *b, size_t n);
void text_put(TextBuffer *b, const char *s, size_t n);
void text_puts(TextBuffer *b, const char *s);
void text_putc(TextBuffer *b, char c);
void text_printf(TextBuffer *b, const char *format, ...) __attribute__((format(printf, 2, 3)));

#endif
