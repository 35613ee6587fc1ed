/* json_check.c - recursive-descent JSON validation (json_check.h). */
#include "json_check.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct jp {
    const char *p;
    char *err;
    size_t errlen;
    int depth;
} jp;

static int jfail(jp *j, const char *what)
{
    snprintf(j->err, j->errlen, "JSON: %s at offset near \"%.20s\"", what, j->p);
    return -1;
}

static void ws(jp *j)
{
    while (*j->p == ' ' || *j->p == '\t' || *j->p == '\n' || *j->p == '\r') j->p++;
}

static int hexdig(char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }
static int digit(char c) { return c >= '0' && c <= '9'; }

/* A string; decoded (ASCII escapes only, \uXXXX below 0x80 as the byte) into out if given. */
static int string(jp *j, char *out, size_t n)
{
    size_t k = 0;
    if (*j->p != '"') return jfail(j, "expected a string");
    j->p++;
    while (*j->p != '"') {
        char c = *j->p;
        if (!c || (unsigned char)c < 0x20) return jfail(j, "unterminated string or control character");
        if (c == '\\') {
            const char e = j->p[1];
            const char *esc = strchr("\"\\/bfnrtu", e);
            if (!e || !esc) return jfail(j, "bad escape");
            if (e == 'u') {
                int i;
                for (i = 2; i < 6; i++)
                    if (!hexdig(j->p[i])) return jfail(j, "bad \\u escape");
                c = (char)strtol((char[]){j->p[2], j->p[3], j->p[4], j->p[5], 0}, NULL, 16);
                j->p += 6;
            } else {
                c = e == 'n' ? '\n' : e == 't' ? '\t' : e == 'b' ? '\b' : e == 'f' ? '\f'
                  : e == 'r' ? '\r' : e;
                j->p += 2;
            }
        } else j->p++;
        if (out && k + 1 < n) out[k++] = c;
    }
    j->p++;
    if (out) out[k] = '\0';
    return 0;
}

static int number(jp *j)
{
    if (*j->p == '-') j->p++;
    if (*j->p == '0') j->p++;
    else if (digit(*j->p)) while (digit(*j->p)) j->p++;
    else return jfail(j, "bad number");
    if (*j->p == '.') {
        j->p++;
        if (!digit(*j->p)) return jfail(j, "bad fraction");
        while (digit(*j->p)) j->p++;
    }
    if (*j->p == 'e' || *j->p == 'E') {
        j->p++;
        if (*j->p == '+' || *j->p == '-') j->p++;
        if (!digit(*j->p)) return jfail(j, "bad exponent");
        while (digit(*j->p)) j->p++;
    }
    return 0;
}

static int value(jp *j, json_doc *top);

static int members(jp *j, json_doc *top)
{
    j->p++; /* '{' */
    ws(j);
    if (*j->p == '}') return j->p++, 0;
    for (;;) {
        char key[64];
        const char *start;
        ws(j);
        if (string(j, key, sizeof key)) return -1;
        ws(j);
        if (*j->p != ':') return jfail(j, "expected ':'");
        j->p++;
        ws(j);
        start = j->p;
        if (value(j, NULL)) return -1;
        if (top) {
            if (top->count == JSON_MAX_MEMBERS) return jfail(j, "too many members");
            memcpy(top->key[top->count], key, sizeof key);
            top->value[top->count] = start;
            top->length[top->count++] = (size_t)(j->p - start);
        }
        ws(j);
        if (*j->p == '}') return j->p++, 0;
        if (*j->p != ',') return jfail(j, "expected ',' or '}'");
        j->p++;
    }
}

static int value(jp *j, json_doc *top)
{
    int rc = 0;
    ws(j);
    if (++j->depth > 64) return jfail(j, "nesting too deep");
    if (*j->p == '{') rc = members(j, top);
    else if (*j->p == '[') {
        j->p++;
        ws(j);
        if (*j->p == ']') j->p++;
        else for (;;) {
            if (value(j, NULL)) return -1;
            ws(j);
            if (*j->p == ']') { j->p++; break; }
            if (*j->p != ',') return jfail(j, "expected ',' or ']'");
            j->p++;
        }
    } else if (*j->p == '"') rc = string(j, NULL, 0);
    else if (!strncmp(j->p, "true", 4)) j->p += 4;
    else if (!strncmp(j->p, "false", 5)) j->p += 5;
    else if (!strncmp(j->p, "null", 4)) j->p += 4;
    else rc = number(j);
    j->depth--;
    return rc;
}

int json_parse(const char *text, json_doc *d, char *err, size_t errlen)
{
    jp j;
    j.p = text;
    j.err = err;
    j.errlen = errlen;
    j.depth = 0;
    memset(d, 0, sizeof *d);
    ws(&j);
    if (*j.p != '{') return jfail(&j, "the top level is not an object");
    if (value(&j, d)) return -1;
    ws(&j);
    if (*j.p) return jfail(&j, "text after the object");
    return 0;
}

static int find(const json_doc *d, const char *key)
{
    int i;
    for (i = 0; i < d->count; i++)
        if (!strcmp(d->key[i], key)) return i;
    return -1;
}

int json_number(const json_doc *d, const char *key, double *out)
{
    const int i = find(d, key);
    char *end;
    if (i < 0 || !(d->value[i][0] == '-' || digit(d->value[i][0]))) return -1;
    *out = strtod(d->value[i], &end);
    return end == d->value[i] + d->length[i] ? 0 : -1;
}

int json_string(const json_doc *d, const char *key, char *out, size_t n)
{
    const int i = find(d, key);
    jp j;
    char err[8];
    if (i < 0 || d->value[i][0] != '"') return -1;
    j.p = d->value[i];
    j.err = err;
    j.errlen = sizeof err;
    j.depth = 0;
    return string(&j, out, n);
}

int json_raw(const json_doc *d, const char *key, const char **text, size_t *len)
{
    const int i = find(d, key);
    if (i < 0) return -1;
    *text = d->value[i];
    *len = d->length[i];
    return 0;
}
