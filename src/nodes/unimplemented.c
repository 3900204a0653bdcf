/* Unimplemented-node warnings (unimplemented.h). */
#include "unimplemented.h"

#include "node_traits.h"

void unimplemented_warn(Unimplemented *u, const Scene *s, size_t first, unsigned uses, DiagList *d)
{
    /* ids grow in file order (a node is made as its type name is read,
     * an instance's copies as the instance is), so the first node of a
     * type is its first statement */
    for (size_t k = first; k < s->node_count; k++) {
        const Node *n = s->nodes[k];
        if (!n || n->is_template || n->type->standard < 0)
            continue;
        int standard = n->type->standard;
        const NodeTraits *t = node_traits(standard);
        if (!t->missing || !(t->missing_in & uses) || u->warned[standard] || (t->missing_here && !t->missing_here(n)))
            continue;
        u->warned[standard] = true;
        scene_diag(d, DIAG_WARNING, s->url, n, "%s %s", n->type->name, t->missing);
    }
}
