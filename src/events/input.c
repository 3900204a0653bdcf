/* Input lines of timelines (interaction.h): read and written. */
#include "input.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const key_names[] = { "Up", "Down", "Left", "Right", "W", "A", "S", "D",
                                         "PageUp", "PageDown", "Home", "H" };

const char *input_key_name(int k)
{
    return k >= 0 && k < (int)(sizeof key_names / sizeof *key_names) ? key_names[k] : NULL;
}

static const struct {
    const char *word;
    InputKind kind;
    int numbers;
    const char *usage;
} kinds[] = {
    { "pointer", INPUT_POINTER, 2, "pointer X Y" },
    { "press", INPUT_PRESS, 0, "press" },
    { "release", INPUT_RELEASE, 0, "release" },
    { "view", INPUT_VIEW, 7, "view X Y Z AX AY AZ ANGLE" },
    { "move", INPUT_MOVE, 3, "move X Y Z" },
    { "key", INPUT_KEY, 0, "key NAME" },
};

static const char *skip(const char *p)
{
    while (*p == ' ' || *p == '\t' || *p == '\r')
        p++;
    return p;
}

static size_t word_length(const char *p)
{
    size_t n = 0;
    while (p[n] && p[n] != ' ' && p[n] != '\t' && p[n] != '\r')
        n++;
    return n;
}

bool input_parse(const char *text, Input *out, char *err, size_t n)
{
    memset(out, 0, sizeof *out);
    const char *p = skip(text);
    size_t len = word_length(p);
    for (size_t k = 0; k < sizeof kinds / sizeof *kinds; k++) {
        if (strlen(kinds[k].word) != len || strncmp(p, kinds[k].word, len) != 0)
            continue;
        out->kind = kinds[k].kind;
        p = skip(p + len);
        if (out->kind == INPUT_KEY) {
            size_t kl = word_length(p);
            for (int j = 0; input_key_name(j); j++)
                if (strlen(input_key_name(j)) == kl && strncmp(p, input_key_name(j), kl) == 0 &&
                    *skip(p + kl) == '\0') {
                    memcpy(out->key, p, kl);
                    return true;
                }
            snprintf(err, n, "unknown key '%.*s' (the keys: Up Down Left Right W A S D PageUp PageDown Home H)",
                     (int)(kl > 40 ? 40 : kl), p);
            return false;
        }
        for (int j = 0; j < kinds[k].numbers; j++) {
            char *end;
            errno = 0;
            out->v[j] = strtod(p, &end);
            if (end == p || errno == ERANGE || !isfinite(out->v[j]) ||
                (*end && *end != ' ' && *end != '\t' && *end != '\r')) {
                snprintf(err, n, "expected '%s' with %d numbers", kinds[k].usage, kinds[k].numbers);
                return false;
            }
            if (fabs(out->v[j]) > INPUT_MAX_NUMBER) {
                snprintf(err, n, "'%s': %g is out of range (at most %g either way)", kinds[k].usage, out->v[j],
                         INPUT_MAX_NUMBER);
                return false;
            }
            p = skip(end);
        }
        if (*p) {
            snprintf(err, n, "expected '%s', found more after it", kinds[k].usage);
            return false;
        }
        double axis = fmax(fabs(out->v[3]), fmax(fabs(out->v[4]), fabs(out->v[5])));
        if (out->kind == INPUT_VIEW && !(axis >= 1e-12)) {
            snprintf(err, n, "a view's rotation axis must not be 0 0 0 (or as good as)");
            return false;
        }
        return true;
    }
    snprintf(err, n, "expected 'set', 'snap', 'pointer', 'press', 'release', 'view', 'move' or 'key' after the time");
    return false;
}

void input_format(const Input *in, char *buf, size_t n)
{
    const char *word = "press";
    int numbers = 0;
    for (size_t k = 0; k < sizeof kinds / sizeof *kinds; k++)
        if (kinds[k].kind == in->kind) {
            word = kinds[k].word;
            numbers = kinds[k].numbers;
        }
    size_t used = (size_t)snprintf(buf, n, "%s", word);
    if (in->kind == INPUT_KEY && used < n)
        used += (size_t)snprintf(buf + used, n - used, " %s", in->key);
    for (int j = 0; j < numbers && used < n; j++) {
        /* the shortest of 15 to 17 digits that reads back the same */
        char num[40];
        for (int digits = 15; digits <= 17; digits++) {
            snprintf(num, sizeof num, "%.*g", digits, in->v[j]);
            if (strtod(num, NULL) == in->v[j])
                break;
        }
        used += (size_t)snprintf(buf + used, n - used, " %s", num);
    }
}
