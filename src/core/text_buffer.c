/* The growing text buffer (text_buffer.h). */
#include "text_buffer.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void text_init(TextBuffer *b) { *b = (TextBuffer){ 0 }; }

void text_free(TextBuffer *b)
{
    free(b->data);
    text_init(b);
}

void text_clear(TextBuffer *b)
{
    b->len = 0;
    b->failed = false;
}

bool text_reserve(TextBuffer *b, size_t n)
{
    if (b->failed)
        return false;
    if (n <= b->cap - b->len)
        return true;
    size_t cap = b->cap ? b->cap : 256;
    while (cap - b->len < n) {
        if (cap > ((size_t)-1) / 2) {
            b->failed = true;
            return false;
        }
        cap *= 2;
    }
    char *p = realloc(b->data, cap);
    if (!p) {
        b->failed = true;
        return false;
    }
    b->data = p;
    b->cap = cap;
    return true;
}

void text_put(TextBuffer *b, const char *s, size_t n)
{
    if (n && text_reserve(b, n)) {
        memcpy(b->data + b->len, s, n);
        b->len += n;
    }
}

void text_puts(TextBuffer *b, const char *s) { text_put(b, s, strlen(s)); }

void text_putc(TextBuffer *b, char c)
{
    if (text_reserve(b, 1))
        b->data[b->len++] = c;
}

void text_printf(TextBuffer *b, const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    char small[128];
    int n = vsnprintf(small, sizeof small, format, ap);
    va_end(ap);
    if (n < 0) {
        b->failed = true;
        return;
    }
    if ((size_t)n < sizeof small) {
        text_put(b, small, (size_t)n);
        return;
    }
    if (!text_reserve(b, (size_t)n + 1))
        return;
    va_start(ap, format);
    vsnprintf(b->data + b->len, (size_t)n + 1, format, ap);
    va_end(ap);
    b->len += (size_t)n;
}
