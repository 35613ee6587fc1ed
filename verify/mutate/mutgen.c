/* mutgen.c - the mutant generator of `make mutate` (verify/mutate/mutate.sh): single-token
 * mutants of C sources, enumerated from a small tokenizer (no python, no parser library).
 *   mutgen list [-t HEADER]... FILE...   every mutant of FILEs, one a line: ID TAB change
 *   mutgen apply ID FILE                 FILE with mutant ID applied, on stdout
 *   mutgen order SEED                    stdin's lines in the order of a hash of SEED and their
 *                                        first field: a fixed permutation, so a sample is its head
 * An ID is FILE:LINE:COL:CODE (the token's position and what is done to it), so it names the
 * same mutant as long as the file is unchanged, and apply needs nothing but the file. Codes:
 *   operators   add sub mul div mod (the binary operator that replaces it), lt le gt ge eq ne,
 *               and or (&& ||), band bor bxor shl shr, inc dec (++ --), asg (compound '=' to
 *               the other one: += <-> -=, *= <-> /=), not (a '!' removed)
 *   constants   zero one (to 0 / to 1), plus minus (c+1, c-1), neg (-c), half (c*0.5, floats)
 *   indices     ip1 im1 ([e] -> [(e) + 1], [(e) - 1])
 *   statements  drop (an expression statement, assignments and calls included, removed)
 * Where: inside function bodies, initialisers and #define bodies; not in struct bodies, array
 * sizes of declarations, #if/#include lines, or a #define's name and parameters. A '*' or '&'
 * counts as binary only after an operand that is not a type name (the typedef names of the
 * -t headers and of FILE itself), so pointer declarations and casts are left alone. The
 * heuristics can still make a mutant that does not compile: mutate.sh reports it as stillborn. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_FILE (1L << 20)
#define MAX_TOK 200000
#define MAX_TYPES 4096
#define MAX_LINE 4096

enum { T_ID, T_NUM, T_STR, T_PUNCT };

typedef struct tok {
    int kind;
    long off, len;
    int line, col;
    int pp;        /* 0: code; 1: a #define body; 2: a #define's name or parameters */
} tok;

typedef struct src {
    const char *path;
    char *text;
    long size;
    tok *t;
    int n;
} src;

static char *types[MAX_TYPES];
static int n_types;

static void die(const char *msg, const char *arg)
{
    fprintf(stderr, "mutgen: %s%s%s\n", msg, arg ? ": " : "", arg ? arg : "");
    exit(2);
}

static int is_idc(int c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}
static int is_digit(int c) { return c >= '0' && c <= '9'; }

static int tok_is(const src *s, int i, const char *word)
{
    size_t n = strlen(word);
    return i >= 0 && i < s->n && (size_t)s->t[i].len == n && !memcmp(s->text + s->t[i].off, word, n);
}

static const char *puncts[] = {"<<=", ">>=", "...", "->", "++", "--", "<<", ">>", "<=", ">=",
                               "==", "!=", "&&", "||", "+=", "-=", "*=", "/=", "%=", "&=",
                               "^=", "|=", "##", NULL};

static void push(src *s, int kind, long off, long len, int line, int col, int pp)
{
    if (s->n >= MAX_TOK) die("too many tokens", s->path);
    s->t[s->n].kind = kind;
    s->t[s->n].off = off;
    s->t[s->n].len = len;
    s->t[s->n].line = line;
    s->t[s->n].col = col;
    s->t[s->n].pp = pp;
    s->n++;
}

static void load(src *s, const char *path)
{
    FILE *f = fopen(path, "rb");
    long i = 0, line_start = 0;
    int line = 1, at_bol = 1, pp = 0, pp_words = 0, pp_paren = 0;
    char *p;
    if (!f) die("cannot open", path);
    s->path = path;
    s->text = malloc(MAX_FILE + 1);
    s->t = malloc(sizeof(tok) * MAX_TOK);
    if (!s->text || !s->t) die("out of memory", NULL);
    s->size = (long)fread(s->text, 1, MAX_FILE, f);
    if (s->size >= MAX_FILE) die("file too large", path);
    fclose(f);
    s->text[s->size] = '\0';
    s->n = 0;
    p = s->text;
#define NL() (line++, line_start = i + 1)
    while (i < s->size) {
        const int c = p[i];
        const int col = (int)(i - line_start) + 1;
        if (c == '\n') {
            if (!(i > 0 && p[i - 1] == '\\')) { pp = 0; at_bol = 1; }
            NL();
            i++;
            continue;
        }
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v' || c == '\\') { i++; continue; }
        if (c == '/' && p[i + 1] == '*') {
            i += 2;
            while (i < s->size && !(p[i] == '*' && p[i + 1] == '/')) { if (p[i] == '\n') NL(); i++; }
            i += 2;
            continue;
        }
        if (c == '/' && p[i + 1] == '/') { while (i < s->size && p[i] != '\n') i++; continue; }
        if (c == '#' && at_bol) {
            long j = i + 1, w;
            while (p[j] == ' ' || p[j] == '\t') j++;
            w = j;
            while (is_idc(p[j])) j++;
            at_bol = 0;
            if (j - w == 6 && !memcmp(p + w, "define", 6)) {
                pp = 1; pp_words = 0; pp_paren = 0;
                i = j;
            } else { /* any other directive: skip its logical line */
                while (i < s->size && !(p[i] == '\n' && p[i - 1] != '\\')) { if (p[i] == '\n') NL(); i++; }
            }
            continue;
        }
        at_bol = 0;
        {
            long j = i;
            int kind, mark = pp ? 1 : 0;
            if (is_idc(c) && !is_digit(c)) {
                while (is_idc(p[j])) j++;
                kind = T_ID;
            } else if (is_digit(c) || (c == '.' && is_digit(p[i + 1]))) {
                while (is_idc(p[j]) || p[j] == '.' ||
                       ((p[j] == '+' || p[j] == '-') && strchr("eEpP", p[j - 1]) &&
                        !(p[i] == '0' && (p[i + 1] == 'x' || p[i + 1] == 'X') && strchr("eE", p[j - 1]))))
                    j++;
                kind = T_NUM;
            } else if (c == '"' || c == '\'') {
                j++;
                while (j < s->size && p[j] != c) { if (p[j] == '\\') j++; j++; }
                j++;
                kind = T_STR;
            } else {
                int k;
                kind = T_PUNCT;
                j = i + 1;
                for (k = 0; puncts[k]; k++) {
                    size_t n = strlen(puncts[k]);
                    if (!strncmp(p + i, puncts[k], n)) { j = i + (long)n; break; }
                }
            }
            if (pp) { /* the macro's name, and its parameter list if one follows at once */
                if (pp_words == 0) { mark = 2; pp_words = 1; if (p[j] == '(') pp_paren = 1; }
                else if (pp_paren) { mark = 2; if (c == ')') pp_paren = 0; }
            }
            push(s, kind, i, j - i, line, col, mark);
            i = j;
        }
    }
#undef NL
}

static int is_type(const src *s, int i)
{
    static const char *kw[] = {"void", "char", "short", "int", "long", "float", "double", "signed",
                               "unsigned", "_Bool", "const", "volatile", "static", "extern",
                               "register", "struct", "union", "enum", "inline", "restrict",
                               "typedef", "size_t", NULL};
    int k;
    if (i < 0 || i >= s->n || s->t[i].kind != T_ID) return 0;
    for (k = 0; kw[k]; k++) if (tok_is(s, i, kw[k])) return 1;
    for (k = 0; k < n_types; k++) if (tok_is(s, i, types[k])) return 1;
    if (s->t[i].len > 2 && !memcmp(s->text + s->t[i].off + s->t[i].len - 2, "_t", 2)) return 1;
    return 0;
}

static int is_keyword(const src *s, int i)
{
    static const char *kw[] = {"if", "else", "for", "while", "do", "switch", "case", "default",
                               "return", "break", "continue", "goto", "sizeof", NULL};
    int k;
    for (k = 0; kw[k]; k++) if (tok_is(s, i, kw[k])) return 1;
    return 0;
}

/* Collect typedef names: the last identifier before the ';' that ends a typedef. */
static void collect_types(const src *s)
{
    int i, depth = 0;
    for (i = 0; i < s->n; i++) {
        if (!tok_is(s, i, "typedef") || s->t[i].pp) continue;
        {
            int j, last = -1;
            for (j = i + 1; j < s->n; j++) {
                if (tok_is(s, j, "{") || tok_is(s, j, "(")) depth++;
                else if (tok_is(s, j, "}") || tok_is(s, j, ")")) depth--;
                else if (depth == 0 && tok_is(s, j, ";")) break;
                else if (depth == 0 && s->t[j].kind == T_ID) last = j;
            }
            if (last >= 0 && n_types < MAX_TYPES) {
                char *name = malloc((size_t)s->t[last].len + 1);
                if (!name) die("out of memory", NULL);
                memcpy(name, s->text + s->t[last].off, (size_t)s->t[last].len);
                name[s->t[last].len] = '\0';
                types[n_types++] = name;
            }
            i = j;
        }
    }
}

/* The operand-ish token before i: an identifier that is no type or keyword, a number, ')' or ']'. */
static int after_operand(const src *s, int i)
{
    if (i <= 0) return 0;
    i--;
    if (s->t[i].kind == T_NUM || s->t[i].kind == T_STR) return 1;
    if (s->t[i].kind == T_ID) return !is_type(s, i) && !is_keyword(s, i);
    if (tok_is(s, i, ")")) { /* not the end of an if/while/for/switch header or of a cast */
        int depth = 0, j, cast = 1;
        for (j = i; j >= 0; j--) {
            if (tok_is(s, j, ")")) depth++;
            else if (tok_is(s, j, "(") && --depth == 0) break;
            else if (!is_type(s, j) && !tok_is(s, j, "*")) cast = 0;
        }
        if (j < 0 || cast) return 0;
        return !(tok_is(s, j - 1, "if") || tok_is(s, j - 1, "while") || tok_is(s, j - 1, "for") ||
                 tok_is(s, j - 1, "switch"));
    }
    return tok_is(s, i, "]");
}

/* The index of the token closing the bracket or paren opened at i. */
static int matching(const src *s, int i)
{
    int depth = 0, j;
    for (j = i; j < s->n; j++) {
        if (tok_is(s, j, "(") || tok_is(s, j, "[") || tok_is(s, j, "{")) depth++;
        else if (tok_is(s, j, ")") || tok_is(s, j, "]") || tok_is(s, j, "}")) {
            if (--depth == 0) return j;
        }
    }
    return -1;
}

/* The ';' that ends the statement starting at i (paren depth 0), or -1. */
static int statement_end(const src *s, int i)
{
    int depth = 0, j;
    for (j = i; j < s->n; j++) {
        if (tok_is(s, j, "(") || tok_is(s, j, "[") || tok_is(s, j, "{")) depth++;
        else if (tok_is(s, j, ")") || tok_is(s, j, "]") || tok_is(s, j, "}")) {
            if (--depth < 0) return -1;
        } else if (depth == 0 && tok_is(s, j, ";")) return j;
    }
    return -1;
}

typedef struct mutant {
    int tok;
    const char *code;
    char repl[MAX_LINE]; /* the replacement of the token (or of the span, for ip1/im1/drop) */
    int end;             /* last token replaced */
} mutant;

static int emit_mode; /* 0: list; 1: find and apply */
static const char *want_code;
static int want_line, want_col;
static int applied;

static void text_of(const src *s, int a, int b, char *out, size_t cap, int oneline)
{
    long from = s->t[a].off, to = s->t[b].off + s->t[b].len, k;
    size_t n = 0;
    for (k = from; k < to && n + 1 < cap; k++) {
        char c = s->text[k];
        if (oneline && (c == '\n' || c == '\t')) c = ' ';
        if (oneline && c == ' ' && n > 0 && out[n - 1] == ' ') continue;
        out[n++] = c;
    }
    out[n] = '\0';
}

static void emit(const src *s, const mutant *m)
{
    char orig[MAX_LINE], shown[96];
    const tok *t = &s->t[m->tok];
    text_of(s, m->tok, m->end, orig, sizeof orig, 1);
    if (emit_mode == 0) {
        size_t n = strlen(orig);
        if (n > 60) { memcpy(shown, orig, 57); strcpy(shown + 57, "..."); }
        else strcpy(shown, orig);
        if (!strcmp(m->code, "drop"))
            printf("%s:%d:%d:%s\tdrop '%s'\n", s->path, t->line, t->col, m->code, shown);
        else
            printf("%s:%d:%d:%s\t'%s' -> '%s'\n", s->path, t->line, t->col, m->code, shown, m->repl);
        return;
    }
    if (t->line != want_line || t->col != want_col || strcmp(m->code, want_code)) return;
    {
        long a = t->off, b = s->t[m->end].off + s->t[m->end].len, k;
        fwrite(s->text, 1, (size_t)a, stdout);
        fputs(m->repl, stdout);
        for (k = a; k < b; k++) if (s->text[k] == '\n') putchar('\n'); /* keep line numbers */
        fwrite(s->text + b, 1, (size_t)(s->size - b), stdout);
        applied = 1;
    }
}

static void mut(const src *s, int i, const char *code, const char *repl)
{
    mutant m;
    m.tok = i;
    m.end = i;
    m.code = code;
    snprintf(m.repl, sizeof m.repl, "%s", repl);
    emit(s, &m);
}

static void operator_mutants(const src *s, int i)
{
    static const struct { const char *op, *code, *to; int binary; } table[] = {
        {"+", "sub", "-", 0}, {"-", "add", "+", 0}, {"*", "div", "/", 1}, {"/", "mul", "*", 0},
        {"%", "div", "/", 0}, {"<", "le", "<=", 0}, {"<", "ge", ">=", 0}, {"<=", "lt", "<", 0},
        {"<=", "gt", ">", 0}, {">", "ge", ">=", 0}, {">", "le", "<=", 0}, {">=", "gt", ">", 0},
        {">=", "lt", "<", 0}, {"==", "ne", "!=", 0}, {"!=", "eq", "==", 0}, {"&&", "or", "||", 0},
        {"||", "and", "&&", 0}, {"&", "bor", "|", 1}, {"|", "band", "&", 0}, {"^", "bor", "|", 0},
        {"<<", "shr", ">>", 0}, {">>", "shl", "<<", 0}, {"++", "dec", "--", 0},
        {"--", "inc", "++", 0}, {"+=", "asg", "-=", 0}, {"-=", "asg", "+=", 0},
        {"*=", "asg", "/=", 0}, {"/=", "asg", "*=", 0}, {"&=", "asg", "|=", 0},
        {"|=", "asg", "&=", 0}, {"^=", "asg", "|=", 0}, {"!", "not", "", 0}, {NULL, NULL, NULL, 0}};
    int k;
    if (s->t[i].kind != T_PUNCT) return;
    for (k = 0; table[k].op; k++) {
        if (!tok_is(s, i, table[k].op)) continue;
        if (table[k].binary && !after_operand(s, i)) continue;
        mut(s, i, table[k].code, table[k].to);
    }
}

static void constant_mutants(const src *s, int i)
{
    char num[128], buf[MAX_LINE];
    const tok *t = &s->t[i];
    int is_float = 0, is_hex;
    long k;
    double v;
    if (t->kind != T_NUM || t->len >= (long)sizeof num) return;
    memcpy(num, s->text + t->off, (size_t)t->len);
    num[t->len] = '\0';
    is_hex = num[0] == '0' && (num[1] == 'x' || num[1] == 'X');
    for (k = 0; num[k]; k++)
        if (num[k] == '.' || (!is_hex && (num[k] == 'e' || num[k] == 'E')) || num[k] == 'p' ||
            num[k] == 'P')
            is_float = 1;
    v = strtod(num, NULL);
    if (is_float) {
        if (v == 0.0) { mut(s, i, "one", "1.0"); return; }
        if (v == 1.0) mut(s, i, "zero", "0.0");
        snprintf(buf, sizeof buf, "(%s + 1.0)", num); mut(s, i, "plus", buf);
        snprintf(buf, sizeof buf, "(-%s)", num); mut(s, i, "neg", buf);
        snprintf(buf, sizeof buf, "(%s * 0.5)", num); mut(s, i, "half", buf);
        return;
    }
    {
        const unsigned long long u = strtoull(num, NULL, 0);
        const char *suffix = num;
        while (*suffix && (is_hex ? strchr("0123456789abcdefABCDEFxX", *suffix) != NULL : is_digit(*suffix))) suffix++;
        if (u == 0) { snprintf(buf, sizeof buf, "1%s", suffix); mut(s, i, "one", buf); return; }
        if (u == 1) { snprintf(buf, sizeof buf, "0%s", suffix); mut(s, i, "zero", buf); }
        snprintf(buf, sizeof buf, "(%s + 1)", num); mut(s, i, "plus", buf);
        if (u >= 2) { snprintf(buf, sizeof buf, "(%s - 1)", num); mut(s, i, "minus", buf); }
        snprintf(buf, sizeof buf, "(-%s)", num); mut(s, i, "neg", buf);
    }
}

static void index_mutants(const src *s, int i)
{
    char inner[MAX_LINE / 2];
    mutant m;
    const int close = matching(s, i);
    if (close <= i + 1 || !after_operand(s, i)) return;
    text_of(s, i + 1, close - 1, inner, sizeof inner, 0);
    m.tok = i;
    m.end = close;
    m.code = "ip1";
    snprintf(m.repl, sizeof m.repl, "[(%s) + 1]", inner);
    emit(s, &m);
    m.code = "im1";
    snprintf(m.repl, sizeof m.repl, "[(%s) - 1]", inner);
    emit(s, &m);
}

static void drop_mutant(const src *s, int i)
{
    mutant m;
    const int end = statement_end(s, i);
    if (end < 0 || end == i) return;
    if (s->t[i].kind == T_ID && tok_is(s, i + 1, ":")) return; /* a label */
    if (is_keyword(s, i) || is_type(s, i) || tok_is(s, i, "{") || tok_is(s, i, ";")) return;
    if (tok_is(s, i, "(") && tok_is(s, i + 1, "void") && tok_is(s, i + 2, ")")) return; /* (void)x; */
    m.tok = i;
    m.end = end;
    m.code = "drop";
    strcpy(m.repl, ";");
    emit(s, &m);
}

/* Walk the tokens with the context the rules need: brace kinds, statement starts, declarations. */
static void walk(const src *s)
{
    char brace[512]; /* F function body / block, I initialiser, S struct or enum body */
    int depth = 0, i;
    int stmt_start = 0, in_decl = 0, decl_init = 0, decl_paren = 0, bracket_decl = 0;
    int hdr_depth[64], n_hdr = 0, paren = 0, pending_hdr = 0, after_case = 0;
    for (i = 0; i < s->n; i++) {
        const tok *t = &s->t[i];
        const char top = depth > 0 ? brace[depth - 1] : 0;
        int in_code;
        if (t->pp == 2) continue;
        if (t->pp == 1) { /* a #define body: operators and constants, never statements */
            operator_mutants(s, i);
            constant_mutants(s, i);
            continue;
        }
        in_code = top == 'F' || top == 'I';
        if (top == 'F' && stmt_start) {
            stmt_start = 0;
            drop_mutant(s, i);
            in_decl = is_type(s, i) && !(tok_is(s, i + 1, "(")) ;
            decl_init = 0;
            decl_paren = paren;
        }
        if (tok_is(s, i, "{")) {
            char kind;
            if (tok_is(s, i - 1, "=") || (top == 'I' && (tok_is(s, i - 1, ",") || tok_is(s, i - 1, "{"))))
                kind = 'I';
            else if (top == 'F') kind = 'F';
            else if (depth == 0 && tok_is(s, i - 1, ")")) kind = 'F';
            else kind = 'S';
            if (depth < (int)sizeof brace) brace[depth] = kind;
            depth++;
            if (kind == 'F') { stmt_start = 1; in_decl = 0; }
            continue;
        }
        if (tok_is(s, i, "}")) {
            if (depth > 0) depth--;
            if (depth > 0 && brace[depth - 1] == 'F' && top == 'F') stmt_start = 1;
            if (top == 'I' || top == 'S') continue;
            continue;
        }
        if (!in_code) {
            /* file scope or struct body: only initialisers are mutated (entered at '{' above) */
            if (depth == 0 && tok_is(s, i, "=")) {
                /* a scalar initialiser at file scope: mutate up to the ';' */
                int j = i + 1;
                while (j < s->n && !tok_is(s, j, ";") && !tok_is(s, j, "{")) {
                    if (!s->t[j].pp) { operator_mutants(s, j); constant_mutants(s, j); }
                    j++;
                }
                if (j < s->n && tok_is(s, j, ";")) i = j;
            }
            continue;
        }
        if (top == 'I') {
            operator_mutants(s, i);
            constant_mutants(s, i);
            continue;
        }
        /* inside a function body */
        if (tok_is(s, i, "if") || tok_is(s, i, "for") || tok_is(s, i, "while") || tok_is(s, i, "switch"))
            pending_hdr = 1;
        if (tok_is(s, i, "(")) {
            if (pending_hdr && n_hdr < 64) { hdr_depth[n_hdr++] = paren; pending_hdr = 0; }
            paren++;
        } else if (tok_is(s, i, ")")) {
            paren--;
            if (n_hdr > 0 && hdr_depth[n_hdr - 1] == paren) { n_hdr--; stmt_start = !tok_is(s, i + 1, "{"); }
        } else if (tok_is(s, i, ";") && n_hdr == 0) {
            stmt_start = 1;
            in_decl = 0;
        } else if (tok_is(s, i, "else") || tok_is(s, i, "do")) {
            stmt_start = !tok_is(s, i + 1, "{");
        } else if (tok_is(s, i, "case") || tok_is(s, i, "default")) {
            after_case = 1;
        } else if (tok_is(s, i, ":") && after_case) {
            after_case = 0;
            stmt_start = 1;
        } else if (t->kind == T_ID && tok_is(s, i + 1, ":") && !after_case && tok_is(s, i - 1, ";")) {
            stmt_start = 0; /* a label: the statement starts after its ':' */
        }
        if (in_decl) {
            if (paren == decl_paren && tok_is(s, i, "=")) decl_init = 1;
            else if (paren == decl_paren && tok_is(s, i, ",")) decl_init = 0;
            if (!decl_init) {
                /* a declarator: its array sizes are no expressions to mutate */
                if (tok_is(s, i, "[")) bracket_decl++;
                else if (tok_is(s, i, "]") && bracket_decl > 0) bracket_decl--;
                continue;
            }
        }
        if (bracket_decl) continue;
        operator_mutants(s, i);
        constant_mutants(s, i);
        if (tok_is(s, i, "[")) index_mutants(s, i);
    }
}

static int cmp_hashed(const void *a, const void *b)
{
    const uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

static int order(const char *seed)
{
    static char line[MAX_LINE];
    char **lines = NULL;
    uint64_t *keys = NULL; /* pairs: hash, index */
    size_t n = 0, cap = 0, i;
    while (fgets(line, sizeof line, stdin)) {
        uint64_t h = 0xcbf29ce484222325ull;
        const char *c;
        if (n == cap) {
            cap = cap ? 2 * cap : 1024;
            lines = realloc(lines, cap * sizeof *lines);
            keys = realloc(keys, 2 * cap * sizeof *keys);
            if (!lines || !keys) die("out of memory", NULL);
        }
        lines[n] = malloc(strlen(line) + 1);
        if (!lines[n]) die("out of memory", NULL);
        strcpy(lines[n], line);
        for (c = seed; *c; c++) h = (h ^ (unsigned char)*c) * 0x100000001b3ull;
        h = (h ^ '\n') * 0x100000001b3ull;
        for (c = line; *c && *c != '\t' && *c != '\n'; c++) h = (h ^ (unsigned char)*c) * 0x100000001b3ull;
        keys[2 * n] = h;
        keys[2 * n + 1] = n;
        n++;
    }
    if (n) qsort(keys, n, 2 * sizeof *keys, cmp_hashed);
    for (i = 0; i < n; i++) fputs(lines[keys[2 * i + 1]], stdout);
    return 0;
}

int main(int argc, char **argv)
{
    int a;
    static src s;
    if (argc >= 3 && !strcmp(argv[1], "order")) return order(argv[2]);
    if (argc >= 4 && !strcmp(argv[1], "apply")) {
        /* ID = FILE:LINE:COL:CODE, FILE may itself hold no ':' */
        char id[MAX_LINE], *p;
        for (a = 2; a + 3 < argc + 1 && !strcmp(argv[a], "-t"); a += 2) {
            load(&s, argv[a + 1]);
            collect_types(&s);
            free(s.text);
            free(s.t);
        }
        if (a + 2 != argc) die("usage: mutgen apply [-t HEADER]... ID FILE", NULL);
        snprintf(id, sizeof id, "%s", argv[a]);
        p = strrchr(id, ':');
        if (!p) die("bad mutant id", argv[a]);
        *p = '\0';
        want_code = p + 1;
        p = strrchr(id, ':');
        if (!p) die("bad mutant id", argv[a]);
        *p = '\0';
        want_col = atoi(p + 1);
        p = strrchr(id, ':');
        if (!p) die("bad mutant id", argv[a]);
        want_line = atoi(p + 1);
        emit_mode = 1;
        load(&s, argv[a + 1]);
        collect_types(&s);
        walk(&s);
        if (!applied) die("no such mutant", argv[a]);
        return 0;
    }
    if (argc >= 3 && !strcmp(argv[1], "list")) {
        for (a = 2; a + 1 < argc && !strcmp(argv[a], "-t"); a += 2) {
            load(&s, argv[a + 1]);
            collect_types(&s);
            free(s.text);
            free(s.t);
        }
        for (; a < argc; a++) {
            load(&s, argv[a]);
            collect_types(&s);
            walk(&s);
            free(s.text);
            free(s.t);
        }
        return 0;
    }
    fputs("usage: mutgen list [-t HEADER]... FILE... | mutgen apply ID FILE | mutgen order SEED\n", stderr);
    return 2;
}
