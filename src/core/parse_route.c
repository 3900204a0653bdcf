/* ROUTE statements (4.10.2). */
#include "parser_internal.h"

#include "alloc.h"

#include <stdlib.h>
#include <string.h>

/* ROUTE a.eventOut TO b.eventIn (4.10.2): both ends exist, an eventOut or
 * exposedField to an eventIn or exposedField, and the types are equal. */
static bool route_ends(Parser *P, Route **out, char *names[3]);

bool parse_route(Parser *P, Route **out)
{
    /* token text lives until the next token: the three names are copied,
     * to the heap (4 KB each, in a recursive parser) */
    char *names[3] = { NULL, NULL, NULL };
    bool ok = route_ends(P, out, names);
    for (int k = 0; k < 3; k++)
        free(names[k]);
    return ok;
}

/* names[0..2]: the from node, its eventOut, the to node, as read. */
static bool route_ends(Parser *P, Route **out, char *names[3])
{
    Token from, fo, to_kw, to, ti;
    if (!expect_id(P, &from, "a node name after ROUTE"))
        return false;
    if (!(names[0] = str_dup(from.text)))
        return oom_at(P, from.line, from.col);
    if (!expect(P, TK_PERIOD, "'.' after the node name") ||
        !expect_id(P, &fo, "an eventOut name"))
        return false;
    if (!(names[1] = str_dup(fo.text)))
        return oom_at(P, fo.line, fo.col);
    const char *from_name = names[0], *fo_name = names[1];
    if (!expect_id(P, &to_kw, "TO"))
        return false;
    if (strcmp(to_kw.text, "TO") != 0) {
        parse_error(P, to_kw.line, to_kw.col, "expected TO, found '%s'", to_kw.text);
        return false;
    }
    Node *a = name_map_get(P->defs, from_name);
    if (!a) {
        parse_error(P, from.line, from.col, "ROUTE from unknown node name '%s' (a ROUTE must follow the DEF of both nodes)", from_name);
        return false;
    }
    Access acc;
    int ka = node_type_event(a->type, fo_name, false, &acc);
    if (ka < 0 || (acc != ACC_EVENTOUT && acc != ACC_EXPOSED)) {
        if (ka >= 0)
            parse_error(P, fo.line, fo.col, "expected an eventOut of %s (%s), found %s '%s'", from_name, a->type->name, access_name(acc), fo_name);
        else
            parse_error(P, fo.line, fo.col, "%s (%s) has no eventOut '%s'", from_name, a->type->name, fo_name);
        return false;
    }
    if (!expect_id(P, &to, "a node name after TO"))
        return false;
    if (!(names[2] = str_dup(to.text)))
        return oom_at(P, to.line, to.col);
    const char *to_name = names[2];
    if (!expect(P, TK_PERIOD, "'.' after the node name") ||
        !expect_id(P, &ti, "an eventIn name"))
        return false;
    Node *b = name_map_get(P->defs, to_name);
    if (!b) {
        parse_error(P, to.line, to.col, "ROUTE to unknown node name '%s' (a ROUTE must follow the DEF of both nodes)", to_name);
        return false;
    }
    int kb = node_type_event(b->type, ti.text, true, &acc);
    if (kb < 0 || (acc != ACC_EVENTIN && acc != ACC_EXPOSED)) {
        if (kb >= 0)
            parse_error(P, ti.line, ti.col, "expected an eventIn of %s (%s), found %s '%s'", to_name, b->type->name, access_name(acc), ti.text);
        else
            parse_error(P, ti.line, ti.col, "%s (%s) has no eventIn '%s'", to_name, b->type->name, ti.text);
        return false;
    }
    ValueType ta = a->type->fields[ka].type, tb = b->type->fields[kb].type;
    if (ta != tb) {
        parse_error(P, ti.line, ti.col, "ROUTE type mismatch: %s.%s is %s, %s.%s is %s",
                    from_name, fo_name, value_type_name(ta), to_name, ti.text, value_type_name(tb));
        return false;
    }
    Route *r = scene_new_route(P->scene);
    if (!r)
        return oom_at(P, from.line, from.col);
    r->from = a;
    r->from_field = ka;
    r->to = b;
    r->to_field = kb;
    r->line = from.line;
    r->col = from.col;
    *out = r;
    return true;
}
