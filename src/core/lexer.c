/* The VRML97 lexer. See lexer.h. */
#include "lexer.h"

#include "number_scan.h"
#include "utf8.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LEX_CHUNK (256 * 1024)

bool lex_init(Lexer *lx, LexReadFn read, void *ctx, const char *file,
              DiagList *diags, long long max_bytes)
{
    memset(lx, 0, sizeof *lx);
    lx->read = read;
    lx->read_ctx = ctx;
    lx->file = file;
    lx->diags = diags;
    lx->line = 1;
    lx->max_bytes = max_bytes;
    lx->cap = LEX_CHUNK + LEX_TOKEN_MAX;
    lx->buf = malloc(lx->cap);
    lx->scratch_cap = LEX_TOKEN_MAX + 1;
    lx->scratch = malloc(lx->scratch_cap);
    return lx->buf && lx->scratch;
}

void lex_free(Lexer *lx)
{
    free(lx->buf);
    free(lx->scratch);
    memset(lx, 0, sizeof *lx);
}

static int cur_col(const Lexer *lx)
{
    return (int)(lx->buf_offset + (long long)lx->pos - lx->line_start) + 1;
}

void lex_position(Lexer *lx, int *line, int *col)
{
    *line = lx->line;
    *col = cur_col(lx);
}

void lex_error_at(Lexer *lx, int line, int col, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_addv(lx->diags, DIAG_ERROR, lx->file, line, col, fmt, ap);
    va_end(ap);
}

void lex_warning_at(Lexer *lx, int line, int col, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_addv(lx->diags, DIAG_WARNING, lx->file, line, col, fmt, ap);
    va_end(ap);
}

/* Makes at least n bytes available after pos unless the input ends first.
 * Returns the bytes available. */
static size_t ensure(Lexer *lx, size_t n)
{
    while (lx->len - lx->pos < n && !lx->eof) {
        if (lx->pos > 0) {
            memmove(lx->buf, lx->buf + lx->pos, lx->len - lx->pos);
            lx->buf_offset += (long long)lx->pos;
            lx->len -= lx->pos;
            lx->pos = 0;
        }
        bool failed = false;
        size_t got = lx->read(lx->read_ctx, lx->buf + lx->len, lx->cap - lx->len, &failed);
        if (failed) {
            if (!lx->failed)
                lex_error_at(lx, lx->line, cur_col(lx), "cannot read the input (I/O or decompression error)");
            lx->failed = true;
            lx->eof = true;
        } else if (got == 0) {
            lx->eof = true;
        }
        lx->len += got;
        if (lx->max_bytes > 0 && lx->buf_offset + (long long)lx->len > lx->max_bytes && !lx->failed) {
            lex_error_at(lx, lx->line, cur_col(lx), "input is larger than the limit of %lld bytes", lx->max_bytes);
            lx->failed = true;
            lx->eof = true;
        }
    }
    return lx->len - lx->pos;
}

static void newline(Lexer *lx)
{
    lx->line++;
    lx->line_start = lx->buf_offset + (long long)lx->pos;
}

bool lex_header(Lexer *lx)
{
    static const char want[] = "#VRML V2.0 utf8";
    size_t have = ensure(lx, 256);
    size_t n = 0;
    while (n < have && n < 200 && lx->buf[lx->pos + n] != '\n' && lx->buf[lx->pos + n] != '\r')
        n++;
    if (n < sizeof want - 1 || memcmp(lx->buf + lx->pos, want, sizeof want - 1) != 0 ||
        (n > sizeof want - 1 && lx->buf[lx->pos + sizeof want - 1] != ' ' &&
         lx->buf[lx->pos + sizeof want - 1] != '\t')) {
        char found[64];
        size_t k, m = 0;
        for (k = 0; k < n && m < sizeof found - 4; k++) {
            unsigned char c = (unsigned char)lx->buf[lx->pos + k];
            found[m++] = (c >= 0x20 && c < 0x7f) ? (char)c : '?';
        }
        if (k < n) {
            memcpy(found + m, "...", 3);
            m += 3;
        }
        found[m] = '\0';
        if (lx->failed)
            return false;
        if (n == 0 && have == 0)
            lex_error_at(lx, 1, 1, "not a VRML97 file: expected the header '#VRML V2.0 utf8', found an empty file");
        else /* VRML 1.0, X3D, an HTML error page, ... */
            lex_error_at(lx, 1, 1, "not a VRML97 file: expected the header '#VRML V2.0 utf8', found '%s'", found);
        return false;
    }
    /* the rest of the line is a comment; lex_peek skips it */
    return true;
}

/* Whitespace and comments (A.1.2): space, tab, CR, LF, comma, '#...'. */
int lex_peek(Lexer *lx)
{
    for (;;) {
        if (lx->pos >= lx->len && ensure(lx, 1) == 0)
            return -1;
        char c = lx->buf[lx->pos];
        switch (c) {
        case ' ': case '\t': case ',': {
            /* runs of blanks (indentation) in one tight loop */
            const char *b = lx->buf;
            size_t pos = lx->pos + 1, len = lx->len;
            while (pos < len && (b[pos] == ' ' || b[pos] == '\t' || b[pos] == ','))
                pos++;
            lx->pos = pos;
            break;
        }
        case '\n':
            lx->pos++;
            newline(lx);
            break;
        case '\r':
            /* CR LF is one line end; a lone CR (old Mac files) is one too */
            lx->pos++;
            if (ensure(lx, 1) && lx->buf[lx->pos] == '\n')
                lx->pos++;
            newline(lx);
            break;
        case '#':
            for (;;) {
                if (lx->pos >= lx->len && ensure(lx, 1) == 0)
                    return -1;
                char *nl = memchr(lx->buf + lx->pos, '\n', lx->len - lx->pos);
                char *cr = memchr(lx->buf + lx->pos, '\r', (nl ? (size_t)(nl - lx->buf) : lx->len) - lx->pos);
                if (cr) {
                    lx->pos = (size_t)(cr - lx->buf);
                    break;
                }
                if (nl) {
                    lx->pos = (size_t)(nl - lx->buf);
                    break;
                }
                lx->pos = lx->len;
            }
            break;
        default:
            return (unsigned char)c;
        }
    }
}

/* A.3: IdFirstChar and IdRestChars exclusions. */
static bool is_id_rest(unsigned char c)
{
    if (c <= 0x20 || c == 0x7f)
        return false;
    switch (c) {
    case '"': case '#': case '\'': case ',': case '.':
    case '[': case '\\': case ']': case '{': case '}':
        return false;
    default:
        return true;
    }
}

static bool is_id_first(unsigned char c)
{
    return is_id_rest(c) && !(c >= '0' && c <= '9') && c != '+' && c != '-';
}

/* What may follow a number: a delimiter or the end of input. */
static bool is_delimiter(int c)
{
    return c < 0 || !is_id_rest((unsigned char)c) || c == '"';
}

static bool id_at(Lexer *lx, size_t *len)
{
    size_t have = ensure(lx, LEX_TOKEN_MAX + 1);
    const unsigned char *p = (const unsigned char *)lx->buf + lx->pos;
    if (have == 0 || !is_id_first(p[0]))
        return false;
    size_t n = 1;
    while (n < have && is_id_rest(p[n]))
        n++;
    *len = n;
    return true;
}

bool lex_peek_word(Lexer *lx, const char *word)
{
    if (lex_peek(lx) < 0)
        return false;
    size_t n;
    size_t wl = strlen(word);
    return id_at(lx, &n) && n == wl && memcmp(lx->buf + lx->pos, word, wl) == 0;
}

static bool scratch_reserve(Lexer *lx, size_t n)
{
    if (n <= lx->scratch_cap)
        return true;
    size_t cap = lx->scratch_cap;
    while (cap < n)
        cap *= 2;
    char *s = realloc(lx->scratch, cap);
    if (!s)
        return false;
    lx->scratch = s;
    lx->scratch_cap = cap;
    return true;
}

/* Checks that the bytes are UTF-8; warns once per file if not. */
static void check_utf8(Lexer *lx, const unsigned char *s, size_t n, int line, int col)
{
    uint32_t cp;
    for (size_t i = 0; i < n;)
        if (!utf8_next((const char *)s, n, &i, &cp)) {
            if (!lx->warned_utf8)
                lex_warning_at(lx, line, col, "string is not valid UTF-8 (spec 4.4.1 requires UTF-8)");
            lx->warned_utf8 = true;
            return;
        }
}

/* 5.9 SFString: \" and \\ are escapes. Any other backslash is kept with
 * the character after it, so script text such as "\n" survives intact. */
static bool lex_string(Lexer *lx, Token *t)
{
    size_t out = 0;
    lx->pos++; /* opening quote */
    for (;;) {
        if (lx->pos >= lx->len && ensure(lx, 1) == 0) {
            if (!lx->failed)
                lex_error_at(lx, t->line, t->col, "unterminated string");
            t->kind = TK_ERROR;
            return false;
        }
        char c = lx->buf[lx->pos++];
        if (c == '"')
            break;
        if (c == '\\') {
            if (lx->pos >= lx->len && ensure(lx, 1) == 0)
                continue; /* reported as unterminated above */
            char e = lx->buf[lx->pos];
            if (e == '"' || e == '\\') {
                c = e;
                lx->pos++;
            }
        } else if (c == '\n') {
            newline(lx);
        } else if (c == '\r') {
            if (ensure(lx, 1) && lx->buf[lx->pos] == '\n') {
                if (!scratch_reserve(lx, out + 2))
                    goto oom;
                lx->scratch[out++] = c;
                c = lx->buf[lx->pos++];
            }
            newline(lx);
        }
        if (!scratch_reserve(lx, out + 2))
            goto oom;
        lx->scratch[out++] = c;
    }
    lx->scratch[out] = '\0';
    check_utf8(lx, (const unsigned char *)lx->scratch, out, t->line, t->col);
    t->kind = TK_STRING;
    t->text = lx->scratch;
    t->len = out;
    return true;
oom:
    lex_error_at(lx, t->line, t->col, "out of memory reading a string");
    t->kind = TK_ERROR;
    return false;
}

bool lex_next(Lexer *lx, Token *t)
{
    int c = lex_peek(lx);
    t->line = lx->line;
    t->col = cur_col(lx);
    t->text = "";
    t->len = 0;
    if (c < 0) {
        t->kind = lx->failed ? TK_ERROR : TK_EOF;
        return !lx->failed;
    }
    switch (c) {
    case '{': t->kind = TK_LBRACE; lx->pos++; return true;
    case '}': t->kind = TK_RBRACE; lx->pos++; return true;
    case '[': t->kind = TK_LBRACKET; lx->pos++; return true;
    case ']': t->kind = TK_RBRACKET; lx->pos++; return true;
    case '"': return lex_string(lx, t);
    default: break;
    }
    size_t have = ensure(lx, LEX_TOKEN_MAX + 1);
    const char *p = lx->buf + lx->pos;
    if (c == '.' && !(have > 1 && p[1] >= '0' && p[1] <= '9')) {
        t->kind = TK_PERIOD;
        lx->pos++;
        return true;
    }
    size_t n;
    if (id_at(lx, &n)) {
        t->kind = TK_ID;
    } else if ((c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.') {
        /* a number-like word: the parser scans it again by type */
        n = 1;
        while (n < have && is_id_rest((unsigned char)p[n]))
            n++;
        t->kind = TK_NUMBER;
    } else {
        if (c >= 0x20 && c < 0x7f)
            lex_error_at(lx, t->line, t->col, "unexpected character '%c'", c);
        else
            lex_error_at(lx, t->line, t->col, "unexpected byte 0x%02x", (unsigned)c);
        t->kind = TK_ERROR;
        return false;
    }
    if (n > LEX_TOKEN_MAX) {
        lex_error_at(lx, t->line, t->col, "token longer than %d bytes", LEX_TOKEN_MAX);
        t->kind = TK_ERROR;
        return false;
    }
    memcpy(lx->scratch, p, n);
    lx->scratch[n] = '\0';
    t->text = lx->scratch;
    t->len = n;
    lx->pos += n;
    return true;
}

void lex_describe(const Token *t, char *out, size_t n)
{
    switch (t->kind) {
    case TK_EOF: snprintf(out, n, "end of file"); break;
    case TK_LBRACE: snprintf(out, n, "'{'"); break;
    case TK_RBRACE: snprintf(out, n, "'}'"); break;
    case TK_LBRACKET: snprintf(out, n, "'['"); break;
    case TK_RBRACKET: snprintf(out, n, "']'"); break;
    case TK_PERIOD: snprintf(out, n, "'.'"); break;
    case TK_STRING: snprintf(out, n, "a string \"%.40s%s\"", t->text, t->len > 40 ? "..." : ""); break;
    case TK_ERROR: snprintf(out, n, "an error"); break;
    default: snprintf(out, n, "'%.60s%s'", t->text, t->len > 60 ? "..." : ""); break;
    }
}

void lex_error_expected(Lexer *lx, const char *what)
{
    Token t;
    if (!lex_next(lx, &t))
        return; /* the lexer reported its own error */
    char found[128];
    lex_describe(&t, found, sizeof found);
    lex_error_at(lx, t.line, t.col, "expected %s, found %s", what, found);
}

typedef enum { NUM_FLOAT, NUM_DOUBLE, NUM_INT32 } NumKind;

/* The bytes a number may be scanned in. With more than LEX_TOKEN_MAX
 * bytes buffered both ensure calls below would return at once, so the
 * common case skips them. Otherwise: 64 bytes cover any ordinary number;
 * if the 64th is not a delimiter the number may be long, so up to the
 * token limit is made available. */
static size_t number_window(Lexer *lx)
{
    size_t have = lx->len - lx->pos;
    if (have > LEX_TOKEN_MAX)
        return have;
    have = ensure(lx, 64);
    if (have < 64 || !is_delimiter(lx->buf[lx->pos + 63]))
        have = ensure(lx, LEX_TOKEN_MAX + 1);
    return have;
}

/* kind is a constant in each caller below, so the switch folds away
 * once this is inlined: no indirect call per number. */
static inline bool lex_number(Lexer *lx, void *out, NumKind kind, const char *what)
{
    int c = lex_peek(lx);
    if (c < 0 || !((c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.')) {
        lex_error_expected(lx, what);
        return false;
    }
    size_t have = number_window(lx);
    const char *p = lx->buf + lx->pos;
    NumStatus st;
    int col = cur_col(lx);
    size_t n;
    switch (kind) {
    case NUM_FLOAT: n = scan_float(p, have, out, &st); break;
    case NUM_DOUBLE: n = scan_double(p, have, out, &st); break;
    default: n = scan_int32(p, have, out, &st); break;
    }
    /* '.' ends other tokens, never a number: "1.5" is no integer */
    if (n == 0 || !is_delimiter(n < have ? (unsigned char)p[n] : -1) || (n < have && p[n] == '.')) {
        lex_error_expected(lx, what);
        return false;
    }
    if (st == NUM_RANGE) {
        lex_error_at(lx, lx->line, col, "number out of range for %s", what);
        return false;
    }
    lx->pos += n;
    return true;
}

bool lex_float(Lexer *lx, float *out, const char *what) { return lex_number(lx, out, NUM_FLOAT, what); }
bool lex_double(Lexer *lx, double *out, const char *what) { return lex_number(lx, out, NUM_DOUBLE, what); }
bool lex_int32(Lexer *lx, int32_t *out, const char *what) { return lex_number(lx, out, NUM_INT32, what); }
