/* Argument helpers. */
#include "options.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>

bool option_number(const char *s, double *out)
{
    char *end;
    errno = 0;
    *out = strtod(s, &end);
    return end != s && *end == '\0' && !errno && isfinite(*out);
}

int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}
