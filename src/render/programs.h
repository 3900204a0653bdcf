/* Shader programs: linked per variant (shaders.h) and per number of
 * lights of each kind when first needed, and kept; past a bound the least
 * recently used one goes. Each remembers its uniform locations, looked up
 * once per name: thousands of shapes a frame set the same few dozen. */
#ifndef VRML_PROGRAMS_H
#define VRML_PROGRAMS_H

#include "gl.h"

#include "../core/name_map.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define PROGRAMS_MAX 64

typedef struct {
    unsigned key;          /* the variant (shaders.h) */
    int lights[3];         /* its light loops' bounds, by kind */
    bool light_pass;       /* the deferred light pass, not a shape's */
    GLuint id;
    NameMap locations;     /* name -> location + 2 (0 means not looked up) */
    unsigned frame;        /* the frame its per-frame uniforms were set for */
    uint64_t used;         /* Programs.uses when it last drew */
    uint64_t light_serial; /* the LightList its light uniforms hold */
} Program;

typedef struct {
    Program *items[PROGRAMS_MAX];
    size_t count, kept;    /* kept: at most this many (programs_keep) */
    uint64_t uses;
    size_t linked;         /* programs linked so far, for statistics */
} Programs;

/* A program of a vertex and a fragment shader: the #version line, the
 * defines, the lighting functions (lighting: for the fragment shader),
 * then the source. 0 with err on failure. */
GLuint program_link(const char *defines, const char *vs, const char *fs, bool lighting, char *err, size_t errn);

void programs_init(Programs *ps);
void programs_free(Programs *ps);
/* Keeps at most n (1 .. PROGRAMS_MAX), dropping the last ones now. */
void programs_keep(Programs *ps, size_t n);
/* Adds a program already linked (the startup one). */
bool programs_add(Programs *ps, unsigned key, const int lights[3], GLuint id);
/* The program of shape variant key (or of the light pass) for lights,
 * linked if it is not kept, now in use (glUseProgram). NULL with err. */
Program *programs_use(Programs *ps, unsigned key, bool light_pass, const int lights[3], char *err, size_t errn);

GLint program_loc(Program *p, const char *name);
void program_set_vec3(Program *p, const char *name, const float *v);
/* base[k] of a uniform array */
void program_set_array_vec3(Program *p, const char *base, int k, const double *v);
void program_set_array_float(Program *p, const char *base, int k, double v);
void program_set_array_matrix(Program *p, const char *base, int k, const float m[16]);

#endif
