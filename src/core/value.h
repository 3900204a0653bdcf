/* Field values: the 20 VRML97 field types (spec 5) and one tagged value.
 *
 * Ownership: a Value owns its arrays and strings. It never owns the nodes
 * it points to (SFNode/MFNode): every node belongs to its Scene. */
#ifndef VRML_VALUE_H
#define VRML_VALUE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef struct Node Node;

/* Spec 5 order: the SF types, then the MF types. */
typedef enum {
    VT_SFBool, VT_SFColor, VT_SFFloat, VT_SFImage, VT_SFInt32, VT_SFNode,
    VT_SFRotation, VT_SFString, VT_SFTime, VT_SFVec2f, VT_SFVec3f,
    VT_MFColor, VT_MFFloat, VT_MFInt32, VT_MFNode, VT_MFRotation,
    VT_MFString, VT_MFTime, VT_MFVec2f, VT_MFVec3f,
    VT_COUNT
} ValueType;

/* SFImage (5.5): width, height, components (0-4), one packed int per pixel. */
typedef struct {
    int32_t width, height, components;
    uint32_t *pixels; /* width*height entries */
} Image;

/* MF values: count elements; for vector types data holds count*N floats. */
typedef struct {
    size_t count;
    void *data; /* float*, int32_t*, double*, char**, Node** */
} MFArray;

typedef struct {
    ValueType type;
    union {
        bool b;
        int32_t i;
        float f;
        double t;
        float v[4];   /* SFColor, SFRotation, SFVec2f, SFVec3f */
        char *s;      /* SFString, NUL-terminated UTF-8 */
        Node *node;   /* SFNode; NULL is the NULL node */
        Image img;
        MFArray mf;
    } u;
} Value;

const char *value_type_name(ValueType t);
/* Returns VT_COUNT when name is not a field type name. */
ValueType value_type_from_name(const char *name, size_t len);
bool value_type_is_mf(ValueType t);
/* The SF type of an MF type's elements (and SF types map to themselves). */
ValueType value_type_element(ValueType t);
/* Floats per element for float vector types (SFColor 3, SFRotation 4...). */
int value_type_float_count(ValueType t);

/* The type's empty value: FALSE, 0, "", NULL, 0 0 1 0 rotation, [] ... */
void value_init(Value *v, ValueType t);
void value_free(Value *v);
/* Deep copy of arrays and strings; node pointers are shared. Returns false
 * when memory runs out (dst is then the empty value). */
bool value_copy(Value *dst, const Value *src);
bool value_equal(const Value *a, const Value *b);

/* Element size in bytes of an MF type's data array. */
size_t value_mf_element_size(ValueType t);

#endif
