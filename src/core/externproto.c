/* EXTERNPROTO resolution (spec 4.9): the URLs are tried in order; the
 * first that gives a PROTO with a matching interface is used: a "#Name"
 * in the same file, or a file the parser's loader finds ("file.wrl#Name",
 * or the file's first PROTO without a fragment, 4.9.3). */
#include "parser_internal.h"

#include "alloc.h"
#include "resource.h"

#include <stdlib.h>
#include <string.h>

/* 4.9.3: the file's first PROTO, EXTERNPROTOs excluded; or the one named
 * by the fragment (an EXTERNPROTO of that name stands for its own). */
static ProtoDef *first_proto(const Scene *s, const char *name)
{
    for (size_t k = 0; k < s->statements.count; k++) {
        const Statement *st = &s->statements.items[k];
        if (st->kind != ST_PROTO)
            continue;
        if (name ? strcmp(st->u.proto->type->name, name) == 0 : !st->u.proto->external)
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

/* url without its "./" steps (a/./b, ./a): one file, one key; never two
 * files ("../" steps stay: through a link they need not cancel). NULL
 * when out of memory. */
static char *file_key(const char *url)
{
    char *k = str_dup(url);
    if (!k)
        return NULL;
    char *w = k;
    for (const char *r = url; *r;) {
        bool step_start = r == url || r[-1] == '/';
        /* never at the start before another '/': ".//x" is not "/x" */
        bool makes_absolute = w == k && r[2] == '/';
        if (step_start && r[0] == '.' && r[1] == '/' && !makes_absolute) {
            r += 2;
            continue;
        }
        *w++ = *r++;
    }
    *w = '\0';
    return k;
}

static bool in_chain(const LoadChain *c, const char *key)
{
    for (; c; c = c->parent) {
        char *other = file_key(c->path);
        bool same = other && strcmp(other, key) == 0;
        free(other);
        if (same)
            return true;
    }
    return false;
}

/* The file's scene, read once for the world; NULL with why. */
static Scene *read_file(Parser *P, const Resource *res, const char *key, char *why, size_t n)
{
    LoadedFiles *files = P->chain->files;
    for (size_t k = 0; k < files->count; k++)
        if (strcmp(files->items[k].url, key) == 0) {
            if (!files->items[k].scene)
                snprintf(why, n, "%s", files->items[k].why);
            return files->items[k].scene;
        }
    if (files->count >= PARSE_MAX_FILES) {
        snprintf(why, n, "the world's EXTERNPROTOs read more than %d files", PARSE_MAX_FILES);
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
            snprintf(why, n, "'%s' could not be read", res->url);
    } else {
        /* the file is part of the world: its warnings are the world's,
         * under its own name (once: the file is read once) */
        for (size_t k = 0; k < sub.count; k++) {
            const Diag *d = &sub.items[k];
            diag_add(P->diags, d->severity, d->file, d->line, d->col, "%s", d->message);
        }
    }
    diag_free(&sub);
    if (s && !scene_adopt_external(files->world, s)) {
        scene_free(s);
        s = NULL;
        snprintf(why, n, "out of memory");
    }
    LoadedFile f = { str_dup(key), s, s ? NULL : str_dup(why) };
    if (!f.url || (!s && !f.why) || !GROW(files->items, files->cap, files->count + 1, 8)) {
        free(f.url);
        free(f.why);
        return s; /* not kept: read again when named again */
    }
    files->items[files->count++] = f;
    return s;
}

/* Tries one loaded file. Returns the PROTO or NULL with a reason. */
static ProtoDef *load_file(Parser *P, const Resource *res, char *why, size_t n)
{
    const char *path = res->url, *fragment = res->fragment;
    char *key = file_key(path);
    if (!key) {
        snprintf(why, n, "out of memory");
        return NULL;
    }
    Scene *s = NULL;
    if (in_chain(P->chain, key))
        snprintf(why, n, "'%s' is already being read (a loop of EXTERNPROTOs)", path);
    else if (P->chain->depth + 1 >= PARSE_MAX_FILE_DEPTH)
        snprintf(why, n, "EXTERNPROTO files nest more than %d deep", PARSE_MAX_FILE_DEPTH);
    else
        s = read_file(P, res, key, why, n);
    free(key);
    if (!s)
        return NULL;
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
            impl = found && found->external ? found->impl : found; /* an EXTERNPROTO stands for its own */
            if (!found)
                snprintf(why, sizeof why, "no PROTO %s is declared before it", url + 1);
            else if (!impl)
                snprintf(why, sizeof why, "EXTERNPROTO %s has no usable definition itself", url + 1);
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
