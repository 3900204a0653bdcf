/* Depth peeling's buffers and passes (peel.h). */
#include "peel.h"

#include "framebuffers.h"

#include <string.h>

void peel_release(Peel *p)
{
    GLuint fbos[5] = { p->layer_fbo[0], p->layer_fbo[1], p->accum_fbo, p->under_fbo, p->behind_fbo };
    glDeleteFramebuffers(5, fbos);
    bool programs_failed = p->programs_failed;
    if (p->opaque_fbo)
        glDeleteFramebuffers(1, &p->opaque_fbo);
    GLuint textures[6] = { p->opaque, p->colour, p->z[0], p->z[1], p->accum, p->under };
    glDeleteTextures(6, textures);
    if (p->depth)
        glDeleteRenderbuffers(1, &p->depth);
    if (p->query)
        glDeleteQueries(1, &p->query);
    if (p->vao)
        glDeleteVertexArrays(1, &p->vao);
    GLuint composite = p->composite, resolve = p->resolve;
    memset(p, 0, sizeof *p);
    p->composite = composite;
    p->resolve = resolve;
    p->programs_failed = programs_failed;
}

static GLuint texture(GLenum format, GLenum layout, GLenum type, int width, int height)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)format, width, height, 0, layout, type, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

/* A framebuffer of colour textures c0 and c1 (0: none) and depth-stencil
 * attachment: the texture dt or the renderbuffer drb. */
static GLuint framebuffer(GLuint c0, GLuint c1, GLuint dt, GLuint drb, bool *ok)
{
    GLuint fbo;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    GLenum buffers[2] = { GL_NONE, GL_NONE };
    if (c0) {
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, c0, 0);
        buffers[0] = GL_COLOR_ATTACHMENT0;
    }
    if (c1) {
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, c1, 0);
        buffers[1] = GL_COLOR_ATTACHMENT1;
    }
    glDrawBuffers(2, buffers);
    if (!c0 && !c1)
        glReadBuffer(GL_NONE);
    if (dt)
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, dt, 0);
    if (drb)
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, drb);
    *ok = *ok && glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    return fbo;
}

bool peel_size(Peel *p, int width, int height)
{
    if (p->layer_fbo[0] && p->width == width && p->height == height)
        return true;
    if (p->failed && p->width == width && p->height == height)
        return false;
    peel_release(p);
    p->width = width;
    p->height = height;
    glGenRenderbuffers(1, &p->depth);
    glBindRenderbuffer(GL_RENDERBUFFER, p->depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    /* the colour framebuffer's depth format, so that it can be copied */
    p->opaque = texture(GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, width, height);
    p->colour = texture(GL_RGBA32F, GL_RGBA, GL_FLOAT, width, height);
    p->accum = texture(GL_RGBA32F, GL_RGBA, GL_FLOAT, width, height);
    p->under = texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, width, height);
    bool ok = true;
    for (int k = 0; k < 2; k++) {
        p->z[k] = texture(GL_R32F, GL_RED, GL_FLOAT, width, height);
        p->layer_fbo[k] = framebuffer(p->colour, p->z[k], 0, p->depth, &ok);
    }
    p->opaque_fbo = framebuffer(0, 0, p->opaque, 0, &ok);
    p->accum_fbo = framebuffer(p->accum, 0, 0, p->depth, &ok); /* its stencil */
    p->under_fbo = framebuffer(p->under, 0, 0, 0, &ok);
    p->behind_fbo = framebuffer(0, 0, 0, p->depth, &ok); /* its colour: peel_behind's */
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGenQueries(1, &p->query);
    glGenVertexArrays(1, &p->vao);
    if (!ok) {
        peel_release(p);
        framebuffers_take_errors();
        p->width = width;
        p->height = height;
        p->failed = true;
    }
    return ok;
}

static void bind_unit(GLenum unit, GLuint texture)
{
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, texture);
    glActiveTexture(GL_TEXTURE0);
}

static void copy(GLuint from, GLuint to, int width, int height, GLbitfield what)
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, what, GL_NEAREST);
}

void peel_begin(Peel *p, GLuint colour_fbo)
{
    copy(colour_fbo, p->opaque_fbo, p->width, p->height, GL_DEPTH_BUFFER_BIT);
    bind_unit(PEEL_OPAQUE_UNIT, p->opaque);
    glBindFramebuffer(GL_FRAMEBUFFER, p->accum_fbo);
    static const float none[4] = { 0, 0, 0, 1 }; /* no layer: all that is under shows */
    glClearBufferfv(GL_COLOR, 0, none);
}

/* The stencil bit that marks the pixels of layer k (two alternate: layer
 * k reads the mark of k - 1 while it makes its own). */
static GLuint mark(int k) { return 1u << (k % 2); }

void peel_layer_depth(Peel *p, int k)
{
    /* its colour and z are read only where the stencil marks it: they
     * need no clearing */
    glBindFramebuffer(GL_FRAMEBUFFER, p->layer_fbo[k % 2]);
    glDepthMask(GL_TRUE);
    glStencilMask(k ? mark(k) : 0xFF);
    glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
    glStencilMask(0);
    glEnable(GL_STENCIL_TEST);
    if (k)
        glStencilFunc(GL_EQUAL, mark(k - 1), mark(k - 1));
    else
        glStencilFunc(GL_ALWAYS, 0, 0);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    /* layer 0 tests nothing, but must not sample what it writes */
    bind_unit(PEEL_Z_UNIT, p->z[(k + 1) % 2]);
    glColorMaski(0, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glBeginQuery(GL_ANY_SAMPLES_PASSED, p->query);
}

bool peel_layer_colour(Peel *p, int k)
{
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    GLuint any = 0;
    glGetQueryObjectuiv(p->query, GL_QUERY_RESULT, &any);
    glColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthFunc(GL_EQUAL);
    glDepthMask(GL_FALSE);
    /* no discard in this pass, so writing the stencil keeps the tests
     * early */
    glStencilMask(mark(k));
    glStencilFunc(GL_ALWAYS, mark(k), mark(k));
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    return any != 0;
}

/* A full-screen triangle of program `program` reading textures a and b
 * (units 0 and 1, samplers u_a and u_b). */
static void full_screen(const Peel *p, GLuint program, GLuint a, GLuint b)
{
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "u_a"), 0);
    glUniform1i(glGetUniformLocation(program, "u_b"), 1);
    bind_unit(1, b);
    bind_unit(0, a);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_FALSE);
    glBindVertexArray(p->vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    bind_unit(1, 0);
    bind_unit(0, 0);
}

void peel_layer_end(Peel *p, int k)
{
    glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthFunc(GL_LEQUAL);
    glBindFramebuffer(GL_FRAMEBUFFER, p->accum_fbo);
    glStencilMask(0);
    glStencilFunc(GL_EQUAL, mark(k), mark(k)); /* the layer's pixels */
    /* under the layers so far: rgb += dst.a * src.rgb (premultiplied by
     * the composite shader), a *= 1 - src.a */
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_DST_ALPHA, GL_ONE, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
    full_screen(p, p->composite, p->colour, 0);
    glDisable(GL_STENCIL_TEST);
    glStencilMask(0xFF);
    glDisable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_DEPTH_TEST);
}

void peel_behind(Peel *p, GLuint colour_rb)
{
    glBindFramebuffer(GL_FRAMEBUFFER, p->behind_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb);
    static const GLenum colour[1] = { GL_COLOR_ATTACHMENT0 };
    glDrawBuffers(1, colour);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
}

void peel_resolve(Peel *p, GLuint colour_fbo)
{
    /* peeling may have stopped within a layer */
    glColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_STENCIL_TEST);
    glStencilMask(0xFF);
    copy(colour_fbo, p->under_fbo, p->width, p->height, GL_COLOR_BUFFER_BIT);
    glBindFramebuffer(GL_FRAMEBUFFER, colour_fbo);
    glDisable(GL_BLEND);
    full_screen(p, p->resolve, p->accum, p->under);
    bind_unit(PEEL_Z_UNIT, 0);
    bind_unit(PEEL_OPAQUE_UNIT, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
}
