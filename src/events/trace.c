/* Values as the trace prints them (issue 3, value_print.h VALUE_TRACE):
 * SFBool TRUE/FALSE, floats %.6g, SFTime %.6f, strings quoted with \" and
 * \\, nodes by label or NULL, MF values as [a, b]. */
#include "world_internal.h"

#include "../core/value_print.h"

static const char *label_of(void *w, const Node *n) { return world_label(w, n); }

void trace_value(World *w, FILE *out, const Value *v)
{
    value_print(out, v, &(ValuePrinter){ VALUE_TRACE, 0, label_of, w });
}
