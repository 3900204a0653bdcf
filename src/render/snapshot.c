/* Snapshot files: PNG plus one JSON line. */
#include "snapshot.h"

#include "../nodes/interaction.h"
#include "gl.h"
#include "image_io.h"
#include "camera.h"
#include "renderer.h"
#include "light_params.h"
#include "../core/value_print.h"
#include "sha256.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void json_string(FILE *out, const char *s) { value_print_string(out, s, VALUE_JSON); }

static void json_number(FILE *out, double v)
{
    if (isfinite(v))
        fprintf(out, "%.6g", v);
    else
        fputs("null", out); /* JSON has no inf or NaN */
}

static const char *label_of(void *w, const Node *n) { return world_label(w, n); }

static void json_value(FILE *out, World *w, const Value *v)
{
    value_print(out, v, &(ValuePrinter){ VALUE_JSON, 0, label_of, w });
}

static void json_vec3(FILE *out, const double *v)
{
    fputc('[', out);
    for (int k = 0; k < 3; k++) {
        if (k)
            fputc(',', out);
        json_number(out, v[k]);
    }
    fputc(']', out);
}

/* One light as it lit the frame: world-space location and direction. */
static void json_light(FILE *out, World *w, const char *label, const char *type, const Light *l)
{
    fputs("{\"label\":", out);
    json_string(out, label);
    fprintf(out, ",\"type\":\"%s\",\"on\":%s,\"intensity\":", type, l->on ? "true" : "false");
    json_number(out, l->intensity);
    fputs(",\"ambientIntensity\":", out);
    json_number(out, l->ambient_intensity);
    fputs(",\"color\":", out);
    json_vec3(out, l->color);
    if (l->kind != LIGHT_DIRECTIONAL) {
        fputs(",\"location\":", out);
        json_vec3(out, l->location);
    }
    if (l->kind != LIGHT_POINT) {
        fputs(",\"direction\":", out);
        json_vec3(out, l->direction);
    }
    if (l->kind != LIGHT_DIRECTIONAL) {
        fputs(",\"radius\":", out);
        json_number(out, l->radius);
        fputs(",\"attenuation\":", out);
        json_vec3(out, l->attenuation);
    }
    if (l->kind == LIGHT_SPOT) {
        fputs(",\"beamWidth\":", out);
        json_number(out, l->beam_width);
        fputs(",\"cutOffAngle\":", out);
        json_number(out, l->cut_off_angle);
    }
    fputc('}', out);
    (void)w;
}

static bool wanted(const char *const *fields, const char *label, const char *name)
{
    if (!fields)
        return true;
    size_t ll = strlen(label);
    for (; *fields; fields++)
        if (strncmp(*fields, label, ll) == 0 && (*fields)[ll] == '.' && strcmp(*fields + ll + 1, name) == 0)
            return true;
    return false;
}

bool snapshot_write(const SnapshotSink *sink, int index, double t, const unsigned char *rgb,
                    int width, int height, World *w, const Scene *s, const Frame *f,
                    bool headlight, DiagList *diags)
{
    char name[32], path[4096], err[1024];
    snprintf(name, sizeof name, "%04d.png", index);
    snprintf(path, sizeof path, "%s/%s", sink->dir, name);
    if (!image_write_png_rgb8(path, rgb, width, height, err, sizeof err)) {
        diag_add(diags, DIAG_ERROR, path, 0, 0, "%s", err);
        return false;
    }
    char digest[65];
    sha256_hex(rgb, (size_t)width * (size_t)height * 3, digest);
    FILE *out = sink->jsonl;
    fprintf(out, "{\"index\":%d,\"t\":", index);
    json_number(out, t);
    fprintf(out, ",\"image\":\"%s\",\"pixels_sha256\":\"%s\",\"lights\":[", name, digest);
    bool first = true;
    Light l;
    if (headlight) {
        headlight_params(f, &l);
        json_light(out, w, "headlight", "DirectionalLight", &l);
        first = false;
    }
    for (size_t k = 0; k < f->nlights; k++) {
        if (!first)
            fputc(',', out);
        light_params(&f->lights[k], &l);
        json_light(out, w, world_label(w, f->lights[k].node), f->lights[k].node->type->name, &l);
        first = false;
    }
    fputs("],\"fields\":{", out);
    first = true;
    for (size_t k = 0; k < s->node_count; k++) {
        const Node *n = s->nodes[k];
        if (!n || n->is_template || !n->name)
            continue;
        const char *label = world_label(w, n);
        for (int j = 0; j < n->type->field_count; j++) {
            const FieldDef *fd = &n->type->fields[j];
            if (fd->access != ACC_EXPOSED || !wanted(sink->fields, label, fd->name))
                continue;
            if (!first)
                fputc(',', out);
            char key[600];
            snprintf(key, sizeof key, "%s.%s", label, fd->name);
            json_string(out, key);
            fputc(':', out);
            json_value(out, w, &n->values[j]);
            first = false;
        }
    }
    fputs("}}\n", out);
    if (ferror(out)) {
        diag_add(diags, DIAG_ERROR, sink->dir, 0, 0, "cannot write snapshots.jsonl");
        return false;
    }
    return true;
}

/* RGBA rows bottom to top -> RGB rows top to bottom, averaging ss x ss
 * blocks. */
static void to_rgb(const unsigned char *rgba, int w, int h, int ss, unsigned char *rgb)
{
    int W = w * ss;
    unsigned n = (unsigned)(ss * ss);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            for (int c = 0; c < 3; c++) {
                unsigned sum = 0;
                for (int dy = 0; dy < ss; dy++)
                    for (int dx = 0; dx < ss; dx++) {
                        size_t sy = (size_t)((h - 1 - y) * ss + dy), sx = (size_t)(x * ss + dx);
                        sum += rgba[(sy * (size_t)W + sx) * 4 + (size_t)c];
                    }
                rgb[((size_t)y * (size_t)w + (size_t)x) * 3 + (size_t)c] = (unsigned char)((sum + n / 2) / n);
            }
}

bool snapshot_draw(Headless *h, SnapshotPixels pixels, void *user, const SnapshotSink *sink, int index,
                   double t, World *w, const Scene *s, int width, int height, int ss,
                   unsigned char *rgb, DiagList *diags)
{
    Frame f;
    if (!interaction_frame(w, &f)) { /* what the viewer sees (the World's bound nodes) */
        diag_add(diags, DIAG_ERROR, s->url, 0, 0, "out of memory");
        return false;
    }
    bool ok = headless_draw(h, &f, width * ss, height * ss, diags);
    if (ok) {
        glFinish();
        const unsigned char *rgba = pixels(user, width * ss, height * ss);
        if (!rgba) {
            diag_add(diags, DIAG_ERROR, s->url, 0, 0, "out of memory reading the frame's pixels");
            ok = false;
        } else {
            to_rgb(rgba, width, height, ss, rgb);
            ok = snapshot_write(sink, index, t, rgb, width, height, w, s, &f, camera_headlight_on(&f), diags);
        }
    }
    frame_free(&f);
    return ok;
}

const unsigned char *snapshot_read_framebuffer(void *user, int width, int height)
{
    SnapshotBuffer *b = user;
    size_t need = (size_t)width * (size_t)height * 4;
    if (need > b->size) {
        unsigned char *p = realloc(b->rgba, need);
        if (!p)
            return NULL;
        b->rgba = p;
        b->size = need;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, b->rgba);
    return b->rgba;
}
