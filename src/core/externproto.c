/* EXTERNPROTO resolution (spec 4.9): the URLs are tried in order; the
 * first that gives a PROTO with a matching interface is used: a "#Name"
 * in the same file, or a file the parser's loader finds ("file.wrl#Name",
 * or the file's first PROTO without a fragment, 4.9.3). */
#include "parser_internal.h"

#include "resource.h"

#include <stdlib.h>
#include <string.h>

static ProtoDef *first_proto(const Scene *s, const char *name)
{
    for (size_t k = 0; k < s->statements.count; k++) {
        const Statement *st = &s->statements.items[k];
        if (st->kind == ST_PROTO && (!name || strcmp(st->u.proto->type->name, name) == 0))
            return st->u.proto;
    }
    return NULL;
}

/* 4.9.2: every member the EXTERNPROTO declares must be in the PROTO with
 * the same access and type. Writes the first mismatch to why. */
static bool interfaces_match(const NodeType *ext, const NodeType *impl, char *why, size_t n)
{
    for (int k = 0; k < ext->field_count; k++) {
        const FieldDef *e = &ext->fields[k];
        int j = node_type_field(impl, e->name);
        if (j < 0) {
            snprintf(why, n, "it has no member '%s'", e->name);
            return false;
        }
        const FieldDef *f = &impl->fields[j];
        if (f->access != e->access || f->type != e->type) {
            snprintf(why, n, "'%s' is %s %s there, %s %s here", e->name,
                     access_name(f->access), value_type_name(f->type),
                     access_name(e->access), value_type_name(e->type));
            return false;
        }
    }
    return true;
}

static bool adopt(Parser *P, ProtoDef *p, ProtoDef *impl, int line, int col)
{
    NodeType *ext = p->type;
    const NodeType *it = impl->type;
    p->impl_to_extern = malloc((size_t)(it->field_count ? it->field_count : 1) * sizeof(int));
    if (!p->impl_to_extern) {
        parse_error(P, line, col, "out of memory");
        return false;
    }
    for (int j = 0; j < it->field_count; j++)
        p->impl_to_extern[j] = node_type_field(ext, it->fields[j].name);
    /* the instance's defaults are the PROTO's (4.9.2) */
    for (int k = 0; k < ext->field_count; k++) {
        int j = node_type_field(it, ext->fields[k].name);
        value_free(&ext->fields[k].default_value);
        if (!value_copy(&ext->fields[k].default_value, &it->fields[j].default_value)) {
            parse_error(P, line, col, "out of memory");
            return false;
        }
    }
    p->impl = impl;
    ext->kinds = it->kinds;
    return true;
}

static bool in_chain(const LoadChain *c, const char *path)
{
    for (; c; c = c->parent)
        if (strcmp(c->path, path) == 0)
            return true;
    return false;
}

/* Tries one loaded file. Returns the PROTO or NULL with a reason. */
static ProtoDef *load_file(Parser *P, const Resource *res, char *why, size_t n)
{
    const char *path = res->url, *fragment = res->fragment;
    if (in_chain(P->chain, path)) {
        snprintf(why, n, "'%s' is already being read (a loop of EXTERNPROTOs)", path);
        return NULL;
    }
    if (P->chain && P->chain->depth + 1 >= PARSE_MAX_FILE_DEPTH) {
        snprintf(why, n, "EXTERNPROTO files nest more than %d deep", PARSE_MAX_FILE_DEPTH);
        return NULL;
    }
    DiagList sub;
    diag_init(&sub);
    Scene *s = parse_resource_chained(P->reg, P->loader, res, &sub, P->chain, P->nesting);
    if (!s) {
        const Diag *d = NULL;
        for (size_t k = 0; k < sub.count && !d; k++)
            if (sub.items[k].severity == DIAG_ERROR)
                d = &sub.items[k];
        if (d)
            snprintf(why, n, "%s:%d:%d: %s", d->file, d->line, d->col, d->message);
        else
            snprintf(why, n, "'%s' could not be read", path);
        diag_free(&sub);
        return NULL;
    }
    diag_free(&sub);
    if (!scene_adopt_external(P->scene, s)) {
        scene_free(s);
        snprintf(why, n, "out of memory");
        return NULL;
    }
    ProtoDef *impl = first_proto(s, fragment);
    if (!impl)
        snprintf(why, n, fragment ? "'%s' has no PROTO %s" : "'%s' has no PROTO%s", path, fragment ? fragment : "");
    return impl;
}

bool externproto_resolve(Parser *P, ProtoDef *p, int line, int col)
{
    const char *const *urls = p->urls.u.mf.data;
    char why[600] = "its URL list is empty";
    for (size_t k = 0; k < p->urls.u.mf.count; k++) {
        const char *url = urls[k];
        ProtoDef *impl = NULL;
        if (url[0] == '#') {
            ProtoDef *found = NULL;
            for (const ProtoScope *s = P->protos; s && !found; s = s->parent)
                found = name_map_get(&s->names, url + 1);
            impl = found && !found->external ? found : NULL;
            if (!impl)
                snprintf(why, sizeof why, "no PROTO %s is declared before it", url + 1);
        } else {
            Resource res;
            if (loader_load(P->loader, P->lx.file, url, &res, why, sizeof why)) {
                ProtoDef *found = load_file(P, &res, why, sizeof why);
                impl = found && found->external ? found->impl : found; /* an EXTERNPROTO of one */
                if (found && !impl)
                    snprintf(why, sizeof why, "'%s' holds EXTERNPROTO %s, which has no usable definition itself",
                             url, found->type->name);
                resource_free(&res);
            }
        }
        if (impl) {
            char mismatch[300];
            if (interfaces_match(p->type, impl->type, mismatch, sizeof mismatch))
                return adopt(P, p, impl, line, col);
            snprintf(why, sizeof why, "the PROTO at '%s' does not match: %s", url, mismatch);
        }
    }
    parse_warning(P, line, col, "EXTERNPROTO %s has no usable definition (%s); its instances have no body",
                  p->type->name, why);
    return true;
}
