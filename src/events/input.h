/* User input as timeline lines (DESIGN 12: one input format): "pointer
 * X Y", "press", "release", "view X Y Z AX AY AZ ANGLE", "move X Y Z",
 * "key NAME"; read from timeline files, written by the player's
 * --record. What they do is interaction's (src/nodes/interaction.h). */
#ifndef VRML_INPUT_H
#define VRML_INPUT_H

#include <stdbool.h>
#include <stddef.h>

typedef enum { INPUT_POINTER, INPUT_PRESS, INPUT_RELEASE, INPUT_VIEW, INPUT_MOVE, INPUT_KEY } InputKind;

typedef struct {
    InputKind kind;
    double v[7];   /* pointer: X Y (image pixels, (0, 0) the top-left
                      corner); view: X Y Z AX AY AZ ANGLE; move: X Y Z */
    char key[16];  /* key: one of input_key_name's names */
} Input;

/* The navigation keys (README): "Up", "Down", "Left", "Right", "W", "A",
 * "S", "D", "PageUp", "PageDown", "Home", "H"; k from 0; NULL past the
 * last. */
const char *input_key_name(int k);

/* A timeline input line without its time ("pointer 320 240"); false with
 * a message in err when it is none or malformed, or a number is beyond
 * INPUT_MAX_NUMBER (what single-precision fields and the viewer's
 * arithmetic can hold), or a view's axis is 0 0 0. */
#define INPUT_MAX_NUMBER 1e15
bool input_parse(const char *text, Input *out, char *err, size_t n);
/* The line again, numbers written so that they read back the same. */
void input_format(const Input *in, char *buf, size_t n);

#endif
