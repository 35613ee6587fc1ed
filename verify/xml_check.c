/* xml_check.c - the checker of xml_check.h: a single pass with a stack of open tag names. */
#include "xml_check.h"

#include <stdio.h>
#include <string.h>

#define MAX_DEPTH 64
#define MAX_NAME 64
#define MAX_ATTRS 64

typedef struct xml_state {
    const char *p;
    int line;
    char *err;
    size_t errlen;
} xml_state;

static int fail(xml_state *s, const char *what)
{
    snprintf(s->err, s->errlen, "line %d: %s", s->line, what);
    return -1;
}

static void advance(xml_state *s, size_t n)
{
    for (; n && *s->p; n--, s->p++)
        if (*s->p == '\n') s->line++;
}

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
static int name_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':'; }
static int name_char(char c) { return name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }

static void skip_space(xml_state *s)
{
    while (is_space(*s->p)) advance(s, 1);
}

static int read_name(xml_state *s, char *out)
{
    size_t n = 0;
    if (!name_start(*s->p)) return fail(s, "expected a name");
    while (name_char(*s->p)) {
        if (n + 1 >= MAX_NAME) return fail(s, "name too long");
        out[n++] = *s->p;
        advance(s, 1);
    }
    out[n] = '\0';
    return 0;
}

/* At '&': one of &lt; &gt; &amp; &quot; &apos; &#N; &#xH; */
static int read_ref(xml_state *s)
{
    static const char *const named[] = {"&lt;", "&gt;", "&amp;", "&quot;", "&apos;"};
    size_t i;
    for (i = 0; i < 5; i++)
        if (!strncmp(s->p, named[i], strlen(named[i]))) {
            advance(s, strlen(named[i]));
            return 0;
        }
    if (s->p[1] == '#') {
        const int hex = s->p[2] == 'x';
        const char *q = s->p + 2 + hex;
        const char *start = q;
        while ((*q >= '0' && *q <= '9') || (hex && ((*q >= 'a' && *q <= 'f') || (*q >= 'A' && *q <= 'F'))))
            q++;
        if (q > start && *q == ';') {
            advance(s, (size_t)(q - s->p) + 1);
            return 0;
        }
    }
    return fail(s, "bad entity or bare '&'");
}

static int read_tag(xml_state *s, char stack[][MAX_NAME], int *depth, int *roots)
{
    char name[MAX_NAME], attrs[MAX_ATTRS][MAX_NAME];
    int nattr = 0, i;
    advance(s, 1); /* '<' */
    if (*s->p == '/') {
        advance(s, 1);
        if (read_name(s, name)) return -1;
        skip_space(s);
        if (*s->p != '>') return fail(s, "expected '>' in an end tag");
        advance(s, 1);
        if (!*depth || strcmp(stack[*depth - 1], name)) return fail(s, "end tag does not match the open element");
        (*depth)--;
        return 0;
    }
    if (read_name(s, name)) return -1;
    if (!*depth && (*roots)++) return fail(s, "a second root element");
    for (;;) {
        const int spaced = is_space(*s->p);
        char q;
        skip_space(s);
        if (*s->p == '>' || (s->p[0] == '/' && s->p[1] == '>')) break;
        if (!spaced) return fail(s, "attributes must be separated by white space");
        if (nattr == MAX_ATTRS) return fail(s, "too many attributes");
        if (read_name(s, attrs[nattr])) return -1;
        for (i = 0; i < nattr; i++)
            if (!strcmp(attrs[i], attrs[nattr])) return fail(s, "an attribute given twice");
        nattr++;
        skip_space(s);
        if (*s->p != '=') return fail(s, "expected '=' after an attribute name");
        advance(s, 1);
        skip_space(s);
        q = *s->p;
        if (q != '"' && q != '\'') return fail(s, "attribute value not quoted");
        advance(s, 1);
        while (*s->p != q) {
            if (!*s->p || *s->p == '<') return fail(s, "unterminated attribute value or '<' in it");
            if (*s->p == '&') {
                if (read_ref(s)) return -1;
            } else advance(s, 1);
        }
        advance(s, 1);
    }
    if (*s->p == '/') {
        advance(s, 2);
        return 0;
    }
    advance(s, 1);
    if (*depth == MAX_DEPTH) return fail(s, "nesting too deep");
    strcpy(stack[(*depth)++], name);
    return 0;
}

int xml_well_formed(const char *doc, char *err, size_t errlen)
{
    char stack[MAX_DEPTH][MAX_NAME];
    int depth = 0, roots = 0;
    xml_state s;
    s.p = doc;
    s.line = 1;
    s.err = err;
    s.errlen = errlen;
    if (!strncmp(s.p, "<?xml", 5)) {
        const char *end = strstr(s.p, "?>");
        if (!end) return fail(&s, "unterminated <?xml declaration");
        advance(&s, (size_t)(end - s.p) + 2);
    }
    while (*s.p) {
        if (!strncmp(s.p, "<!--", 4)) {
            const char *end = strstr(s.p + 4, "-->");
            if (!end) return fail(&s, "unterminated comment");
            advance(&s, (size_t)(end - s.p) + 3);
        } else if (s.p[0] == '<' && (s.p[1] == '!' || s.p[1] == '?')) {
            return fail(&s, "DOCTYPE, CDATA or a processing instruction (not expected)");
        } else if (*s.p == '<') {
            if (read_tag(&s, stack, &depth, &roots)) return -1;
        } else if (!depth) {
            if (!is_space(*s.p)) return fail(&s, "text outside the root element");
            advance(&s, 1);
        } else if (*s.p == '&') {
            if (read_ref(&s)) return -1;
        } else if (*s.p == '>' && s.p > doc + 1 && s.p[-1] == ']' && s.p[-2] == ']') {
            return fail(&s, "']]>' in text");
        } else {
            advance(&s, 1);
        }
    }
    if (depth) return fail(&s, "end of file inside an open element");
    if (!roots) return fail(&s, "no root element");
    return 0;
}

int xml_count(const char *doc, const char *tag, const char *cls)
{
    char want[MAX_NAME + 16];
    const char *p = doc;
    int n = 0;
    snprintf(want, sizeof want, " class=\"%s\"", cls);
    while ((p = strchr(p, '<')) != NULL) {
        const char *end = strchr(p, '>'), *hit;
        size_t tl = tag ? strlen(tag) : 0;
        if (!end) break;
        if (p[1] != '/' && p[1] != '!' && p[1] != '?' && (!tag || (!strncmp(p + 1, tag, tl) &&
                                                                  (is_space(p[1 + tl]) || p[1 + tl] == '>' || p[1 + tl] == '/'))) &&
            (hit = strstr(p, want)) != NULL && hit < end)
            n++;
        p = end;
    }
    return n;
}
