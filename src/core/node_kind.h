/* Node kinds: which node types may stand in which SFNode/MFNode fields.
 * Spec 4.6.5 (grouping and children nodes) and the node reference (6.x)
 * say which kinds each node field accepts; a node of another kind there is
 * a warning (the rule), not an error. */
#ifndef VRML_NODE_KIND_H
#define VRML_NODE_KIND_H

enum {
    NK_CHILD             = 1 << 0,  /* may appear in children (4.6.5) */
    NK_GEOMETRY          = 1 << 1,  /* Shape.geometry */
    NK_APPEARANCE        = 1 << 2,  /* Shape.appearance */
    NK_MATERIAL          = 1 << 3,  /* Appearance.material */
    NK_TEXTURE           = 1 << 4,  /* Appearance.texture */
    NK_TEXTURE_TRANSFORM = 1 << 5,  /* Appearance.textureTransform */
    NK_COORDINATE        = 1 << 6,  /* coord */
    NK_COLOR             = 1 << 7,  /* color */
    NK_NORMAL            = 1 << 8,  /* normal */
    NK_TEXCOORD          = 1 << 9,  /* texCoord */
    NK_FONTSTYLE         = 1 << 10, /* Text.fontStyle */
    NK_SOUND_SOURCE      = 1 << 11, /* Sound.source */
    NK_ANY               = 0xffff   /* user PROTO fields, Script fields */
};

#endif
