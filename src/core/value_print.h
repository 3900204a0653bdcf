/* Field values as text, in the three forms the runtime writes them:
 *   VALUE_VRML  `vrml print`: VRML97 syntax, numbers in the shortest text
 *               that reads back to the same float32 (6-9 digits) or, for
 *               SFTime, double (15-17); MF values "[ a, b ]", more than 8
 *               elements eight a line, indented;
 *   VALUE_TRACE the event trace: floats %.6g, SFTime %.6f, MF "[a, b]",
 *               nodes by label or NULL;
 *   VALUE_JSON  the snapshot log: true/false, floats %.6g and SFTime %.6f
 *               (null when not finite), multi-component values and MF as
 *               JSON arrays, nodes by label (a string) or null.
 * Strings are quoted with \" and \\ (JSON also escapes control
 * characters). Node values in VALUE_VRML are the writer's (it writes whole
 * nodes): here they print as NULL. */
#ifndef VRML_VALUE_PRINT_H
#define VRML_VALUE_PRINT_H

#include "text_buffer.h"
#include "value.h"

#include <stdio.h>

typedef enum { VALUE_VRML, VALUE_TRACE, VALUE_JSON } ValueStyle;

typedef struct {
    ValueStyle style;
    int depth; /* VALUE_VRML: the indent level of the field, for wrapping */
    /* how TRACE and JSON name a node (not NULL) */
    const char *(*label)(void *user, const Node *n);
    void *user;
} ValuePrinter;

void value_print(FILE *out, const Value *v, const ValuePrinter *p);
/* A string quoted in that style (NULL: empty). */
void value_print_string(FILE *out, const char *s, ValueStyle style);
/* The same appended to a TextBuffer (the fast path: no stdio per
 * character, numbers by number_text.h). */
void value_format(TextBuffer *out, const Value *v, const ValuePrinter *p);
void value_format_string(TextBuffer *out, const char *s, ValueStyle style);
/* The string's escaped text without the quotes. */
void value_format_escaped(TextBuffer *out, const char *s, ValueStyle style);

/* The shortest round-trip text of a float / double. */
void format_float(float f, char *buf, size_t n);
void format_double(double d, char *buf, size_t n);

#endif
