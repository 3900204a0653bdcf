/* Unimplemented-node warnings (unimplemented.h). */
#include "unimplemented.h"

#include "node_traits.h"

#include <stdlib.h>

/* Where a type is told of: the statement of its file that makes its
 * node (a PROTO instance's copies are made by the instance, 4.8.3). */
typedef struct {
    const Node *node; /* the first of the type */
    const Node *at;   /* its statement's node; NULL: none yet */
    size_t file;      /* 0: the scene's own file; k: its k-th absorbed */
    int type;         /* StandardNode */
} Place;

static Place place_of(const Scene *s, const Node *n)
{
    Place p = { n, n, 0, n->type->standard };
    while (p.at->owner)
        p.at = p.at->owner;
    while (p.file < s->file_count && s->files[p.file].first_id <= p.at->id)
        p.file++;
    return p;
}

/* File order: a file before the files absorbed after it, then line and
 * column. */
static int place_order(const void *pa, const void *pb)
{
    const Place *a = pa, *b = pb;
    if (a->file != b->file)
        return a->file < b->file ? -1 : 1;
    if (a->at->line != b->at->line)
        return a->at->line < b->at->line ? -1 : 1;
    return (a->at->col > b->at->col) - (a->at->col < b->at->col);
}

void unimplemented_warn(Unimplemented *u, const Scene *s, size_t first, unsigned uses, DiagList *d)
{
    /* a node's id does not follow the file (an instance's copies are
     * made after its field values): each type's earliest statement */
    Place first_of[STANDARD_COUNT];
    for (int k = 0; k < STANDARD_COUNT; k++)
        first_of[k] = (Place){ NULL, NULL, 0, k };
    for (size_t k = first; k < s->node_count; k++) {
        const Node *n = s->nodes[k];
        if (!n || n->is_template || n->type->standard < 0)
            continue;
        int standard = n->type->standard;
        const NodeTraits *t = node_traits(standard);
        if (!t->missing || !(t->missing_in & uses) || u->warned[standard] || (t->missing_here && !t->missing_here(n)))
            continue;
        Place p = place_of(s, n);
        if (!first_of[standard].at || place_order(&p, &first_of[standard]) < 0)
            first_of[standard] = p;
    }
    size_t count = 0;
    for (int k = 0; k < STANDARD_COUNT; k++)
        if (first_of[k].at)
            first_of[count++] = first_of[k];
    qsort(first_of, count, sizeof *first_of, place_order);
    for (size_t k = 0; k < count; k++) {
        const Place *p = &first_of[k];
        u->warned[p->type] = true;
        const char *url = p->file && s->files[p->file - 1].url ? s->files[p->file - 1].url : s->url;
        diag_add(d, DIAG_WARNING, url, p->at->line, p->at->col, "%s %s", p->node->type->name,
                 node_traits(p->type)->missing);
    }
}
