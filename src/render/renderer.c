/* The renderer: shader programs, the mesh cache, uniforms per shape. */
#include "renderer.h"
#include "../core/alloc.h"

#include "../nodes/catalog.h"
#include "../nodes/mesh.h"
#include "../core/resource.h"
#include "batch.h"
#include "cull.h"
#include "framebuffers.h"
#include "image_io.h"
#include "../core/name_map.h"
#include "gl.h"
#include "light_params.h"
#include "peel.h"
#include "shaders.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The culled index buffers of a mesh or batch (cull.h), one for each of
 * the last few views (a mesh USEd under several transforms has one each),
 * kept while the view is the same. */
#define CULLED_VIEWS 4
typedef struct {
    struct {
        GLuint ebo;
        GLsizei count;
        uint64_t signature;
        bool valid;
    } views[CULLED_VIEWS];
    unsigned next; /* the one to make next */
} Culled;

static void drop_culled(Culled *c)
{
    for (int k = 0; k < CULLED_VIEWS; k++)
        glDeleteBuffers(1, &c->views[k].ebo);
}

/* A mesh on the GPU, for one geometry node. */
typedef struct {
    const Node *geometry;
    uint32_t signature;   /* changes of the node and the nodes it uses */
    bool used;            /* drawn this frame (others are dropped) */
    GLuint vao, buffers[5];
    GLsizei index_count;
    MeshPrimitive primitive;
    bool solid, has_colors, has_normals;
    float bbox_min[3], bbox_max[3];
    float *cpu_positions, *cpu_normals; /* triangle meshes keep a CPU copy */
    uint32_t *cpu_indices;              /* for culling (normals: small ones, */
    uint32_t cpu_vertices;              /* for batching, batch.h) */
    Culled culled;
} GpuMesh;

typedef struct {
    uint64_t signature;
    bool used;
    GLuint vao, buffers[2];
    GLsizei index_count;
    float *positions; /* world space, and the indices: for culling */
    uint32_t *indices, vertex_count;
    Culled culled;
} GpuBatch;

typedef struct {
    const Node *texture;
    uint32_t signature;
    bool used;
    GLuint id;
    int components;
    bool translucent;     /* some alpha below 255 */
} GpuTexture;

/* A linked program and its uniform locations, looked up once per name:
 * thousands of shapes a frame set the same few dozen uniforms. */
typedef struct {
    unsigned key;          /* the variant (shaders.h) */
    int lights[3];         /* its light loops' bounds, by kind */
    bool light_pass;       /* the deferred light pass, not a shape's */
    GLuint id;
    NameMap locations;     /* name -> location + 2 (0 means not looked up) */
    unsigned frame;        /* the frame its per-frame uniforms were set for */
    uint64_t used;         /* r->uses when it last drew */
    uint64_t light_serial; /* the LightList its light uniforms hold */
} Program;


/* The lights of the shapes of one scope of DirectionalLights (4.6.6),
 * sorted by kind, made again when the scope or the frame changes. A few
 * are kept: transparent shapes, sorted by depth, alternate between
 * scopes, and each list made anew is uploaded anew. */
#define LIGHT_LISTS 8
typedef struct {
    uint64_t serial; /* new for every list made; 0 is none */
    unsigned frame;
    const DrawItem *shape; /* one of the scope's, in that frame */
    Light lights[SHADER_MAX_LIGHTS];
    int count[3];    /* by LightKind */
} LightList;

struct Renderer {
    Program *programs[RENDER_PROGRAMS_MAX];
    size_t nprograms, programs_kept; /* renderer_keep_programs */
    LightList light_lists[LIGHT_LISTS]; /* the frame's last few scopes' */
    unsigned next_list;
    uint64_t light_serial, uses;
    Program background;
    RenderLighting lighting;
    RenderCulling culling;
    RenderStats stats; /* of the last frame */
    DiagList *warnings; /* renderer_report_to; NULL: none kept */
    Framebuffers framebuffers;
    Peel peel;
    int peel_layers; /* renderer_set_peel_layers */
    unsigned frame;
    Fog fog;                         /* this frame's */
    GLuint empty_vao;
    GpuBatch *batches;
    size_t nbatches, batches_cap;
    const Node **index_keys; /* geometry node -> its slot in meshes, open */
    size_t *index_slots;     /* addressing; rebuilt when slots move */
    size_t index_cap;
    GpuMesh *meshes;
    size_t nmeshes, meshes_cap;
    GpuTexture *textures;
    size_t ntextures, textures_cap;
};

/* A shader from its #version line, the variant's #defines, the lighting
 * functions when it lights, and its body. */
static GLuint compile(GLenum kind, const char *defines, bool lighting, const char *src, char *err, size_t errn)
{
    GLuint s = glCreateShader(kind);
    const char *parts[4] = { "#version 330 core\n", defines, lighting ? lighting_functions : "", src };
    glShaderSource(s, 4, parts, NULL);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024];
        glGetShaderInfoLog(s, sizeof log, NULL, log);
        snprintf(err, errn, "shader does not compile: %s", log);
        glDeleteShader(s);
        return 0;
    }
    return s;
}

static GLuint link_program(const char *defines, const char *vs, const char *fs, bool lighting, char *err,
                           size_t errn)
{
    GLuint v = compile(GL_VERTEX_SHADER, defines, false, vs, err, errn);
    GLuint f = v ? compile(GL_FRAGMENT_SHADER, defines, lighting, fs, err, errn) : 0;
    if (!f) {
        glDeleteShader(v);
        return 0;
    }
    GLuint p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[1024];
        glGetProgramInfoLog(p, sizeof log, NULL, log);
        snprintf(err, errn, "shaders do not link: %s", log);
        glDeleteProgram(p);
        return 0;
    }
    return p;
}

Renderer *renderer_new(char *err, size_t errn)
{
    Renderer *r = calloc(1, sizeof *r);
    if (!r) {
        snprintf(err, errn, "out of memory");
        return NULL;
    }
    r->programs_kept = RENDER_PROGRAMS_MAX;
    r->peel_layers = RENDER_PEEL_LAYERS;
    name_map_init(&r->background.locations);
    /* the background and the commonest variant (lit, the headlight) at
     * once: a broken GL shows here */
    char defines[512];
    static const int headlight[3] = { 1, 0, 0 };
    shader_variant_defines(SHADER_LIT, headlight, defines, sizeof defines);
    Program *lit = calloc(1, sizeof *lit);
    if (!lit)
        snprintf(err, errn, "out of memory");
    GLuint id = lit ? link_program(defines, shape_vertex_shader, shape_fragment_shader, true, err, errn) : 0;
    if (id) {
        lit->key = SHADER_LIT;
        memcpy(lit->lights, headlight, sizeof lit->lights);
        lit->id = id;
        name_map_init(&lit->locations);
        r->programs[r->nprograms++] = lit;
    } else {
        free(lit);
    }
    r->background.id = id ? link_program("", background_vertex_shader, background_fragment_shader, false, err, errn)
                          : 0;
    if (!r->background.id) {
        renderer_free(r);
        return NULL;
    }
    glGenVertexArrays(1, &r->empty_vao);
    return r;
}

static void drop_mesh(GpuMesh *m)
{
    glDeleteVertexArrays(1, &m->vao);
    glDeleteBuffers(5, m->buffers);
    drop_culled(&m->culled);
    free(m->cpu_positions);
    free(m->cpu_normals);
    free(m->cpu_indices);
}

static void drop_batch(GpuBatch *b)
{
    glDeleteVertexArrays(1, &b->vao);
    glDeleteBuffers(2, b->buffers);
    drop_culled(&b->culled);
    free(b->positions);
    free(b->indices);
}

static void drop_program(Program *p)
{
    glDeleteProgram(p->id);
    name_map_free(&p->locations);
    free(p);
}

void renderer_reset(Renderer *r)
{
    for (size_t k = 0; k < r->nmeshes; k++)
        drop_mesh(&r->meshes[k]);
    for (size_t k = 0; k < r->ntextures; k++)
        glDeleteTextures(1, &r->textures[k].id);
    for (size_t k = 0; k < r->nbatches; k++)
        drop_batch(&r->batches[k]);
    r->nmeshes = r->ntextures = r->nbatches = 0;
    if (r->index_cap)
        memset(r->index_keys, 0, r->index_cap * sizeof *r->index_keys);
}

void renderer_free(Renderer *r)
{
    if (!r)
        return;
    renderer_reset(r);
    free(r->batches);
    free(r->meshes);
    free(r->textures);
    free(r->index_keys);
    free(r->index_slots);
    for (size_t k = 0; k < r->nprograms; k++)
        drop_program(r->programs[k]);
    framebuffers_release(&r->framebuffers);
    peel_release(&r->peel);
    if (r->peel.composite)
        glDeleteProgram(r->peel.composite);
    if (r->peel.resolve)
        glDeleteProgram(r->peel.resolve);
    if (r->background.id)
        glDeleteProgram(r->background.id);
    name_map_free(&r->background.locations);
    if (r->empty_vao)
        glDeleteVertexArrays(1, &r->empty_vao);
    free(r);
}

/* The node in field `name` when it is of type `type`: a node of another
 * kind there is only a warning at load time (a Box as a material), and
 * then it is as if the field were NULL. */
static const Node *typed_node(const Node *n, WellKnownField name, StandardNode type)
{
    const Value *v = node_known(n, name);
    const Node *c = v && v->type == VT_SFNode && v->u.node ? node_standing_for(v->u.node) : NULL;
    return c && c->type->standard == (int)type ? c : NULL;
}

static const Node *field_node(const Node *n, WellKnownField name)
{
    const Value *v = node_known(n, name);
    return v && v->type == VT_SFNode && v->u.node ? node_standing_for(v->u.node) : NULL;
}

/* What a mesh depends on: the geometry and its coord/normal/color/texCoord
 * nodes (their change counters add up to a signature). */
static uint32_t geometry_signature(const Node *g)
{
    uint32_t s = g->changes * 2654435761u;
    static const WellKnownField parts[] = { WF_coord, WF_normal, WF_color, WF_texCoord };
    for (int k = 0; k < 4; k++) {
        const Node *p = field_node(g, parts[k]);
        if (p)
            s += (p->changes + 1u) * (uint32_t)(k + 3) * 40503u + (uint32_t)(uintptr_t)p->id;
    }
    return s;
}

/* The mesh index: thousands of shapes must not search the cache. The
 * map is internal; its order reaches nothing. */
static size_t index_pos(const Renderer *r, const Node *g)
{
    size_t k = (size_t)(((uintptr_t)g >> 4) * 0x9E3779B97F4A7C15ull) & (r->index_cap - 1);
    while (r->index_keys[k] && r->index_keys[k] != g)
        k = (k + 1) & (r->index_cap - 1);
    return k;
}

static bool index_rebuild(Renderer *r)
{
    size_t cap = 64;
    while (cap < r->nmeshes * 2 + 2)
        cap *= 2;
    const Node **keys = calloc(cap, sizeof *keys);
    size_t *slots = calloc(cap, sizeof *slots);
    if (!keys || !slots) {
        free(keys);
        free(slots);
        return false;
    }
    free(r->index_keys);
    free(r->index_slots);
    r->index_keys = keys;
    r->index_slots = slots;
    r->index_cap = cap;
    for (size_t k = 0; k < r->nmeshes; k++) {
        size_t p = index_pos(r, r->meshes[k].geometry);
        keys[p] = r->meshes[k].geometry;
        slots[p] = k;
    }
    return true;
}

static GpuMesh *mesh_for(Renderer *r, const Node *g)
{
    uint32_t sig = geometry_signature(g);
    GpuMesh *slot = NULL;
    if (r->index_cap) {
        size_t p = index_pos(r, g);
        if (r->index_keys[p])
            slot = &r->meshes[r->index_slots[p]];
    }
    if (slot && slot->signature == sig) {
        slot->used = true;
        return slot;
    }
    Mesh m;
    if (!mesh_build(g, &m))
        return NULL;
    if (!slot) {
        if (!GROW(r->meshes, r->meshes_cap, r->nmeshes + 1, 64)) {
            mesh_free(&m);
            return NULL;
        }
        slot = &r->meshes[r->nmeshes++];
        slot->geometry = g;
        if (r->nmeshes * 2 + 2 > r->index_cap) {
            if (!index_rebuild(r)) {
                r->nmeshes--;
                mesh_free(&m);
                return NULL;
            }
        } else {
            size_t p = index_pos(r, g);
            r->index_keys[p] = g;
            r->index_slots[p] = (size_t)(slot - r->meshes);
        }
    } else {
        drop_mesh(slot);
    }
    memset(slot, 0, sizeof *slot);
    slot->geometry = g;
    slot->signature = sig;
    slot->used = true;
    slot->primitive = m.primitive;
    slot->solid = m.solid;
    slot->index_count = (GLsizei)m.index_count;
    slot->has_colors = m.colors != NULL;
    slot->has_normals = m.normals != NULL;
    memcpy(slot->bbox_min, m.bbox_min, sizeof slot->bbox_min);
    memcpy(slot->bbox_max, m.bbox_max, sizeof slot->bbox_max);
    glGenVertexArrays(1, &slot->vao);
    glBindVertexArray(slot->vao);
    glGenBuffers(5, slot->buffers);
    const float *arrays[4] = { m.positions, m.normals, m.colors, m.texcoords };
    const int widths[4] = { 3, 3, 3, 2 };
    for (int a = 0; a < 4; a++) {
        if (!arrays[a]) {
            glDisableVertexAttribArray((GLuint)a);
            continue;
        }
        glBindBuffer(GL_ARRAY_BUFFER, slot->buffers[a]);
        glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(m.vertex_count * (size_t)widths[a] * sizeof(float)),
                     arrays[a], GL_STATIC_DRAW);
        glVertexAttribPointer((GLuint)a, widths[a], GL_FLOAT, GL_FALSE, 0, NULL);
        glEnableVertexAttribArray((GLuint)a);
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, slot->buffers[4]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(m.index_count * sizeof(uint32_t)), m.indices,
                 GL_STATIC_DRAW);
    glBindVertexArray(0);
    if (m.primitive == MESH_TRIANGLES) {
        bool batchable = !m.colors && m.vertex_count <= BATCH_MAX_MESH_VERTICES;
        size_t pv = (size_t)m.vertex_count * 3 * sizeof(float);
        slot->cpu_positions = malloc(pv ? pv : 1);
        slot->cpu_normals = m.normals && batchable ? malloc(pv ? pv : 1) : NULL;
        slot->cpu_indices = malloc(m.index_count ? m.index_count * sizeof(uint32_t) : 1);
        if (slot->cpu_positions && slot->cpu_indices && (!m.normals || !batchable || slot->cpu_normals)) {
            if (pv) {
                memcpy(slot->cpu_positions, m.positions, pv);
                if (slot->cpu_normals)
                    memcpy(slot->cpu_normals, m.normals, pv);
            }
            if (m.index_count)
                memcpy(slot->cpu_indices, m.indices, m.index_count * sizeof(uint32_t));
            slot->cpu_vertices = m.vertex_count;
        } else {
            free(slot->cpu_positions);
            free(slot->cpu_normals);
            free(slot->cpu_indices);
            slot->cpu_positions = slot->cpu_normals = NULL;
            slot->cpu_indices = NULL;
        }
    }
    mesh_free(&m);
    return slot;
}

/* A texture's pixels as RGBA rows bottom to top (GL's t = 0 first) and
 * its component count (Table 4.5), or 0 components when it has none. */
typedef struct {
    unsigned char *rgba;
    int width, height, components;
} TexturePixels;

/* Whether some pixel's alpha is below 255: a texture with an alpha
 * channel that is everywhere opaque draws as an opaque one. */
static bool translucent(const TexturePixels *t)
{
    size_t n = (size_t)t->width * (size_t)t->height;
    for (size_t k = 0; k < n; k++)
        if (t->rgba[4 * k + 3] != 255)
            return true;
    return false;
}

/* 6.33 PixelTexture: the SFImage, rows already bottom to top, each pixel
 * an int with the high byte first (5.5). */
static bool pixel_texture(const Node *t, TexturePixels *out)
{
    const Image *img = &t->values[F_PixelTexture_image].u.img;
    if (img->width <= 0 || img->height <= 0 || img->components < 1)
        return false;
    size_t n = (size_t)img->width * (size_t)img->height;
    out->rgba = malloc(n * 4);
    if (!out->rgba)
        return false;
    int c = img->components;
    for (size_t k = 0; k < n; k++) {
        uint32_t p = img->pixels[k];
        unsigned char b[4] = { 0, 0, 0, 0 };
        for (int j = 0; j < c; j++)
            b[j] = (unsigned char)(p >> (8 * (c - 1 - j)));
        unsigned char *o = out->rgba + 4 * k;
        if (c <= 2) {
            o[0] = o[1] = o[2] = b[0];
            o[3] = c == 2 ? b[1] : 255;
        } else {
            o[0] = b[0], o[1] = b[1], o[2] = b[2];
            o[3] = c == 4 ? b[3] : 255;
        }
    }
    out->width = img->width;
    out->height = img->height;
    out->components = c;
    return true;
}

/* 6.22 ImageTexture: the first of its URLs that reads as an image, local
 * files relative to the world (fetching URLs is the resource issue's;
 * 4.5.3: inside a PROTO too, relative to the file that instantiates it).
 * Image files list rows top to bottom: they are turned over. Without
 * one, why the first URL failed goes to why. */
static bool image_texture(const Node *t, const char *base, TexturePixels *out, char *why, size_t whyn)
{
    const Value *urls = &t->values[F_ImageTexture_url];
    for (size_t k = 0; k < urls->u.mf.count; k++) {
        const char *url = ((char **)urls->u.mf.data)[k];
        char *fragment = NULL;
        char *path = resource_resolve_local(base, url, &fragment);
        free(fragment);
        if (!path) {
            if (k == 0)
                snprintf(why, whyn, "\"%s\" is not a local file", url);
            continue;
        }
        unsigned char *px = NULL;
        int w = 0, h = 0, c = 0;
        char err[256];
        bool ok = image_read_u8(path, &px, &w, &h, &c, err, sizeof err);
        free(path);
        if (!ok || w <= 0 || h <= 0 || c < 1 || c > 4) {
            if (k == 0 && ok)
                snprintf(why, whyn, "\"%s\": not a 1 to 4 channel image", url);
            else if (k == 0)
                snprintf(why, whyn, "%s", err); /* it names the file */
            free(px);
            continue;
        }
        out->rgba = malloc((size_t)w * (size_t)h * 4);
        if (!out->rgba) {
            free(px);
            return false;
        }
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                const unsigned char *i = px + ((size_t)(h - 1 - y) * (size_t)w + (size_t)x) * (size_t)c;
                unsigned char *o = out->rgba + ((size_t)y * (size_t)w + (size_t)x) * 4;
                o[0] = i[0];
                o[1] = c >= 3 ? i[1] : i[0];
                o[2] = c >= 3 ? i[2] : i[0];
                o[3] = c == 2 ? i[1] : c == 4 ? i[3] : 255;
            }
        free(px);
        out->width = w;
        out->height = h;
        out->components = c;
        return true;
    }
    return false;
}

/* The GPU texture of a texture node; one that cannot be had is kept as
 * "none" (components 0), so it is not read again every frame. */
static GpuTexture *texture_for(Renderer *r, const Node *t, const char *base)
{
    bool pixel = t->type->standard == STANDARD_PixelTexture;
    if (!pixel && t->type->standard != STANDARD_ImageTexture)
        return NULL; /* MovieTexture: the texture issue */
    uint32_t sig = t->changes;
    GpuTexture *g = NULL;
    for (size_t k = 0; k < r->ntextures && !g; k++)
        if (r->textures[k].texture == t) {
            if (r->textures[k].signature == sig) {
                r->textures[k].used = true;
                return r->textures[k].components ? &r->textures[k] : NULL;
            }
            /* changed: made again in its slot, so indices stay */
            g = &r->textures[k];
            glDeleteTextures(1, &g->id);
        }
    if (!g && !GROW(r->textures, r->textures_cap, r->ntextures + 1, 16))
        return NULL;
    if (!g)
        g = &r->textures[r->ntextures++];
    TexturePixels tp = { NULL, 0, 0, 0 };
    char why[512] = "";
    bool ok = pixel ? pixel_texture(t, &tp) : image_texture(t, base, &tp, why, sizeof why);
    size_t urls = pixel ? 0 : t->values[F_ImageTexture_url].u.mf.count;
    if (!ok && urls && r->warnings) {
        /* once per texture (it is kept as none), at the statement of the
         * file that holds it: a node copied into a PROTO instance is
         * told by the instance */
        const Node *at = t;
        while (at->owner)
            at = at->owner;
        diag_add(r->warnings, DIAG_WARNING, base ? base : "(world)", at->line, at->col,
                 "ImageTexture: none of its %zu url%s could be read as an image (%s); drawn untextured", urls,
                 urls == 1 ? "" : "s", why[0] ? why : "out of memory");
    }
    g->texture = t;
    g->signature = sig;
    g->used = true;
    g->components = ok ? tp.components : 0;
    g->translucent = ok && translucent(&tp);
    g->id = 0;
    if (!ok)
        return NULL;
    glGenTextures(1, &g->id);
    glBindTexture(GL_TEXTURE_2D, g->id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, tp.width, tp.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, tp.rgba);
    free(tp.rgba);
    bool rs = t->values[pixel ? F_PixelTexture_repeatS : F_ImageTexture_repeatS].u.b;
    bool rt = t->values[pixel ? F_PixelTexture_repeatT : F_ImageTexture_repeatT].u.b;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, rs ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, rt ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    /* PixelTextures are small and exact: nearest; images: mipmapped */
    if (pixel) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    } else {
        glGenerateMipmap(GL_TEXTURE_2D);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    return g;
}

bool renderer_headlight_on(const Frame *f)
{
    return f->navigation ? f->navigation->values[F_NavigationInfo_headlight].u.b : true;
}

double renderer_vertical_fov(const Frame *f, int width, int height)
{
    double fov = f->viewpoint ? f->viewpoint->values[F_Viewpoint_fieldOfView].u.f : 0.785398;
    if (!(fov > 0.0 && fov < 3.14159))
        fov = 0.785398;
    if (width >= height)
        return fov;
    return 2.0 * atan(tan(fov / 2.0) * (double)height / (double)width);
}

static GLint loc(Program *p, const char *name)
{
    intptr_t v = (intptr_t)name_map_get(&p->locations, name);
    if (v)
        return (GLint)(v - 2);
    GLint l = glGetUniformLocation(p->id, name);
    name_map_put(&p->locations, name, (void *)(intptr_t)(l + 2));
    return l;
}

static void set_vec3(Program *p, const char *name, const float *v) { glUniform3fv(loc(p, name), 1, v); }

static void uniform_array_name(char *buf, size_t n, const char *base, int k)
{
    snprintf(buf, n, "%s[%d]", base, k);
}

static void set_array_vec3(Program *p, const char *base, int k, const double *v)
{
    char name[64];
    uniform_array_name(name, sizeof name, base, k);
    float f[3] = { (float)v[0], (float)v[1], (float)v[2] };
    glUniform3fv(loc(p, name), 1, f);
}

static void set_array_float(Program *p, const char *base, int k, double v)
{
    char name[64];
    uniform_array_name(name, sizeof name, base, k);
    glUniform1f(loc(p, name), (float)v);
}

static void affine_to_float(const Affine *a, float m[16])
{
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            m[c * 4 + r] = r < 3 ? (float)a->m[r][c] : (c == 3 ? 1.0f : 0.0f);
}

/* One light's uniforms: the parameters the CPU reference uses too. */
static void upload_light(Program *p, int k, const Light *l)
{
    char name[64];
    set_array_vec3(p, "u_light_color", k, l->color);
    set_array_float(p, "u_light_intensity", k, l->intensity);
    set_array_float(p, "u_light_ambient", k, l->ambient_intensity);
    set_array_vec3(p, "u_light_direction", k, l->direction);
    set_array_vec3(p, "u_light_location", k, l->location);
    set_array_vec3(p, "u_light_local_location", k, l->local_location);
    set_array_vec3(p, "u_light_attenuation", k, l->attenuation);
    set_array_float(p, "u_light_radius", k, l->radius);
    set_array_float(p, "u_light_beam", k, l->beam_width);
    set_array_float(p, "u_light_cutoff", k, l->cut_off_angle);
    float m[16];
    affine_to_float(&l->to_local, m);
    uniform_array_name(name, sizeof name, "u_light_to_local", k);
    glUniformMatrix4fv(loc(p, name), 1, GL_FALSE, m);
}

static bool is_directional(const LightItem *li) { return li->node->type->standard == STANDARD_DirectionalLight; }

/* Whether two shapes of a frame have the same DirectionalLights in scope
 * (4.6.6), so the same lights. */
static bool same_scope(const Frame *f, const DrawItem *a, const DrawItem *b)
{
    return a->scope_count == b->scope_count &&
           (a->scope_count == 0 || memcmp(f->scope_ids + a->scope_first, f->scope_ids + b->scope_first,
                                          a->scope_count * sizeof *f->scope_ids) == 0);
}

/* The lights of a shape: the headlight, the DirectionalLights in its
 * scope, every Point and SpotLight (their radius is tested per pixel);
 * sorted by kind, in that order within a kind (shaders.c). */
static const LightList *lights_of(Renderer *r, const Frame *f, const DrawItem *d)
{
    for (int k = 0; k < LIGHT_LISTS; k++) {
        const LightList *l = &r->light_lists[k];
        if (l->serial && l->frame == r->frame && same_scope(f, l->shape, d))
            return l;
    }
    LightList *l = &r->light_lists[r->next_list++ % LIGHT_LISTS];
    Light found[SHADER_MAX_LIGHTS];
    int n = 0;
    if (renderer_headlight_on(f))
        headlight_params(f, &found[n++]);
    for (size_t j = 0; j < d->scope_count && n < SHADER_MAX_LIGHTS; j++) {
        light_params(&f->lights[f->scope_ids[d->scope_first + j]], &found[n]);
        n += found[n].on;
    }
    for (size_t j = 0; j < f->nlights && n < SHADER_MAX_LIGHTS; j++) {
        if (is_directional(&f->lights[j]))
            continue;
        light_params(&f->lights[j], &found[n]);
        n += found[n].on;
    }
    int k = 0;
    for (int kind = LIGHT_DIRECTIONAL; kind <= LIGHT_SPOT; kind++) {
        l->count[kind] = 0;
        for (int j = 0; j < n; j++)
            if (found[j].kind == (LightKind)kind) {
                l->lights[k++] = found[j];
                l->count[kind]++;
            }
    }
    l->serial = ++r->light_serial; /* 64 bits: never wraps */
    l->frame = r->frame;
    l->shape = d;
    return l;
}

/* A program's light uniforms, unless it holds that list already. */
static void upload_lights(Program *p, const LightList *l)
{
    if (p->light_serial == l->serial)
        return;
    for (int k = 0; k < l->count[0] + l->count[1] + l->count[2]; k++)
        upload_light(p, k, &l->lights[k]);
    p->light_serial = l->serial;
}

/* 6.49 TextureTransform: Tc' = -C S R C T Tc, as a 3x3 matrix. */
static void texture_matrix(const Node *tt, float out[9])
{
    double m[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    if (tt) {
        const float *c = node_known(tt, WF_center)->u.v, *s = node_known(tt, WF_scale)->u.v;
        const float *t = node_known(tt, WF_translation)->u.v;
        double a = node_known(tt, WF_rotation)->u.f, ca = cos(a), sa = sin(a);
        /* applied to Tc in order: T, C, R, S, -C */
        double tx = t[0] + c[0], ty = t[1] + c[1];
        double r00 = ca * s[0], r01 = -sa * s[0], r10 = sa * s[1], r11 = ca * s[1];
        m[0] = r00, m[3] = r01, m[6] = r00 * tx + r01 * ty - c[0];
        m[1] = r10, m[4] = r11, m[7] = r10 * tx + r11 * ty - c[1];
    }
    for (int k = 0; k < 9; k++)
        out[k] = (float)m[k];
}

static void set_fog(Program *p, const Fog *fog)
{
    float c[3] = { (float)fog->color[0], (float)fog->color[1], (float)fog->color[2] }, m[16];
    set_vec3(p, "u_fog_color", c);
    glUniform1f(loc(p, "u_fog_range"), (float)fog->visibility_range);
    affine_to_float(&fog->to_local, m);
    glUniformMatrix4fv(loc(p, "u_fog_to_local"), 1, GL_FALSE, m);
}

/* The program of a shape variant or of the light pass for shapes with
 * these lights (lights[kind]: how many), in use, with this frame's
 * uniforms set. */
static Program *use_program(Renderer *r, unsigned key, bool light_pass, const int lights[3], const Frame *f,
                            const float vp[16], char *err, size_t errn)
{
    Program *p = NULL;
    for (size_t k = 0; k < r->nprograms && !p; k++) {
        Program *c = r->programs[k];
        if (c->key == key && c->light_pass == light_pass && memcmp(c->lights, lights, sizeof c->lights) == 0)
            p = c;
    }
    if (!p) {
        p = calloc(1, sizeof *p);
        if (!p) {
            snprintf(err, errn, "out of memory");
            return NULL;
        }
        char defines[512];
        shader_variant_defines(key, lights, defines, sizeof defines);
        p->id = light_pass ? link_program(defines, full_screen_vertex_shader, deferred_fragment_shader, true, err, errn)
                           : link_program(defines, shape_vertex_shader, shape_fragment_shader, true, err, errn);
        if (!p->id) {
            free(p);
            return NULL;
        }
        r->stats.programs_linked++;
        p->key = key;
        p->light_pass = light_pass;
        memcpy(p->lights, lights, sizeof p->lights);
        name_map_init(&p->locations);
        if (r->nprograms >= r->programs_kept) {
            size_t oldest = 0;
            for (size_t k = 1; k < r->nprograms; k++)
                if (r->programs[k]->used < r->programs[oldest]->used)
                    oldest = k;
            drop_program(r->programs[oldest]);
            r->programs[oldest] = r->programs[--r->nprograms];
        }
        r->programs[r->nprograms++] = p;
    }
    glUseProgram(p->id);
    p->used = ++r->uses;
    if (p->frame != r->frame) {
        p->frame = r->frame;
        glUniformMatrix4fv(loc(p, "u_view_projection"), 1, GL_FALSE, vp);
        float eye[3] = { (float)f->eye[0], (float)f->eye[1], (float)f->eye[2] };
        set_vec3(p, "u_eye", eye);
        if (key >> SHADER_FOG_SHIFT)
            set_fog(p, &r->fog);
    }
    return p;
}

/* Batches and textures are held by index: their arrays may move while a
 * frame's draw calls are made. */
#define NO_INDEX SIZE_MAX

typedef struct {
    const DrawItem *item;
    GpuMesh *mesh;
    double depth;      /* view-space distance of the bbox centre */
    size_t order;      /* scene order, the tie-break */
    bool transparent;
    size_t texture;    /* in r->textures, or NO_INDEX */
} Draw;

/* Opaque shapes in scene order, then transparent ones farthest first; a
 * total order, so the result does not depend on qsort's stability. */
static int back_to_front(const void *a, const void *b)
{
    const Draw *x = a, *y = b;
    if (x->transparent != y->transparent)
        return x->transparent ? 1 : -1;
    if (x->transparent && x->depth != y->depth)
        return x->depth < y->depth ? 1 : -1;
    return (x->order > y->order) - (x->order < y->order);
}

/* Whether a shape blends, and its texture. Tables 4.5 and 4.6: the alpha
 * is a 2- or 4-component texture's, else 1 - the Material's transparency
 * (1 without a Material). A shape blends when some alpha is below 1 once
 * stored in 8 bits: a transparency under 0.5 / 255 is opaque, and so is a
 * texture whose alpha is 255 everywhere. Lines and points are not
 * textured (6.24, 6.36). */
static bool blends(Renderer *r, const DrawItem *d, const GpuMesh *m, const char *base, size_t *texture)
{
    *texture = NO_INDEX;
    if (!d->appearance)
        return false;
    const Node *mat = typed_node(d->appearance, WF_material, STANDARD_Material);
    const Node *tex = field_node(d->appearance, WF_texture);
    const GpuTexture *gt = tex ? texture_for(r, tex, base) : NULL;
    if (gt)
        *texture = (size_t)(gt - r->textures);
    if (gt && m->primitive == MESH_TRIANGLES && (gt->components == 2 || gt->components == 4))
        return gt->translucent;
    return mat && node_known(mat, WF_transparency)->u.f * 255.0f >= 0.5f;
}

/* The variant a shape is drawn with (shaders.h), and its texture. */
static unsigned shape_key(const Renderer *r, const DrawItem *d, const GpuMesh *m, size_t *texture)
{
    bool lines = m->primitive != MESH_TRIANGLES;
    const Node *material = d->appearance ? typed_node(d->appearance, WF_material, STANDARD_Material) : NULL;
    if (lines)
        *texture = NO_INDEX; /* 6.24, 6.36: lines and points are not textured */
    unsigned key = (unsigned)r->fog.kind << SHADER_FOG_SHIFT;
    if (material && !lines)
        key |= SHADER_LIT;
    if (m->has_colors)
        key |= SHADER_VERTEX_COLOR;
    if (*texture != NO_INDEX)
        key |= SHADER_TEXTURED;
    return key;
}

/* Material and texture uniforms (Tables 4.5, 4.6). */
static void set_appearance(Program *p, const DrawItem *d, const GpuMesh *m, const GpuTexture *gt)
{
    const Node *material = d->appearance ? typed_node(d->appearance, WF_material, STANDARD_Material) : NULL;
    const Node *tt = d->appearance ? typed_node(d->appearance, WF_textureTransform, STANDARD_TextureTransform) : NULL;
    bool lines = m->primitive != MESH_TRIANGLES;
    static const float white[3] = { 1, 1, 1 };
    if (material) {
        /* 6.24, 6.36: lines and points are unlit; without colours they take
         * the emissiveColor */
        set_vec3(p, "u_diffuse", node_known(material, lines ? WF_emissiveColor : WF_diffuseColor)->u.v);
        set_vec3(p, "u_specular", node_known(material, WF_specularColor)->u.v);
        set_vec3(p, "u_emissive", node_known(material, WF_emissiveColor)->u.v);
        glUniform1f(loc(p, "u_ambient_intensity"), node_known(material, WF_ambientIntensity)->u.f);
        glUniform1f(loc(p, "u_shininess"), node_known(material, WF_shininess)->u.f);
        glUniform1f(loc(p, "u_transparency"), node_known(material, WF_transparency)->u.f);
    } else {
        set_vec3(p, "u_diffuse", white); /* Table 4.5: unlit white */
        glUniform1f(loc(p, "u_transparency"), 0.0f);
    }
    if (gt) {
        glUniform1i(loc(p, "u_tex_components"), gt->components);
        float tm[9];
        texture_matrix(tt, tm);
        glUniformMatrix3fv(loc(p, "u_texture_matrix3"), 1, GL_FALSE, tm);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, gt->id);
        glUniform1i(loc(p, "u_texture"), 0);
    }
}

static void draw_background(Renderer *r, const Frame *f, const Mat4 *projection)
{
    const Node *bg = f->background;
    if (!bg)
        return;
    Program *p = &r->background;
    glUseProgram(p->id);
    const Value *sky = &bg->values[F_Background_skyColor], *ground = &bg->values[F_Background_groundColor];
    const Value *sa = &bg->values[F_Background_skyAngle], *ga = &bg->values[F_Background_groundAngle];
    int ns = (int)(sky->u.mf.count < 16 ? sky->u.mf.count : 16);
    int ng = (int)(ground->u.mf.count < 16 ? ground->u.mf.count : 16);
    glUniform1i(loc(p, "u_sky_count"), ns);
    glUniform1i(loc(p, "u_ground_count"), ng);
    if (ns)
        glUniform3fv(loc(p, "u_sky"), ns, sky->u.mf.data);
    if (ng)
        glUniform3fv(loc(p, "u_ground"), ng, ground->u.mf.data);
    int nsa = (int)(sa->u.mf.count < 16 ? sa->u.mf.count : 16);
    int nga = (int)(ga->u.mf.count < 16 ? ga->u.mf.count : 16);
    if (nsa)
        glUniform1fv(loc(p, "u_sky_angle"), nsa, sa->u.mf.data);
    if (nga)
        glUniform1fv(loc(p, "u_ground_angle"), nga, ga->u.mf.data);
    /* directions: clip -> eye -> world (rotation only) -> background */
    Mat4 rot = f->view, bgrot = f->background_model, vp, inv;
    rot.m[12] = rot.m[13] = rot.m[14] = 0.0;
    bgrot.m[12] = bgrot.m[13] = bgrot.m[14] = 0.0;
    mat4_mul(projection, &rot, &vp);
    mat4_mul(&vp, &bgrot, &vp);
    if (!mat4_invert(&vp, &inv))
        return;
    float m[16];
    mat4_to_float(&inv, m);
    glUniformMatrix4fv(loc(p, "u_inverse_rotation"), 1, GL_FALSE, m);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE); /* a mirrored shape of the last frame left GL_CW */
    glBindVertexArray(r->empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnable(GL_DEPTH_TEST);
}

/* The far plane when visibilityLimit is 0: beyond every drawn box. */
static double far_plane(const Frame *f, const Draw *draws, size_t n, double near)
{
    double far = near * 2.0;
    for (size_t k = 0; k < n; k++) {
        const GpuMesh *m = draws[k].mesh;
        for (int c = 0; c < 8; c++) {
            double p[3] = { c & 1 ? m->bbox_max[0] : m->bbox_min[0], c & 2 ? m->bbox_max[1] : m->bbox_min[1],
                            c & 4 ? m->bbox_max[2] : m->bbox_min[2] }, w[3], e[3];
            mat4_point(&draws[k].item->model, p, w);
            mat4_point(&f->view, w, e);
            double d = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
            if (d * 1.01 + near > far)
                far = d * 1.01 + near;
        }
    }
    return far;
}

/* A draw that may join a batch: lit triangles without texture or
 * per-vertex colours, small enough to keep a CPU copy. */
static bool batchable(const Draw *d)
{
    const GpuMesh *m = d->mesh;
    const Node *app = d->item->appearance;
    if (!m->cpu_positions || m->cpu_vertices > BATCH_MAX_MESH_VERTICES || m->has_colors ||
        m->primitive != MESH_TRIANGLES || !app ||
        !typed_node(app, WF_material, STANDARD_Material))
        return false;
    return !node_known(app, WF_texture)->u.node;
}

/* Draws that can share one batch: the same culling, winding, lights and
 * pass (opaque or transparent). */
static bool same_batch(const Frame *f, const Draw *a, const Draw *b)
{
    return a->transparent == b->transparent && a->mesh->solid == b->mesh->solid &&
           (mat4_det3(&a->item->model) < 0.0) == (mat4_det3(&b->item->model) < 0.0) &&
           same_scope(f, a->item, b->item);
}

static void batch_part(const Draw *d, BatchPart *b)
{
    const GpuMesh *m = d->mesh;
    memset(b, 0, sizeof *b);
    b->positions = m->cpu_positions;
    b->normals = m->cpu_normals;
    b->indices = m->cpu_indices;
    b->vertex_count = m->cpu_vertices;
    b->index_count = (uint32_t)m->index_count;
    b->mesh_signature = m->signature;
    b->model = d->item->model;
    const Node *mat = typed_node(d->item->appearance, WF_material, STANDARD_Material);
    memcpy(b->diffuse, node_known(mat, WF_diffuseColor)->u.v, sizeof b->diffuse);
    memcpy(b->specular, node_known(mat, WF_specularColor)->u.v, sizeof b->specular);
    memcpy(b->emissive, node_known(mat, WF_emissiveColor)->u.v, sizeof b->emissive);
    b->ambient_intensity = node_known(mat, WF_ambientIntensity)->u.f;
    b->shininess = node_known(mat, WF_shininess)->u.f;
    b->transparency = node_known(mat, WF_transparency)->u.f;
}

/* The GPU buffers of a batch, made again only when a part changed. */
static GpuBatch *batch_for(Renderer *r, const Draw *draws, size_t n)
{
    BatchPart *parts = malloc(n * sizeof *parts);
    if (!parts)
        return NULL;
    for (size_t k = 0; k < n; k++)
        batch_part(&draws[k], &parts[k]);
    uint64_t sig = batch_signature(parts, n);
    for (size_t k = 0; k < r->nbatches; k++)
        if (r->batches[k].signature == sig && !r->batches[k].used) {
            free(parts);
            r->batches[k].used = true;
            return &r->batches[k];
        }
    BatchData data;
    bool ok = batch_merge(parts, n, &data);
    free(parts);
    if (!ok)
        return NULL;
    if (!GROW(r->batches, r->batches_cap, r->nbatches + 1, 8)) {
        batch_data_free(&data);
        return NULL;
    }
    GpuBatch *b = &r->batches[r->nbatches++];
    memset(b, 0, sizeof *b);
    b->signature = sig;
    b->used = true;
    b->index_count = (GLsizei)data.index_count;
    glGenVertexArrays(1, &b->vao);
    glBindVertexArray(b->vao);
    glGenBuffers(2, b->buffers);
    glBindBuffer(GL_ARRAY_BUFFER, b->buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)((size_t)data.vertex_count * BATCH_FLOATS * sizeof(float)),
                 data.vertices, GL_STATIC_DRAW);
    static const struct { GLuint attr; int width, offset; } layout[] = {
        { 0, 3, 0 }, { 1, 3, 3 }, { 4, 3, 6 }, { 5, 3, 9 }, { 6, 3, 12 }, { 7, 3, 15 },
    };
    for (size_t k = 0; k < sizeof layout / sizeof layout[0]; k++) {
        glVertexAttribPointer(layout[k].attr, layout[k].width, GL_FLOAT, GL_FALSE, BATCH_FLOATS * sizeof(float),
                              (const void *)(uintptr_t)(layout[k].offset * sizeof(float)));
        glEnableVertexAttribArray(layout[k].attr);
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b->buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(data.index_count * sizeof(uint32_t)), data.indices,
                 GL_STATIC_DRAW);
    glBindVertexArray(0);
    /* the positions and indices stay for culling (none: it draws all) */
    b->positions = malloc((data.vertex_count ? data.vertex_count : 1) * 3 * sizeof(float));
    if (b->positions) {
        for (uint32_t v = 0; v < data.vertex_count; v++)
            memcpy(b->positions + 3 * (size_t)v, data.vertices + (size_t)v * BATCH_FLOATS, 3 * sizeof(float));
        b->indices = data.indices;
        b->vertex_count = data.vertex_count;
        data.indices = NULL;
    }
    batch_data_free(&data);
    return b;
}

/* One draw call: a shape, or a batch of draws[first .. first + count). */typedef struct {
    size_t first, count;
    size_t batch, texture; /* in r->batches, r->textures, or NO_INDEX */
    unsigned key;          /* its forward variant (shaders.h) */
    bool transparent;
    int light_set;     /* 1 ..: drawn into the G-buffer; 0: forward */
} Drawable;

/* Gives each opaque lit draw the number of its set of lights (the same
 * DirectionalLights in scope, 4.6.6): sets[k - 1] is a shape of set k.
 * Past GBUFFER_MAX_SETS sets, shapes are drawn forward. */
static int assign_light_sets(const Frame *f, const Draw *draws, Drawable *drs, size_t nd,
                             const DrawItem *sets[GBUFFER_MAX_SETS])
{
    int nsets = 0, last = 0;
    for (size_t k = 0; k < nd; k++) {
        Drawable *dr = &drs[k];
        if (!(dr->key & SHADER_LIT) || dr->transparent)
            continue;
        const DrawItem *d = draws[dr->first].item;
        int set = 0;
        for (int j = 0; j < nsets && !set; j++) {
            int c = (last + j) % nsets; /* neighbours mostly share theirs */
            if (same_scope(f, sets[c], d))
                set = c + 1;
        }
        if (!set && nsets < GBUFFER_MAX_SETS) {
            sets[nsets++] = d;
            set = nsets;
        }
        dr->light_set = set;
        last = set ? set - 1 : last;
    }
    return nsets;
}

/* The index buffer a triangle mesh or batch is drawn with, and its count:
 * the culled one when culling applies (cull.h), made again when the view
 * changed; the whole one otherwise or when memory runs out. */
static void pick_indices(Renderer *r, Culled *c, const CullView *view, const float *positions,
                         uint32_t vertex_count, const uint32_t *indices, GLsizei count, GLuint *ebo, GLsizei *n)
{
    *n = count;
    bool cull = positions && indices &&
                (r->culling == RENDER_CULLING_ALL ||
                 (r->culling == RENDER_CULLING_AUTO && count / 3 >= RENDER_CULLING_MIN_TRIANGLES));
    if (!cull)
        return;
    uint64_t sig = cull_view_signature(view);
    int k = 0;
    while (k < CULLED_VIEWS && !(c->views[k].valid && c->views[k].signature == sig))
        k++;
    if (k == CULLED_VIEWS) {
        k = (int)(c->next++ % CULLED_VIEWS);
        c->views[k].valid = false;
        uint32_t *kept = malloc((count ? (size_t)count : 1) * sizeof *kept);
        size_t nk = kept ? cull_triangles(view, positions, vertex_count, indices, (size_t)count, kept) : SIZE_MAX;
        if (nk != SIZE_MAX) {
            if (!c->views[k].ebo)
                glGenBuffers(1, &c->views[k].ebo);
            /* not through GL_ELEMENT_ARRAY_BUFFER: that is the VAO's */
            glBindBuffer(GL_COPY_WRITE_BUFFER, c->views[k].ebo);
            glBufferData(GL_COPY_WRITE_BUFFER, (GLsizeiptr)(nk ? nk : 1) * (GLsizeiptr)sizeof *kept, kept,
                         GL_STREAM_DRAW);
            glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
            c->views[k].count = (GLsizei)nk;
            c->views[k].signature = sig;
            c->views[k].valid = true;
        }
        free(kept);
    }
    if (c->views[k].valid) {
        *ebo = c->views[k].ebo;
        *n = c->views[k].count;
        r->stats.triangles_culled += (size_t)(count - *n) / 3;
    }
}

/* How a shape is drawn (peel.h): as usual (opaque, sorted, or a layer's
 * colour pass); the depth pass of the first layer or of a later one (only
 * what lies behind the layer before); behind the last layer. */
typedef enum { PEEL_NONE, PEEL_DEPTH_FIRST, PEEL_DEPTH_NEXT, PEEL_BEHIND } PeelPass;

/* Draws one Drawable, forward or into the G-buffer, with the blending and
 * depth writes the caller set. */
static bool draw_drawable(Renderer *r, const Frame *f, const Draw *draws, const Drawable *dr, const float vp[16],
                          const Mat4 *view_projection, int width, int height, PeelPass peel, char *err,
                          size_t errn)
{
    const DrawItem *d = draws[dr->first].item;
    GpuMesh *m = draws[dr->first].mesh;
    GpuBatch *batch = dr->batch != NO_INDEX ? &r->batches[dr->batch] : NULL;
    /* the G-buffer holds colours before fog: the light pass fogs */
    unsigned key = dr->light_set ? (dr->key & ((1u << SHADER_FOG_SHIFT) - 1)) | SHADER_GBUFFER : dr->key;
    if (peel == PEEL_DEPTH_FIRST || peel == PEEL_DEPTH_NEXT)
        key = (key & (SHADER_BATCHED | SHADER_TEXTURED)) | SHADER_PEEL_DEPTH; /* alpha, no colour */
    else if (peel == PEEL_BEHIND)
        key |= SHADER_PEEL;
    static const int no_lights[3] = { 0, 0, 0 };
    const LightList *lights = (key & SHADER_LIT) && !(key & SHADER_GBUFFER) ? lights_of(r, f, d) : NULL;
    Program *p = use_program(r, key, false, lights ? lights->count : no_lights, f, vp, err, errn);
    if (!p)
        return false;
    if (!batch)
        set_appearance(p, d, m, dr->texture != NO_INDEX ? &r->textures[dr->texture] : NULL);
    if (peel != PEEL_NONE) {
        glUniform1i(loc(p, "u_peel_test"), peel == PEEL_DEPTH_NEXT);
        glUniform1i(loc(p, "u_peel_z"), PEEL_Z_UNIT);
        glUniform1i(loc(p, "u_opaque_z"), PEEL_OPAQUE_UNIT);
    }
    if (!batch) {
        float m16[16];
        mat4_to_float(&d->model, m16);
        glUniformMatrix4fv(loc(p, "u_model"), 1, GL_FALSE, m16);
        Mat4 nm;
        mat4_normal_matrix(&d->model, &nm);
        float n9[9] = { (float)nm.m[0], (float)nm.m[1], (float)nm.m[2], (float)nm.m[4], (float)nm.m[5],
                        (float)nm.m[6], (float)nm.m[8], (float)nm.m[9], (float)nm.m[10] };
        glUniformMatrix3fv(loc(p, "u_normal_matrix"), 1, GL_FALSE, n9);
    }
    if (lights)
        upload_lights(p, lights);
    /* 4.6.3.4: solid shapes cull back faces; others are lit on both
     * sides. A mirroring transform turns the winding around. */
    bool mirrored = mat4_det3(&d->model) < 0.0;
    glFrontFace(mirrored ? GL_CW : GL_CCW);
    if (m->solid && m->primitive == MESH_TRIANGLES) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    } else {
        glDisable(GL_CULL_FACE);
    }
    glUniform1i(loc(p, "u_two_sided"), !m->solid);
    CullView view = { d->model, *view_projection, width, height, m->solid && m->primitive == MESH_TRIANGLES, mirrored };
    if (batch) {
        GpuBatch *b = batch;
        mat4_identity(&view.model); /* world-space vertices */
        GLuint ebo = b->buffers[1];
        GLsizei count;
        pick_indices(r, &b->culled, &view, b->positions, b->vertex_count, b->indices, b->index_count, &ebo, &count);
        glBindVertexArray(b->vao);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
        if (count)
            glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, NULL);
        r->stats.triangles_drawn += (size_t)count / 3;
        return true;
    }
    GLuint ebo = m->buffers[4];
    GLsizei count = m->index_count;
    if (m->primitive == MESH_TRIANGLES) {
        pick_indices(r, &m->culled, &view, m->cpu_positions, m->cpu_vertices, m->cpu_indices,
                     m->index_count, &ebo, &count);
    }
    glBindVertexArray(m->vao);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    if (!m->has_normals)
        glVertexAttrib3f(1, 0, 0, 1);
    GLenum prim = m->primitive == MESH_TRIANGLES ? GL_TRIANGLES : m->primitive == MESH_LINES ? GL_LINES : GL_POINTS;
    if (count)
        glDrawElements(prim, count, GL_UNSIGNED_INT, NULL);
    if (prim == GL_TRIANGLES)
        r->stats.triangles_drawn += (size_t)count / 3;
    return true;
}

/* The deferred light pass: per set of lights, the pixels of that set
 * (stencil) lit from the G-buffer, into the colour buffer bound. */
static bool light_pass(Renderer *r, const Frame *f, const DrawItem *const *sets, int nsets, const float vp[16],
                       char *err, size_t errn)
{
    static const char *const samplers[GBUFFER_TARGETS] = { "u_g_position", "u_g_normal", "u_g_diffuse",
                                                            "u_g_specular", "u_g_emissive" };
    for (int k = 0; k < GBUFFER_TARGETS; k++) {
        glActiveTexture(GL_TEXTURE1 + (GLenum)k);
        glBindTexture(GL_TEXTURE_2D, r->framebuffers.targets[k]);
    }
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glBindVertexArray(r->empty_vao);
    bool ok = true;
    for (int k = 0; k < nsets && ok; k++) {
        const LightList *lights = lights_of(r, f, sets[k]);
        Program *p = use_program(r, (unsigned)r->fog.kind << SHADER_FOG_SHIFT, true, lights->count, f, vp, err, errn);
        ok = p != NULL;
        if (ok) {
            for (int t = 0; t < GBUFFER_TARGETS; t++)
                glUniform1i(loc(p, samplers[t]), 1 + t);
            upload_lights(p, lights);
            glStencilFunc(GL_EQUAL, k + 1, 0xFF);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
    }
    for (int k = 0; k < GBUFFER_TARGETS; k++) {
        glActiveTexture(GL_TEXTURE1 + (GLenum)k);
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    glActiveTexture(GL_TEXTURE0);
    return ok;
}

/* The two full-screen programs of depth peeling, linked when first
 * needed. */
static bool peel_programs(Renderer *r)
{
    Peel *p = &r->peel;
    if (p->programs_failed)
        return false; /* not tried every frame */
    char err[512]; /* the frame goes on without peeling */
    if (!p->composite && (p->composite = link_program("", full_screen_vertex_shader, peel_composite_fragment_shader,
                                                      false, err, sizeof err)))
        r->stats.programs_linked++;
    if (p->composite && !p->resolve &&
        (p->resolve = link_program("", full_screen_vertex_shader, peel_resolve_fragment_shader, false, err,
                                   sizeof err)))
        r->stats.programs_linked++;
    p->programs_failed = !p->composite || !p->resolve;
    return !p->programs_failed;
}

/* The transparent drawables, after the opaque ones: peeled (peel.h) in
 * the renderer's own colour framebuffer when the peeling buffers can be
 * had; behind the last layer, or without the buffers, blended farthest
 * box centre first. */
static bool draw_transparent(Renderer *r, const Frame *f, const Draw *draws, const Drawable *drs, size_t n,
                             const float vp16[16], const Mat4 *vp, int width, int height, bool own, char *err,
                             size_t errn)
{
    Peel *pl = &r->peel;
    GLuint colour_fbo = own ? r->framebuffers.colour_fbo : 0;
    bool peel = own && r->peel_layers > 0 && peel_programs(r) && peel_size(pl, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, colour_fbo); /* peel_size may have bound another */
    bool ok = true;
    int layer = 0;
    if (peel) {
        peel_begin(pl, colour_fbo);
        for (; layer < r->peel_layers && ok; layer++) {
            peel_layer_depth(pl, layer);
            PeelPass pass = layer ? PEEL_DEPTH_NEXT : PEEL_DEPTH_FIRST;
            for (size_t k = 0; k < n && ok; k++)
                ok = draw_drawable(r, f, draws, &drs[k], vp16, vp, width, height, pass, err, errn);
            if (!peel_layer_colour(pl, layer))
                break;
            for (size_t k = 0; k < n && ok; k++)
                ok = draw_drawable(r, f, draws, &drs[k], vp16, vp, width, height, PEEL_NONE, err, errn);
            peel_layer_end(pl, layer);
        }
        r->stats.peel_layers = layer;
        if (layer == r->peel_layers)
            peel_behind(pl, r->framebuffers.colour);
        else
            glBindFramebuffer(GL_FRAMEBUFFER, colour_fbo);
    }
    if (ok && (!peel || layer == r->peel_layers)) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glEnable(GL_DEPTH_TEST);
        if (!peel)
            glDepthFunc(GL_LEQUAL);
        glDepthMask(GL_FALSE);
        for (size_t k = 0; k < n && ok; k++)
            ok = draw_drawable(r, f, draws, &drs[k], vp16, vp, width, height, peel ? PEEL_BEHIND : PEEL_NONE, err,
                               errn);
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
    }
    if (peel)
        peel_resolve(pl, colour_fbo);
    return ok;
}

void renderer_set_peel_layers(Renderer *r, int n) { r->peel_layers = n < 0 ? 0 : n; }
void renderer_set_lighting(Renderer *r, RenderLighting how) { r->lighting = how; }
void renderer_set_culling(Renderer *r, RenderCulling how) { r->culling = how; }
void renderer_report_to(Renderer *r, DiagList *warnings) { r->warnings = warnings; }

void renderer_keep_programs(Renderer *r, size_t n)
{
    r->programs_kept = n < 1 ? 1 : n > RENDER_PROGRAMS_MAX ? RENDER_PROGRAMS_MAX : n;
    while (r->nprograms > r->programs_kept)
        drop_program(r->programs[--r->nprograms]);
}
RenderStats renderer_stats(const Renderer *r) { return r->stats; }

bool renderer_draw(Renderer *r, const Frame *f, int width, int height, char *err, size_t errn)
{
    for (size_t k = 0; k < r->nmeshes; k++)
        r->meshes[k].used = false;
    Draw *draws = calloc(f->count ? f->count : 1, sizeof *draws);
    if (!draws) {
        snprintf(err, errn, "out of memory");
        return false;
    }
    /* the cache may grow (and move) while meshes are made: keep indices
     * until every mesh is there */
    size_t n = 0;
    size_t *slots = malloc((f->count ? f->count : 1) * sizeof *slots);
    if (!slots) {
        free(draws);
        snprintf(err, errn, "out of memory");
        return false;
    }
    for (size_t k = 0; k < f->count; k++) {
        GpuMesh *m = mesh_for(r, f->items[k].geometry);
        if (m && m->index_count > 0) {
            slots[n] = (size_t)(m - r->meshes);
            draws[n++] = (Draw){ &f->items[k], NULL, 0.0, 0, false, NO_INDEX };
        }
    }
    for (size_t k = 0; k < n; k++)
        draws[k].mesh = &r->meshes[slots[k]];
    free(slots);
    /* 6.29: near at avatarSize[0] / 2, far at visibilityLimit or past all */
    double near = 0.125, limit = 0.0;
    if (f->navigation) {
        const Value *av = &f->navigation->values[F_NavigationInfo_avatarSize];
        if (av->u.mf.count > 0 && ((float *)av->u.mf.data)[0] > 0.0f)
            near = ((float *)av->u.mf.data)[0] / 2.0;
        limit = f->navigation->values[F_NavigationInfo_visibilityLimit].u.f;
    }
    double far = limit > near ? limit : far_plane(f, draws, n, near);
    Mat4 projection, vp;
    mat4_perspective(&projection, renderer_vertical_fov(f, width, height), (double)width / height, near, far);
    mat4_mul(&projection, &f->view, &vp);
    float vp16[16];
    mat4_to_float(&vp, vp16);
    r->frame++;
    fog_params(f, &r->fog);
    if (!(r->fog.visibility_range > 0.0))
        r->fog.kind = FOG_NONE; /* Table 4.8: no fog */
    for (size_t k = 0; k < n; k++) {
        draws[k].transparent = blends(r, draws[k].item, draws[k].mesh, f->base_url, &draws[k].texture);
        draws[k].order = k;
        const GpuMesh *m = draws[k].mesh;
        double c[3] = { (m->bbox_min[0] + m->bbox_max[0]) / 2, (m->bbox_min[1] + m->bbox_max[1]) / 2,
                        (m->bbox_min[2] + m->bbox_max[2]) / 2 }, w[3], e[3];
        mat4_point(&draws[k].item->model, c, w);
        mat4_point(&f->view, w, e);
        draws[k].depth = -e[2];
    }
    qsort(draws, n, sizeof *draws, back_to_front);
    for (size_t k = 0; k < r->nbatches; k++)
        r->batches[k].used = false;
    Drawable *drs = malloc((n ? n : 1) * sizeof *drs);
    if (!drs) {
        free(draws);
        snprintf(err, errn, "out of memory");
        return false;
    }
    size_t nd = 0, deferrable = 0;
    for (size_t k = 0; k < n; k++) {
        GpuMesh *m = draws[k].mesh;
        /* a run of at least two batchable draws becomes one draw */
        size_t run = 1, vertices = m->cpu_vertices;
        if (batchable(&draws[k]))
            while (k + run < n && batchable(&draws[k + run]) && same_batch(f, &draws[k], &draws[k + run]) &&
                   vertices + draws[k + run].mesh->cpu_vertices <= BATCH_MAX_VERTICES)
                vertices += draws[k + run++].mesh->cpu_vertices;
        Drawable *dr = &drs[nd++];
        memset(dr, 0, sizeof *dr);
        dr->first = k;
        GpuBatch *batch = run >= 2 ? batch_for(r, draws + k, run) : NULL;
        dr->batch = batch ? (size_t)(batch - r->batches) : NO_INDEX;
        dr->count = batch ? run : 1;
        dr->texture = draws[k].texture;
        dr->key = batch ? SHADER_LIT | SHADER_BATCHED | (unsigned)r->fog.kind << SHADER_FOG_SHIFT
                        : shape_key(r, draws[k].item, m, &dr->texture);
        dr->transparent = draws[k].transparent;
        if ((dr->key & SHADER_LIT) && !dr->transparent)
            deferrable += batch ? (size_t)batch->index_count / 3 : (size_t)m->index_count / 3;
        k += dr->count - 1;
    }
    bool deferred = r->lighting == RENDER_LIGHTING_DEFERRED ? deferrable > 0
                  : r->lighting == RENDER_LIGHTING_AUTO && deferrable > DEFERRED_TRIANGLES_PER_PIXEL * (double)width * height;
    /* without memory for our buffers, straight into the context's, and
     * without memory for the G-buffer, all forward */
    Framebuffers *fb = &r->framebuffers;
    bool own = framebuffers_size(fb, width, height);
    const DrawItem *sets[GBUFFER_MAX_SETS];
    int nsets = deferred && own && framebuffers_gbuffer(fb) ? assign_light_sets(f, draws, drs, nd, sets) : 0;
    memset(&r->stats, 0, sizeof r->stats);
    r->stats.light_sets = nsets;
    glBindFramebuffer(GL_FRAMEBUFFER, own ? fb->colour_fbo : 0);
    glViewport(0, 0, width, height);
    glClearColor(0, 0, 0, 1);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    draw_background(r, f, &projection);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    bool ok = true;
    size_t k = 0;
    if (nsets) {
        /* the opaque shapes in scene order, as forward: the deferred ones
         * into the G-buffer, the others into the colour; each pixel's
         * stencil names its set of lights, 0 for none */
        glBindFramebuffer(GL_FRAMEBUFFER, fb->gbuffer_fbo);
        glEnable(GL_STENCIL_TEST);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        for (; k < nd && ok && !drs[k].transparent; k++) {
            for (GLuint b = 0; b <= GBUFFER_TARGETS; b++) {
                GLboolean on = (b > 0) == (drs[k].light_set > 0);
                glColorMaski(b, on, on, on, on);
            }
            glStencilFunc(GL_ALWAYS, drs[k].light_set, 0xFF);
            ok = draw_drawable(r, f, draws, &drs[k], vp16, &vp, width, height, PEEL_NONE, err, errn);
        }
        for (GLuint b = 0; b <= GBUFFER_TARGETS; b++)
            glColorMaski(b, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glBindFramebuffer(GL_FRAMEBUFFER, fb->colour_fbo);
        ok = ok && light_pass(r, f, sets, nsets, vp16, err, errn);
        glDisable(GL_STENCIL_TEST);
        glEnable(GL_DEPTH_TEST);
    }
    for (; k < nd && ok && !drs[k].transparent; k++)
        ok = draw_drawable(r, f, draws, &drs[k], vp16, &vp, width, height, PEEL_NONE, err, errn);
    if (ok && k < nd)
        ok = draw_transparent(r, f, draws, drs + k, nd - k, vp16, &vp, width, height, own, err, errn);
    if (own) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fb->colour_fbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    free(drs);
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    free(draws);
    for (size_t k = 0; k < r->nbatches;) {
        if (!r->batches[k].used) {
            drop_batch(&r->batches[k]);
            r->batches[k] = r->batches[--r->nbatches];
        } else {
            k++;
        }
    }
    /* meshes of geometry no longer drawn are dropped */
    bool moved = false;
    for (size_t k = 0; k < r->nmeshes;) {
        if (!r->meshes[k].used) {
            drop_mesh(&r->meshes[k]);
            r->meshes[k] = r->meshes[--r->nmeshes];
            moved = true;
        } else {
            k++;
        }
    }
    if (!ok)
        return false;
    if (moved && !index_rebuild(r)) {
        snprintf(err, errn, "out of memory");
        return false;
    }
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        snprintf(err, errn, "GL error 0x%x", (unsigned)e);
        return false;
    }
    return true;
}
