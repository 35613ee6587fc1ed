/* text.h - small text helpers the CLI's readers share: trimming white space, whole numbers
 * without sign or junk, and the names of a list nearest to a misspelt one (for the "did you
 * mean" of a message). */
#ifndef CF_TEXT_H
#define CF_TEXT_H

#include <stddef.h>

/* Strip leading and trailing spaces, tabs, CR, LF, FF and VT in place (CR included, for files
 * written on Windows); returns the first kept character. */
char *text_trim(char *s);

/* s as a whole decimal number in [0, max]: digits only (no sign, no space, no junk after).
 * 0, or -1 with *out untouched. */
int text_whole(const char *s, unsigned long long max, unsigned long long *out);

/* The names nearest to `word` in edit distance, letter case ignored: "'S2' or 'S1'" into out
 * (at most three, the closest characters first), or "" when no name is near enough for a
 * misspelling (more than a third of the word's letters changed). name(i, ctx) gives name i of
 * n. Returns the number of names written. */
typedef const char *(*text_name_fn)(int i, const void *ctx);
int text_suggest(const char *word, text_name_fn name, const void *ctx, int n, char *out,
                 size_t outlen);

#endif
