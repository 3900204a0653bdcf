/* The program cache and uniforms (programs.h). */
#include "programs.h"

#include "shaders.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

GLuint program_link(const char *defines, const char *vs, const char *fs, bool lighting, char *err, size_t errn)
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

static void drop(Program *p)
{
    glDeleteProgram(p->id);
    name_map_free(&p->locations);
    free(p);
}

void programs_init(Programs *ps)
{
    memset(ps, 0, sizeof *ps);
    ps->kept = PROGRAMS_MAX;
}

void programs_free(Programs *ps)
{
    for (size_t k = 0; k < ps->count; k++)
        drop(ps->items[k]);
    ps->count = 0;
}

void programs_keep(Programs *ps, size_t n)
{
    ps->kept = n < 1 ? 1 : n > PROGRAMS_MAX ? PROGRAMS_MAX : n;
    while (ps->count > ps->kept)
        drop(ps->items[--ps->count]);
}

static Program *make(Programs *ps, unsigned key, bool light_pass, const int lights[3], GLuint id)
{
    Program *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    p->key = key;
    p->light_pass = light_pass;
    memcpy(p->lights, lights, sizeof p->lights);
    p->id = id;
    name_map_init(&p->locations);
    if (ps->count >= ps->kept) {
        size_t oldest = 0;
        for (size_t k = 1; k < ps->count; k++)
            if (ps->items[k]->used < ps->items[oldest]->used)
                oldest = k;
        drop(ps->items[oldest]);
        ps->items[oldest] = ps->items[--ps->count];
    }
    ps->items[ps->count++] = p;
    return p;
}

bool programs_add(Programs *ps, unsigned key, const int lights[3], GLuint id)
{
    return make(ps, key, false, lights, id) != NULL;
}

Program *programs_use(Programs *ps, unsigned key, bool light_pass, const int lights[3], char *err, size_t errn)
{
    Program *p = NULL;
    for (size_t k = 0; k < ps->count && !p; k++) {
        Program *c = ps->items[k];
        if (c->key == key && c->light_pass == light_pass && memcmp(c->lights, lights, sizeof c->lights) == 0)
            p = c;
    }
    if (!p) {
        char defines[512];
        shader_variant_defines(key, lights, defines, sizeof defines);
        GLuint id = light_pass ? program_link(defines, full_screen_vertex_shader, deferred_fragment_shader, true, err, errn)
                               : program_link(defines, shape_vertex_shader, shape_fragment_shader, true, err, errn);
        if (!id)
            return NULL;
        p = make(ps, key, light_pass, lights, id);
        if (!p) {
            glDeleteProgram(id);
            snprintf(err, errn, "out of memory");
            return NULL;
        }
        ps->linked++;
    }
    glUseProgram(p->id);
    p->used = ++ps->uses;
    return p;
}

GLint program_loc(Program *p, const char *name)
{
    intptr_t v = (intptr_t)name_map_get(&p->locations, name);
    if (v)
        return (GLint)(v - 2);
    GLint l = glGetUniformLocation(p->id, name);
    name_map_put(&p->locations, name, (void *)(intptr_t)(l + 2));
    return l;
}

void program_set_vec3(Program *p, const char *name, const float *v) { glUniform3fv(program_loc(p, name), 1, v); }

static void array_name(char *buf, size_t n, const char *base, int k) { snprintf(buf, n, "%s[%d]", base, k); }

void program_set_array_vec3(Program *p, const char *base, int k, const double *v)
{
    char name[64];
    array_name(name, sizeof name, base, k);
    float f[3] = { (float)v[0], (float)v[1], (float)v[2] };
    glUniform3fv(program_loc(p, name), 1, f);
}

void program_set_array_float(Program *p, const char *base, int k, double v)
{
    char name[64];
    array_name(name, sizeof name, base, k);
    glUniform1f(program_loc(p, name), (float)v);
}

void program_set_array_matrix(Program *p, const char *base, int k, const float m[16])
{
    char name[64];
    array_name(name, sizeof name, base, k);
    glUniformMatrix4fv(program_loc(p, name), 1, GL_FALSE, m);
}
