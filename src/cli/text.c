/* text.c - the text helpers of text.h. */
#include "text.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WORD_MAX 64 /* longer words get no suggestion: no name is that long */

static int blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

char *text_trim(char *s)
{
    char *e;
    while (blank(*s)) s++;
    e = s + strlen(s);
    while (e > s && blank(e[-1])) *--e = '\0';
    return s;
}

int text_whole(const char *s, unsigned long long max, unsigned long long *out)
{
    char *end;
    unsigned long long v;
    if (s[0] < '0' || s[0] > '9') return -1; /* strtoull would take a sign or a space */
    errno = 0;
    v = strtoull(s, &end, 10);
    if (*end || errno == ERANGE || v > max) return -1;
    *out = v;
    return 0;
}

static char fold(char c) { return c >= 'A' && c <= 'Z' ? (char)(c - 'A' + 'a') : c; }

/* Levenshtein distance with letter case ignored; both strings at most WORD_MAX long. */
static int distance(const char *a, const char *b)
{
    int row[WORD_MAX + 1], i, j;
    const int na = (int)strlen(a), nb = (int)strlen(b);
    for (j = 0; j <= nb; j++) row[j] = j;
    for (i = 1; i <= na; i++) {
        int diag = row[0];
        row[0] = i;
        for (j = 1; j <= nb; j++) {
            const int up = row[j];
            int best = diag + (fold(a[i - 1]) != fold(b[j - 1]));
            if (up + 1 < best) best = up + 1;
            if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
            row[j] = best;
            diag = up;
        }
    }
    return row[nb];
}

/* How far apart the first differing characters are: among names at the same distance, "S2"
 * is a likelier slip for "S3" than "S1" is. */
static int gap(const char *a, const char *b)
{
    while (*a && fold(*a) == fold(*b)) a++, b++;
    return abs((unsigned char)fold(*a) - (unsigned char)fold(*b));
}

int text_suggest(const char *word, text_name_fn name, const void *ctx, int n, char *out,
                 size_t outlen)
{
    int best[3], found = 0, i, k, d_best;
    const int len = (int)strlen(word);
    if (outlen) out[0] = '\0';
    if (len == 0 || len > WORD_MAX) return 0;
    d_best = len; /* a name must share at least one letter's place */
    for (i = 0; i < n; i++) {
        const char *c = name(i, ctx);
        int d;
        if (!c || strlen(c) > WORD_MAX) continue;
        d = distance(word, c);
        if (3 * d > len + 2 || d >= d_best + (found > 0)) continue;
        if (d < d_best) found = 0, d_best = d;
        if (found < 3) best[found++] = i;
    }
    for (i = 1; i < found; i++) /* closest characters first; n is small */
        for (k = i; k > 0 && gap(word, name(best[k], ctx)) < gap(word, name(best[k - 1], ctx));
             k--) {
            const int t = best[k];
            best[k] = best[k - 1];
            best[k - 1] = t;
        }
    for (i = 0; i < found; i++) {
        const size_t used = strlen(out);
        snprintf(out + used, outlen - used, "%s'%s'", i ? " or " : "", name(best[i], ctx));
    }
    return found;
}
