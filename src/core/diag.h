/* Diagnostics: FILE:LINE:COL: error|warning: MESSAGE, collected in order.
 * Every layer reports through one (parser, events, meshes, renderer,
 * snapshots, images): the caller decides where they go, and a host can
 * install a sink that sees each one as it is added. Nothing here prints
 * but diag_print. */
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

/* Called with each diagnostic as it is added, stored or not; the Diag is
 * valid for the call only. */
typedef void (*DiagSink)(void *user, const Diag *d);

typedef struct {
    Diag *items;
    size_t count, cap;
    size_t errors, warnings;
    size_t max_warnings; /* further warnings are counted, not stored */
    DiagSink sink;       /* NULL: none */
    void *sink_user;
} DiagList;

void diag_init(DiagList *d);
/* Frees the diagnostics; the sink stays installed. */
void diag_free(DiagList *d);
void diag_set_sink(DiagList *d, DiagSink sink, void *user);
/* d NULL: the diagnostic goes nowhere (a caller that keeps none). */
void diag_add(DiagList *d, DiagSeverity sev, const char *file, int line,
              int col, const char *fmt, ...)
    __attribute__((format(printf, 6, 7)));
void diag_addv(DiagList *d, DiagSeverity sev, const char *file, int line,
               int col, const char *fmt, va_list ap);
/* One line per diagnostic, then a line saying how many were not stored. */
void diag_print(const DiagList *d, FILE *out);
/* One diagnostic's line, as diag_print writes it. */
void diag_print_one(const Diag *d, FILE *out);

#endif
