/* Merging shapes into one world-space buffer. */
#include "batch.h"

#include <string.h>

/* Eight bytes a step: the signature covers every part every frame. */
static uint64_t mix(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (; n >= 8; p += 8, n -= 8) {
        uint64_t w;
        memcpy(&w, p, 8);
        h = (h ^ w) * 0x9E3779B97F4A7C15ull;
        h ^= h >> 29;
    }
    for (; n > 0; p++, n--)
        h = (h ^ *p) * 1099511628211ull;
    return h;
}

uint64_t batch_part_signature(const BatchPart *b)
{
    uint64_t h = 1469598103934665603ull;
    h = mix(h, &b->mesh_key, sizeof b->mesh_key);
    h = mix(h, &b->mesh_signature, sizeof b->mesh_signature);
    h = mix(h, b->model.m, sizeof b->model.m);
    h = mix(h, b->diffuse, sizeof b->diffuse);
    h = mix(h, b->specular, sizeof b->specular);
    h = mix(h, b->emissive, sizeof b->emissive);
    h = mix(h, &b->ambient_intensity, sizeof b->ambient_intensity);
    h = mix(h, &b->shininess, sizeof b->shininess);
    h = mix(h, &b->transparency, sizeof b->transparency);
    return h;
}

uint64_t batch_signature(const uint64_t *part_signatures, size_t n)
{
    return mix(1469598103934665603ull ^ n, part_signatures, n * sizeof *part_signatures);
}

uint64_t batch_layout(const BatchPart *parts, size_t n)
{
    uint64_t h = 1469598103934665603ull ^ n;
    for (size_t k = 0; k < n; k++) {
        h = mix(h, &parts[k].mesh_key, sizeof parts[k].mesh_key);
        h = mix(h, &parts[k].mesh_signature, sizeof parts[k].mesh_signature);
    }
    return h;
}

void batch_write_part(const BatchPart *b, float *out)
{
    Mat4 nm, lin = b->model, inv;
    lin.m[12] = lin.m[13] = lin.m[14] = 0.0;
    /* normals: the inverse transpose, as the vertex shader does */
    if (mat4_invert(&lin, &inv))
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++)
                nm.m[c * 4 + r] = inv.m[r * 4 + c];
    else
        mat4_identity(&nm);
    for (uint32_t v = 0; v < b->vertex_count; v++) {
        float *o = out + (size_t)v * BATCH_FLOATS;
        double p[3] = { b->positions[3 * v], b->positions[3 * v + 1], b->positions[3 * v + 2] }, w[3];
        mat4_point(&b->model, p, w);
        double nv[3] = { 0, 0, 1 }, wn[3];
        if (b->normals)
            nv[0] = b->normals[3 * v], nv[1] = b->normals[3 * v + 1], nv[2] = b->normals[3 * v + 2];
        mat4_vector(&nm, nv, wn);
        for (int c = 0; c < 3; c++) {
            o[c] = (float)w[c];
            o[3 + c] = (float)wn[c];
            o[6 + c] = b->diffuse[c];
            o[9 + c] = b->specular[c];
            o[12 + c] = b->emissive[c];
        }
        o[15] = b->ambient_intensity;
        o[16] = b->shininess;
        o[17] = b->transparency;
    }
}

bool batch_size(const BatchPart *parts, size_t n, uint32_t *vertices, uint32_t *indices)
{
    size_t nv = 0, ni = 0;
    for (size_t k = 0; k < n; k++) {
        nv += parts[k].vertex_count;
        ni += parts[k].index_count;
    }
    *vertices = (uint32_t)nv;
    *indices = (uint32_t)ni;
    return nv <= UINT32_MAX && ni <= UINT32_MAX;
}

void batch_merge(const BatchPart *parts, size_t n, float *vertices, uint32_t *indices)
{
    uint32_t base = 0, at = 0;
    for (size_t k = 0; k < n; k++) {
        const BatchPart *b = &parts[k];
        batch_write_part(b, vertices + (size_t)base * BATCH_FLOATS);
        for (uint32_t i = 0; i < b->index_count; i++)
            indices[at++] = base + b->indices[i];
        base += b->vertex_count;
    }
}
