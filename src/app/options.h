/* Small helpers the subcommands share for their arguments. */
#ifndef VRML_OPTIONS_H
#define VRML_OPTIONS_H

#include <stdbool.h>

/* A whole argument as a finite number. */
bool option_number(const char *s, double *out);
/* qsort order of doubles, ascending. */
int compare_doubles(const void *a, const void *b);

#endif
