/* The renderer's framebuffers. Storage GL cannot have leaves an
 * attachment incomplete, which the completeness checks catch. */
#include "framebuffers.h"

#include <string.h>

static void release_gbuffer(Framebuffers *fb)
{
    if (fb->gbuffer_fbo)
        glDeleteFramebuffers(1, &fb->gbuffer_fbo);
    glDeleteTextures(GBUFFER_TARGETS, fb->targets);
    fb->gbuffer_fbo = 0;
    memset(fb->targets, 0, sizeof fb->targets);
}

void framebuffers_release(Framebuffers *fb)
{
    release_gbuffer(fb);
    if (fb->colour_fbo)
        glDeleteFramebuffers(1, &fb->colour_fbo);
    GLuint rb[2] = { fb->colour, fb->depth_stencil };
    glDeleteRenderbuffers(2, rb);
    int fw = fb->failed_width, fh = fb->failed_height;
    memset(fb, 0, sizeof *fb);
    fb->failed_width = fw;
    fb->failed_height = fh;
}

void framebuffers_take_errors(void)
{
    for (int k = 0; k < 16 && glGetError() != GL_NO_ERROR; k++) {
    }
}

static GLuint renderbuffer(GLenum format, int width, int height)
{
    GLuint rb;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    return rb;
}

bool framebuffers_size(Framebuffers *fb, int width, int height)
{
    if (fb->colour_fbo && fb->width == width && fb->height == height)
        return true;
    if (fb->failed_width == width && fb->failed_height == height)
        return false;
    framebuffers_release(fb);
    fb->width = width;
    fb->height = height;
    fb->colour = renderbuffer(GL_RGBA8, width, height);
    fb->depth_stencil = renderbuffer(GL_DEPTH24_STENCIL8, width, height);
    glGenFramebuffers(1, &fb->colour_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fb->colour_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, fb->colour);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, fb->depth_stencil);
    bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (!ok) {
        framebuffers_release(fb);
        framebuffers_take_errors();
        fb->failed_width = width;
        fb->failed_height = height;
    }
    return ok;
}

bool framebuffers_gbuffer(Framebuffers *fb)
{
    if (fb->gbuffer_fbo)
        return true;
    if (fb->gbuffer_failed)
        return false;
    glGenTextures(GBUFFER_TARGETS, fb->targets);
    glGenFramebuffers(1, &fb->gbuffer_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fb->gbuffer_fbo);
    GLenum buffers[1 + GBUFFER_TARGETS] = { GL_COLOR_ATTACHMENT0 };
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, fb->colour);
    for (int k = 0; k < GBUFFER_TARGETS; k++) {
        glBindTexture(GL_TEXTURE_2D, fb->targets[k]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, fb->width, fb->height, 0, GL_RGBA, GL_FLOAT, NULL);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        buffers[1 + k] = GL_COLOR_ATTACHMENT1 + (GLenum)k;
        glFramebufferTexture2D(GL_FRAMEBUFFER, buffers[1 + k], GL_TEXTURE_2D, fb->targets[k], 0);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glDrawBuffers(1 + GBUFFER_TARGETS, buffers);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, fb->depth_stencil);
    bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (!ok) {
        release_gbuffer(fb);
        framebuffers_take_errors();
        fb->gbuffer_failed = true;
    }
    return ok;
}
