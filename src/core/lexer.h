/* The VRML97 lexer (spec A.1-A.2, 5): whitespace (space, tab, CR, LF,
 * comma), '#' comments, identifiers, numbers, strings, { } [ ] and '.'.
 *
 * Input is pulled in chunks through a read callback, so a 50 MB world is
 * never held whole in memory. The parser drives the lexer: it asks for a
 * token, or for a number of a given type when it knows one comes (A.1.2:
 * VRML cannot be parsed without knowing the field types). */
#ifndef VRML_LEXER_H
#define VRML_LEXER_H

#include "diag.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Reads up to n bytes into dst; returns the count, 0 at end of input, and
 * sets *failed on an I/O or decompression error. */
typedef size_t (*LexReadFn)(void *ctx, char *dst, size_t n, bool *failed);

typedef enum {
    TK_EOF, TK_ID, TK_STRING, TK_NUMBER,
    TK_LBRACE, TK_RBRACE, TK_LBRACKET, TK_RBRACKET, TK_PERIOD,
    TK_ERROR /* the lexer has already reported why */
} TokenKind;

typedef struct {
    TokenKind kind;
    int line, col;
    const char *text; /* ID/NUMBER/STRING text (unescaped), NUL-terminated;
                         valid until the next call into the lexer */
    size_t len;
} Token;

/* Longest identifier or number; longer ones are an error. Strings and
 * comments have no limit but the input's. */
#define LEX_TOKEN_MAX 4096

typedef struct {
    LexReadFn read;
    void *read_ctx;
    char *buf;
    size_t cap, pos, len;
    bool eof, failed;
    long long buf_offset;  /* input offset of buf[0] */
    long long line_start;  /* input offset of the current line's start */
    int line;
    long long max_bytes;   /* input beyond this is an error */
    char *scratch;         /* token text */
    size_t scratch_cap;
    bool warned_utf8;
    const char *file;      /* for diagnostics; not owned */
    DiagList *diags;       /* not owned */
} Lexer;

bool lex_init(Lexer *lx, LexReadFn read, void *ctx, const char *file,
              DiagList *diags, long long max_bytes);
void lex_free(Lexer *lx);

/* The first line: "#VRML V2.0 utf8", the rest of the line ignored. */
bool lex_header(Lexer *lx);

/* Skips whitespace and comments. Returns the next byte, or -1 at the end
 * of input (or after an input error, which it reports). */
int lex_peek(Lexer *lx);
/* True (without consuming) when the next token is the identifier word. */
bool lex_peek_word(Lexer *lx, const char *word);

bool lex_next(Lexer *lx, Token *t);

/* The current position, for diagnostics about what comes next. */
void lex_position(Lexer *lx, int *line, int *col);

/* Numbers: skip whitespace, scan one number of the type, which must end at
 * a delimiter. On failure report "expected WHAT, found ..." and return
 * false. */
bool lex_float(Lexer *lx, float *out, const char *what);
bool lex_double(Lexer *lx, double *out, const char *what);
bool lex_int32(Lexer *lx, int32_t *out, const char *what);

/* Reports an error at the next token: "expected WHAT, found 'TOKEN'". */
void lex_error_expected(Lexer *lx, const char *what);
void lex_error_at(Lexer *lx, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
void lex_warning_at(Lexer *lx, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* Describes a token for messages ("'['", "end of file", "'Transform'"). */
void lex_describe(const Token *t, char *out, size_t n);

#endif
