/* json_check.h - a strict JSON reader (RFC 8259 grammar) for the tests: validates a whole
 * document whose top level is an object and gives access to its members by key. */
#ifndef CF_JSON_CHECK_H
#define CF_JSON_CHECK_H

#include <stddef.h>

#define JSON_MAX_MEMBERS 64

typedef struct json_doc {
    int count;
    char key[JSON_MAX_MEMBERS][64];       /* decoded keys */
    const char *value[JSON_MAX_MEMBERS];  /* start of each value's text */
    size_t length[JSON_MAX_MEMBERS];
} json_doc;

/* 0 if text is one valid JSON object (and nothing but white space after it). */
int json_parse(const char *text, json_doc *d, char *err, size_t errlen);

/* The member KEY as a number (strtod of its text), a decoded string, or its raw text. 0 if it
 * exists and has that type; -1 otherwise. */
int json_number(const json_doc *d, const char *key, double *out);
int json_string(const json_doc *d, const char *key, char *out, size_t n);
int json_raw(const json_doc *d, const char *key, const char **text, size_t *len);

#endif
