/* Canonical VRML97 output (`vrml print`): two-space indent, fields in
 * catalogue order, only values that differ from the default, DEF/USE,
 * PROTO/EXTERNPROTO declarations and ROUTEs kept where they stood.
 *
 * Numbers are written in their shortest form that reads back to the same
 * value: float32 with the fewest of 6-9 significant digits (%.Ng) that
 * round-trip, SFTime the fewest of 15-17. So print(parse(print(parse(x))))
 * equals print(parse(x)) byte for byte. */
#ifndef VRML_WRITER_H
#define VRML_WRITER_H

#include "scene.h"

#include <stdio.h>

/* Returns false on an output error. */
bool vrml_write(const Scene *s, FILE *out);
/* One node as the value of an SFNode field would be written (a
 * PROTO instance as its instance statement; NULL as NULL). */
bool vrml_write_node(const Node *n, FILE *out);

#endif
