/* Diagnostics list. */
#include "diag.h"
#include "alloc.h"

#include <stdlib.h>
#include <string.h>

void diag_init(DiagList *d)
{
    memset(d, 0, sizeof *d);
    d->max_warnings = 100;
}

void diag_free(DiagList *d)
{
    for (size_t k = 0; k < d->count; k++) {
        free(d->items[k].file);
        free(d->items[k].message);
    }
    free(d->items);
    DiagSink sink = d->sink;
    void *user = d->sink_user;
    diag_init(d);
    diag_set_sink(d, sink, user);
}

void diag_set_sink(DiagList *d, DiagSink sink, void *user)
{
    d->sink = sink;
    d->sink_user = user;
}

void diag_addv(DiagList *d, DiagSeverity sev, const char *file, int line,
               int col, const char *fmt, va_list ap)
{
    if (!d)
        return; /* the caller keeps none */
    char buf[1024];
    vsnprintf(buf, sizeof buf, fmt, ap);
    if (d->sink) {
        Diag shown = { sev, (char *)(file ? file : "-"), line, col, buf };
        d->sink(d->sink_user, &shown);
    }
    if (sev == DIAG_ERROR)
        d->errors++;
    else if (++d->warnings > d->max_warnings)
        return;
    if (!GROW(d->items, d->cap, d->count + 1, 8))
        return; /* counted above, so the outcome is still right */
    Diag *g = &d->items[d->count++];
    g->severity = sev;
    g->file = str_dup(file ? file : "-");
    g->line = line;
    g->col = col;
    g->message = str_dup(buf);
}

void diag_add(DiagList *d, DiagSeverity sev, const char *file, int line,
              int col, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_addv(d, sev, file, line, col, fmt, ap);
    va_end(ap);
}

void diag_print_one(const Diag *g, FILE *out)
{
    /* column 0: a line-oriented input (timelines); line 0: a whole file
     * or no place in one */
    if (g->col > 0)
        fprintf(out, "%s:%d:%d: ", g->file ? g->file : "-", g->line, g->col);
    else if (g->line > 0)
        fprintf(out, "%s:%d: ", g->file ? g->file : "-", g->line);
    else
        fprintf(out, "%s: ", g->file ? g->file : "-");
    fprintf(out, "%s: %s\n", g->severity == DIAG_ERROR ? "error" : "warning",
            g->message ? g->message : "(out of memory)");
}

void diag_print(const DiagList *d, FILE *out)
{
    for (size_t k = 0; k < d->count; k++)
        diag_print_one(&d->items[k], out);
    if (d->warnings > d->max_warnings)
        fprintf(out, "(%zu more warnings not shown)\n",
                d->warnings - d->max_warnings);
}
