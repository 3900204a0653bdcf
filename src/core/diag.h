/* Diagnostics: FILE:LINE:COL: error|warning: MESSAGE, collected in order.
 * The caller decides where they go; nothing here prints. */
#ifndef VRML_DIAG_H
#define VRML_DIAG_H

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

typedef enum { DIAG_WARNING, DIAG_ERROR } DiagSeverity;

typedef struct {
    DiagSeverity severity;
    char *file;     /* owned */
    int line, col;  /* 1-based; col counts bytes, 0 for none */
    char *message;  /* owned */
} Diag;

typedef struct {
    Diag *items;
    size_t count, cap;
    size_t errors, warnings;
    size_t max_warnings; /* further warnings are counted, not stored */
} DiagList;

void diag_init(DiagList *d);
void diag_free(DiagList *d);
void diag_add(DiagList *d, DiagSeverity sev, const char *file, int line,
              int col, const char *fmt, ...)
    __attribute__((format(printf, 6, 7)));
void diag_addv(DiagList *d, DiagSeverity sev, const char *file, int line,
               int col, const char *fmt, va_list ap);
/* One line per diagnostic, then a line saying how many were not stored. */
void diag_print(const DiagList *d, FILE *out);

#endif
