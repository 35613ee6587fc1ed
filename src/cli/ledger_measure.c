/* ledger_measure.c - the numbers of every claim (paper_measured) from the runs make paper wrote
 * (ledger.h gives the layout). What each number means is stated in paper.h. */
#define _POSIX_C_SOURCE 200809L
#include "ledger.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "csv.h"
#include "film_data.h"

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static void note_missing(char *missing, size_t n, const char *what)
{
    const size_t used = strlen(missing);
    snprintf(missing + used, n - used, "%s%s", used ? "; " : "", what);
}

static unsigned outcome_bits(const char *status, const char *outcome)
{
    if (strcmp(status, "ok")) return PHASE_NONE;
    if (!strcmp(outcome, cf_outcome_name(CF_OUTCOME_PEEL))) return PAPER_PEEL;
    if (!strcmp(outcome, cf_outcome_name(CF_OUTCOME_CRACK))) return PAPER_CRACK;
    if (!strcmp(outcome, cf_outcome_name(CF_OUTCOME_BOTH))) return PAPER_BOTH;
    return PHASE_NONE;
}

/* One row of a sweep's results.csv, with the keys the ledger reads (a key that is not a column
 * takes the value the caller gives). */
typedef struct sweep_row {
    double S2, vth;
    long td;
    unsigned outcome;
    double t_crack, t_peel;
    long cracks_top, cracks_through, pieces;
    char hash[32];
} sweep_row;

typedef int (*sweep_row_fn)(void *ctx, const sweep_row *row, char *err, size_t errlen);

static int col_key(const csv_reader *r, const char *name, int status)
{
    const int c = csv_column(r, name, 1);
    return c >= 0 && c < status ? c : -1;
}

static int read_sweep(const char *path, double S2_default, long td_default, sweep_row_fn fn,
                      void *ctx, char *err, size_t errlen)
{
    static csv_reader r; /* static: 13 KB of buffers; the ledger is single-threaded */
    int status, outcome, tc, tp, top, through, pieces, hash, cS2, ctd, cvth, got, rc = -1;
    sweep_row row;
    if (csv_open(&r, path, NULL, err, errlen)) return -1;
    if (csv_column_need(&r, "status", 1, &status, err, errlen) ||
        csv_column_need(&r, "outcome", status + 1, &outcome, err, errlen) ||
        csv_column_need(&r, "t_crack", status + 1, &tc, err, errlen) ||
        csv_column_need(&r, "t_peel", status + 1, &tp, err, errlen) ||
        csv_column_need(&r, "cracks_top", status + 1, &top, err, errlen) ||
        csv_column_need(&r, "cracks_through", status + 1, &through, err, errlen) ||
        csv_column_need(&r, "pieces", status + 1, &pieces, err, errlen) ||
        csv_column_need(&r, "hash", status + 1, &hash, err, errlen))
        goto done;
    cS2 = col_key(&r, "S2", status);
    ctd = col_key(&r, "td", status);
    cvth = col_key(&r, "vth", status);
    while ((got = csv_next(&r, err, errlen)) > 0) {
        const int ok = !strcmp(csv_text(&r, status), "ok");
        memset(&row, 0, sizeof row);
        row.S2 = S2_default;
        row.td = td_default;
        row.vth = HUGE_VAL;
        if ((cS2 >= 0 && csv_double(&r, cS2, &row.S2, err, errlen)) ||
            (ctd >= 0 && csv_long(&r, ctd, 1, 100000, &row.td, err, errlen)))
            goto done;
        if (cvth >= 0) {
            const char *v = csv_text(&r, cvth);
            if (!strcmp(v, "inf")) row.vth = HUGE_VAL;
            else if (csv_double(&r, cvth, &row.vth, err, errlen)) goto done;
        }
        row.outcome = outcome_bits(csv_text(&r, status), csv_text(&r, outcome));
        if (ok && (csv_double(&r, tc, &row.t_crack, err, errlen) ||
                   csv_double(&r, tp, &row.t_peel, err, errlen) ||
                   csv_long(&r, top, 0, 1000000000L, &row.cracks_top, err, errlen) ||
                   csv_long(&r, through, 0, 1000000000L, &row.cracks_through, err, errlen) ||
                   csv_long(&r, pieces, 0, 1000000000L, &row.pieces, err, errlen)))
            goto done;
        snprintf(row.hash, sizeof row.hash, "%s", csv_text(&r, hash));
        if (fn(ctx, &row, err, errlen)) goto done;
    }
    if (got == 0) rc = 0;
done:
    csv_close(&r);
    return rc;
}

static int slip_index(double vth) { return vth > 1e300 ? 1 : 0; }

/* ---- Fig. 2 ---- */

static int phase_columns_row(void *ctx, const sweep_row *row, char *err, size_t errlen)
{
    ledger_data *d = (ledger_data *)ctx;
    int c;
    (void)err, (void)errlen;
    for (c = 0; c < d->phase.ntd && d->phase.td[c] != row->td; c++) {}
    if (c == d->phase.ntd && d->phase.ntd < PHASE_MAX_TD) { /* keep the columns increasing */
        for (c = d->phase.ntd; c > 0 && d->phase.td[c - 1] > row->td; c--)
            d->phase.td[c] = d->phase.td[c - 1];
        d->phase.td[c] = (int)row->td;
        d->phase.ntd++;
    }
    return 0;
}

static int phase_cell_row(void *ctx, const sweep_row *row, char *err, size_t errlen)
{
    ledger_data *d = (ledger_data *)ctx;
    if (phase_add(&d->phase, slip_index(row->vth), row->S2, (int)row->td, row->outcome)) {
        snprintf(err, errlen, "more than %d values of S2 in the phase diagram", PHASE_MAX_S2);
        return -1;
    }
    return 0;
}

static void measure_phase(ledger_data *d)
{
    paper_measured *m = &d->m;
    int s, r, c;
    double b;
    for (s = 0; s < PHASE_SLIPS; s++) {
        for (c = 0; c < d->phase.ntd; c++) {
            m->phase_columns++;
            m->phase_bounded += phase_boundary(&d->phase, s, c, &b);
            for (r = 0; r < d->phase.nS2; r++) {
                const unsigned o = d->phase.cell[s][r][c];
                m->phase_peel += o == PAPER_PEEL;
                m->phase_crack += o == PAPER_CRACK;
                m->phase_both += o == PAPER_BOTH;
            }
        }
        for (r = 0; r < d->phase.nS2; r++) {
            phase_walk w;
            phase_walk_row(&d->phase, s, r, &w);
            m->td_rows_single += w.steps == 1 && !w.reversals;
            m->td_rows_changing += w.steps + w.reversals > 0;
        }
    }
}

/* ---- Fig. 4 and the crack time ---- */

static int tp_row(void *ctx, const sweep_row *row, char *err, size_t errlen)
{
    ledger_data *d = (ledger_data *)ctx;
    int k, i;
    for (k = 0; k < PAPER_TP_TDS && paper_tp_td[k] != row->td; k++) {}
    if (k == PAPER_TP_TDS) return 0;
    if (d->tp_n[k] == LEDGER_MAX_POINTS) {
        snprintf(err, errlen, "more than %d S2 values at t_d = %ld", LEDGER_MAX_POINTS, row->td);
        return -1;
    }
    for (i = d->tp_n[k]; i > 0 && d->tp[k][i - 1].S2 > row->S2; i--) d->tp[k][i] = d->tp[k][i - 1];
    d->tp[k][i].S2 = row->S2;
    d->tp[k][i].outcome = row->outcome;
    d->tp[k][i].t_peel = row->t_peel;
    d->tp[k][i].t_crack = row->t_crack;
    d->tp_n[k]++;
    return 0;
}

static int peels_first(unsigned o) { return o == PAPER_PEEL || o == PAPER_BOTH; }

static void measure_tp(ledger_data *d)
{
    paper_measured *m = &d->m;
    double x[LEDGER_MAX_POINTS], y[LEDGER_MAX_POINTS];
    int k, i, j;
    for (k = 0; k < PAPER_TP_TDS; k++) {
        int n = 0;
        for (i = 0; i < d->tp_n[k]; i++)
            if (peels_first(d->tp[k][i].outcome)) {
                x[n] = d->tp[k][i].S2;
                y[n] = d->tp[k][i].t_peel;
                if (n) {
                    m->tp_steps[k]++;
                    m->tp_rising[k] += y[n] >= y[n - 1];
                }
                n++;
            }
        m->tp_points[k] = n;
        if (n) m->tp_first[k] = y[0], m->tp_last[k] = y[n - 1];
        paper_fit_quadratic(x, y, n, &d->fit[k]);
        m->fit[k].n = d->fit[k].n;
        m->fit[k].ok = d->fit[k].ok;
        m->fit[k].rms = d->fit[k].rms;
        m->fit[k].r2 = d->fit[k].r2;
        for (j = 0; j < 3; j++) m->fit[k].coef[j] = d->fit[k].coef[j], m->fit[k].se[j] = d->fit[k].se[j];
    }
    for (i = 0; i < d->tp_n[0]; i++)
        for (j = 0; j < d->tp_n[1]; j++)
            if (d->tp[0][i].S2 == d->tp[1][j].S2 && peels_first(d->tp[0][i].outcome) &&
                peels_first(d->tp[1][j].outcome)) {
                m->tp_common++;
                m->tp_above += d->tp[1][j].t_peel > d->tp[0][i].t_peel;
            }
    for (i = 0; i < d->tp_n[0]; i++) {
        const ledger_point *p = &d->tp[0][i];
        if (p->outcome != PAPER_CRACK || p->S2 > 0.2) continue;
        if (!m->tc_points || p->t_crack < m->tc_min) m->tc_min = p->t_crack;
        if (!m->tc_points || p->t_crack > m->tc_max) m->tc_max = p->t_crack;
        if (!m->tc_points) m->tc_S2_low = p->S2;
        m->tc_S2_high = p->S2;
        m->tc_mean += p->t_crack;
        m->tc_points++;
    }
    if (m->tc_points) m->tc_mean /= m->tc_points;
}

/* ---- Beyond S2 = 0.5 ---- */

typedef struct sat_ctx {
    paper_measured *m;
    sweep_row first;
} sat_ctx;

static int sat_row(void *ctx, const sweep_row *row, char *err, size_t errlen)
{
    sat_ctx *s = (sat_ctx *)ctx;
    (void)err, (void)errlen;
    if (row->S2 < 0.5) return 0;
    if (!s->m->sat_runs++) {
        s->first = *row;
        s->m->sat_same_counts = s->m->sat_same_state = row->outcome != PHASE_NONE;
        return 0;
    }
    s->m->sat_same_counts &= row->outcome != PHASE_NONE &&
                             row->cracks_top == s->first.cracks_top &&
                             row->cracks_through == s->first.cracks_through &&
                             row->pieces == s->first.pieces;
    s->m->sat_same_state &= s->m->sat_same_counts && !strcmp(row->hash, s->first.hash);
    return 0;
}

/* ---- Single runs: summaries and films ---- */

/* The value of `key: value` in a run's summary.txt into out; 0, or -1 when absent. */
static int summary_get(const char *path, const char *key, char *out, size_t n)
{
    char line[8192];
    const size_t k = strlen(key);
    FILE *f = fopen(path, "r");
    int found = -1;
    if (!f) return -1;
    while (fgets(line, sizeof line, f))
        if (!strncmp(line, key, k) && line[k] == ':') {
            char *v = line + k + 1, *end;
            while (*v == ' ') v++;
            end = v + strlen(v);
            while (end > v && (end[-1] == '\n' || end[-1] == '\r')) *--end = '\0';
            snprintf(out, n, "%s", v);
            found = 0;
            break;
        }
    fclose(f);
    return found;
}

static long summary_long(const char *path, const char *key)
{
    char v[64];
    return summary_get(path, key, v, sizeof v) ? -1 : strtol(v, NULL, 10);
}

static unsigned summary_outcome(const char *path)
{
    char st[64], o[64];
    if (summary_get(path, "status", st, sizeof st) || summary_get(path, "outcome", o, sizeof o))
        return PHASE_NONE;
    return outcome_bits(st, o);
}

static void run_path(char *out, size_t n, const ledger_data *d, const char *run, const char *file)
{
    snprintf(out, n, "%s/runs/%s/%s", d->dir, run, file);
}

static double widest_substrate_gap(const film_data *f)
{
    double g = 0;
    int i;
    for (i = 0; i + 1 < f->L; i++)
        if (f->x[i + 1] - f->x[i] - 1 > g) g = f->x[i + 1] - f->x[i] - 1;
    return g;
}

static int load_film(const ledger_data *d, const char *run, film_data *f, char *err, size_t errlen)
{
    char dir[LEDGER_PATH + 64];
    snprintf(dir, sizeof dir, "%s/runs/%s", d->dir, run);
    return film_load_dir(f, dir, err, errlen);
}

static int measure_stages(ledger_data *d, char *missing, size_t mn, char *err, size_t errlen)
{
    paper_measured *m = &d->m;
    char p[LEDGER_PATH + 128], q[LEDGER_PATH + 128];
    film_data f;
    int i;
    run_path(p, sizeof p, d, "stages_crack_first", "summary.txt");
    run_path(q, sizeof q, d, "stages_crack", "summary.txt");
    if (exists(p) && exists(q)) {
        m->crack_outcome = (int)summary_outcome(p);
        if (load_film(d, "stages_crack_first", &f, err, errlen)) return -1;
        m->gap_first = widest_substrate_gap(&f);
        film_free(&f);
        if (load_film(d, "stages_crack", &f, err, errlen)) return -1;
        m->gap_dried = widest_substrate_gap(&f);
        film_free(&f);
        m->crack_have = 1;
    } else {
        note_missing(missing, mn, "stages_crack");
    }
    run_path(p, sizeof p, d, "stages_peel", "summary.txt");
    if (!exists(p)) {
        note_missing(missing, mn, "stages_peel");
        return 0;
    }
    m->peel_outcome = (int)summary_outcome(p);
    m->peel_t_peel = (int)summary_long(p, "t_peel");
    m->peel_t_crack = (int)summary_long(p, "t_crack");
    if (load_film(d, "stages_peel", &f, err, errlen)) return -1;
    m->peel_first_break = 0;
    for (i = 0; i < f.springs; i++)
        if (f.sp[i].broken && f.sp[i].kind != CF_SPRING_ADHESION &&
            (!m->peel_first_break || f.sp[i].break_step < m->peel_first_break))
            m->peel_first_break = f.sp[i].break_step;
    m->peel_max_slip = 0;
    for (i = 0; i < f.L; i++)
        if (fabs(f.x[i] - i) > m->peel_max_slip) m->peel_max_slip = fabs(f.x[i] - i);
    film_free(&f);
    m->peel_have = 1;
    return 0;
}

/* The openings of the top row of one film: wider at the top or at the bottom row, and started
 * in the upper or the lower half (the mean row of its earliest breaks within two columns). */
static void measure_taper(paper_measured *m, const film_data *f)
{
    int s;
    for (s = 0; s < f->springs; s++) {
        const film_spring *t = &f->sp[s];
        double bottom = 0, rows = 0;
        int first = 0, count = 0, u, col, started_top, wider_top;
        if (!t->broken || t->kind != CF_SPRING_HORIZONTAL || t->a / f->L != f->H) continue;
        col = t->a % f->L;
        for (u = 0; u < f->springs; u++) {
            const film_spring *v = &f->sp[u];
            const int vc = v->a % f->L, vr = v->a / f->L;
            if (!v->broken || v->kind != CF_SPRING_HORIZONTAL || vc < col - 2 || vc > col + 2)
                continue;
            if (vr == 1 && v->length > bottom) bottom = v->length;
            if (!count || v->break_step < first) first = v->break_step, rows = 0, count = 0;
            if (v->break_step == first) rows += vr, count++;
        }
        started_top = rows / count > (f->H + 1) / 2.0;
        wider_top = t->length > bottom;
        m->taper_cracks++;
        m->taper_down += wider_top;
        m->taper_up += !wider_top;
        m->taper_matched += started_top == wider_top;
    }
}

static double mean_of_list(const char *text)
{
    double sum = 0;
    int n = 0;
    char *end;
    for (;;) {
        const double v = strtod(text, &end);
        if (end == text) break;
        sum += v;
        n++;
        text = end;
    }
    return n ? sum / n : 0;
}

static int measure_counts(ledger_data *d, char *missing, size_t mn, char *err, size_t errlen)
{
    paper_measured *m = &d->m;
    int k;
    for (k = 0; k < PAPER_COUNT_COUNT; k++) {
        char run[32], p[LEDGER_PATH + 128], widths[8192];
        film_data f;
        snprintf(run, sizeof run, "counts_H%d", paper_counts[k].H);
        run_path(p, sizeof p, d, run, "summary.txt");
        if (!exists(p)) {
            note_missing(missing, mn, run);
            continue;
        }
        m->count[k] = summary_long(p, PAPER_COUNT_FIELD);
        m->mean_width[k] = summary_get(p, "widths", widths, sizeof widths) ? 0 : mean_of_list(widths);
        m->counts_have[k] = m->count[k] >= 0;
        if (load_film(d, run, &f, err, errlen)) return -1;
        measure_taper(m, &f);
        film_free(&f);
    }
    return 0;
}

/* The first line of a that differs from b in its first three fields (timestep, kind, spring of
 * a break), or 0 when none does; -1 when a file cannot be read. */
static long events_differ(const char *a, const char *b)
{
    char la[512], lb[512];
    long line = 0, rc = 0;
    FILE *fa = fopen(a, "r"), *fb = fopen(b, "r");
    if (!fa || !fb) rc = -1;
    while (!rc) {
        char *ga = fgets(la, sizeof la, fa), *gb = fgets(lb, sizeof lb, fb);
        line++;
        if (!ga || !gb) {
            if (ga || gb) rc = line;
            break;
        }
        {
            char *ca = la, *cb = lb;
            int commas = 0;
            while (*ca && *ca == *cb && commas < 3) commas += *ca == ',', ca++, cb++;
            if (commas < 3 && !(*ca == '\n' && *cb == '\n')) rc = line;
        }
    }
    if (fa) fclose(fa);
    if (fb) fclose(fb);
    return rc;
}

static void measure_checks(ledger_data *d, char *missing, size_t mn)
{
    static const char *const fields[] = {"status", "outcome", "t_crack", "t_peel", "t_hcrack",
                                         "breaks", "cracks_top", NULL};
    int c, i;
    for (c = 0; c < d->checks; c++) {
        ledger_check *k = &d->check[c];
        char fast[64 + 8], ref[64 + 16], pa[LEDGER_PATH + 128], pb[LEDGER_PATH + 128];
        long line;
        snprintf(fast, sizeof fast, "check_%s", k->name);
        snprintf(ref, sizeof ref, "paper_check_%s", k->name);
        run_path(pa, sizeof pa, d, fast, "summary.txt");
        run_path(pb, sizeof pb, d, ref, "summary.txt");
        if (!exists(pa) || !exists(pb)) {
            note_missing(missing, mn, fast);
            continue;
        }
        k->have = 1;
        k->agree = 1;
        for (i = 0; fields[i] && k->agree; i++) {
            char va[64] = "", vb[64] = "";
            (void)summary_get(pa, fields[i], va, sizeof va);
            (void)summary_get(pb, fields[i], vb, sizeof vb);
            if (strcmp(va, vb)) {
                k->agree = 0;
                snprintf(k->differs, sizeof k->differs, "%s: %s against %s", fields[i], va, vb);
            }
        }
        d->m.check_results += k->agree;
        run_path(pa, sizeof pa, d, fast, "events.csv");
        run_path(pb, sizeof pb, d, ref, "events.csv");
        if (k->agree && (line = events_differ(pa, pb)) != 0) {
            k->agree = 0;
            snprintf(k->differs, sizeof k->differs, "events.csv line %ld", line);
        }
        d->m.check_runs++;
        d->m.check_agree += k->agree;
    }
}

/* ---- The slip table and the cross-overs, scored as clayfilm score scores them ---- */

static int measure_score(ledger_data *d, char *missing, size_t mn, char *err, size_t errlen)
{
    static char table[LEDGER_PATH + 64], tspec[LEDGER_PATH + 64], cross[LEDGER_PATH + 64],
        cspec[LEDGER_PATH + 64];
    paper_measured *m = &d->m;
    score_state *s = &d->score;
    int k;
    snprintf(table, sizeof table, "%s/sweeps/table/results.csv", d->dir);
    snprintf(tspec, sizeof tspec, "%s/specs/table.spec", d->dir);
    snprintf(cross, sizeof cross, "%s/sweeps/crossover/results.csv", d->dir);
    snprintf(cspec, sizeof cspec, "%s/specs/crossover.spec", d->dir);
    memset(s, 0, sizeof *s);
    s->counts.field = PAPER_COUNT_FIELD;
    if (exists(table)) s->table.path = table, s->table.spec = exists(tspec) ? tspec : NULL;
    else note_missing(missing, mn, "table");
    if (exists(cross)) s->crossover.path = cross, s->crossover.spec = exists(cspec) ? cspec : NULL;
    else note_missing(missing, mn, "crossover");
    if ((s->table.path || s->crossover.path) && score_read_inputs(s, err, errlen)) return -1;
    if (s->table.path) {
        m->table_have = 1;
        score_table_totals(&s->table, &m->table_present, &m->table_agree);
    }
    for (k = 0; s->crossover.path && k < PAPER_CROSSOVER_COUNT; k++) {
        static score_transitions tr; /* static: 32 KB of intervals */
        score_crossover_rule(s->crossover.point[k], s->crossover.n[k], &paper_crossovers[k], &tr);
        m->cross_have[k] = s->crossover.n[k] > 0;
        m->cross_single[k] = tr.crossings == 1 && tr.reversals == 0;
        m->cross_inside[k] = tr.inside;
        if (tr.crossings) m->cross_low[k] = tr.cross_low[0], m->cross_high[k] = tr.cross_high[0];
    }
    return 0;
}

int ledger_measure(ledger_data *d, char *missing, size_t mn, char *err, size_t errlen)
{
    char p[LEDGER_PATH + 64];
    static const char *const phase_sweeps[] = {"phase", "table", NULL};
    int i;
    memset(&d->m, 0, sizeof d->m);
    missing[0] = '\0';
    if (measure_score(d, missing, mn, err, errlen)) return -1;
    /* Fig. 2: the columns are phase.spec's t_d; table.spec adds its S2 rows there */
    snprintf(p, sizeof p, "%s/sweeps/phase/results.csv", d->dir);
    phase_init(&d->phase, NULL, 0);
    if (exists(p)) {
        if (read_sweep(p, 0, 1, phase_columns_row, d, err, errlen)) return -1;
        for (i = 0; phase_sweeps[i]; i++) {
            snprintf(p, sizeof p, "%s/sweeps/%s/results.csv", d->dir, phase_sweeps[i]);
            if (exists(p) && read_sweep(p, 0, 1, phase_cell_row, d, err, errlen)) return -1;
        }
        d->m.phase_have = 1;
        measure_phase(d);
    } else {
        note_missing(missing, mn, "phase");
    }
    snprintf(p, sizeof p, "%s/sweeps/peeltime/results.csv", d->dir);
    if (exists(p)) {
        if (read_sweep(p, 0, 1, tp_row, d, err, errlen)) return -1;
        measure_tp(d);
    } else {
        note_missing(missing, mn, "peeltime");
    }
    snprintf(p, sizeof p, "%s/sweeps/saturation/results.csv", d->dir);
    if (exists(p)) {
        sat_ctx s;
        memset(&s, 0, sizeof s);
        s.m = &d->m;
        if (read_sweep(p, 0, 1, sat_row, &s, err, errlen)) return -1;
        d->m.sat_have = 1;
    } else {
        note_missing(missing, mn, "saturation");
    }
    if (measure_stages(d, missing, mn, err, errlen) || measure_counts(d, missing, mn, err, errlen))
        return -1;
    measure_checks(d, missing, mn);
    return 0;
}
