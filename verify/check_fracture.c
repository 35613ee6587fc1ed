/* check_fracture.c - suite "fracture": which spring breaks next (docs/model.md, Breaking; the rule in
 * src/core/fracture.c), white box through sim.h.
 *
 * Hand-built states: strains are set either by placing nodes by hand (a corner node or a
 * substrate node moves only the springs attached to it) or, where one spring must be strained
 * without touching its neighbours, through its natural length l0 (strain (len - l0) / l0 with
 * len = 1 in the undeformed lattice). Every test first checks that its set-up produced the
 * strains it meant (CFT_REQUIRE), then that cfi_break_candidate() picks what the rule says:
 *   thresholds   S2 for adhesion springs, S1 for every other, strictly: strain > S;
 *   measure      strain (tension_only = 1) or |strain| (tension_only = 0);
 *   maximum      the highest measure breaks;
 *   ties         measures m >= m_max - tie_tol m_max share the maximum;
 *   centre       among those, the undeformed midpoint nearest (L - 1) / 2 wins;
 *   mirror pairs equal distance goes to the lowest canonical index (lower row, then left).
 * Real runs: the first break of a symmetric film is the central spring (even L) or the left one
 * of the central mirror pair (odd L); the first break that is not its own mirror image is the
 * left one of a pair whose strains agree to within tie_tol; CF_BREAK_ONE breaks at most one
 * spring per timestep and CF_BREAK_UNTIL_STABLE more than one in some timestep, leaving no
 * candidate behind. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "runner.h"
#include "sim.h"
#include "util.h"

/* The mirror image of spring s under i -> L-1-i. */
static int mirror_of(const cf_sim *sim, int s)
{
    const int L = sim->L;
    if (s < sim->n_horizontal) {
        const int j = s / (L - 1) + 1, i = s % (L - 1);
        return cft_h_index(L, L - 2 - i, j);
    } else {
        const int v = s - sim->n_horizontal, j = v / L, i = v % L;
        return cft_v_index(L, sim->H, L - 1 - i, j);
    }
}

/* Give spring s strain e at its current length by setting its natural length. */
static void set_strain(cf_sim *sim, int s, double e)
{
    sim->l0[s] = cfi_spring_length(sim, s) / (1.0 + e);
}

static double strain(const cf_sim *sim, int s) { return cfi_spring_strain(sim, s); }

/* ---- thresholds ------------------------------------------------------------------------ */

static void test_undeformed_no_candidate(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    cft_film_scene(&s, 7, 3);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    CFT_CHECK(t, cfi_break_candidate(sim) == -1, "undeformed film has candidate %d",
              cfi_break_candidate(sim));
    sim->sc.tension_only = 0;
    CFT_CHECK(t, cfi_break_candidate(sim) == -1, "undeformed film, |strain|: candidate %d",
              cfi_break_candidate(sim));
    cft_sim_close(&w);
}

/* L = 6, H = 2, S1 = 0.1, S2 = 0.05. Adhesion spring of column 2 stretched by moving the
 * substrate node down (it has no other spring); top-right horizontal spring by moving the corner
 * node right (its vertical spring only tilts: strain ~ d^2/2); top-left vertical spring by
 * moving the corner node up. */
static void test_thresholds(cft *t)
{
    const int L = 6, H = 2;
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int adh, hor, ver, cand;
    cft_film_scene(&s, L, H);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    adh = cft_v_index(L, H, 2, 0);
    hor = cft_h_index(L, L - 2, H);
    ver = cft_v_index(L, H, 0, H - 1);
    CFT_REQUIRE(t, cfi_spring_kind_of(sim, adh) == CF_SPRING_ADHESION, "set-up: adhesion index");
    CFT_REQUIRE(t, cfi_spring_kind_of(sim, ver) == CF_SPRING_VERTICAL, "set-up: vertical index");

    /* 1. adhesion at 0.07: above S2, below S1 -> it is the candidate (S2 applies to it) */
    sim->y[cft_node(L, 2, 0)] = -0.07;
    CFT_REQUIRE(t, fabs(strain(sim, adh) - 0.07) < 1e-12, "set-up: adhesion strain %.17g",
                strain(sim, adh));
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == adh, "adhesion spring at strain 0.07 (S2 0.05 < e < S1 0.1): candidate %d, "
              "want %d", cand, adh);

    /* 2. a horizontal spring at 0.09 > adhesion 0.07 but < S1: not a candidate */
    sim->x[cft_node(L, L - 1, H)] = (double)(L - 1) + 0.09;
    CFT_REQUIRE(t, fabs(strain(sim, hor) - 0.09) < 1e-12, "set-up: horizontal strain %.17g",
                strain(sim, hor));
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == adh, "horizontal at 0.09 < S1 must not be a candidate: got %d, want %d",
              cand, adh);

    /* 3. a vertical spring at 0.09 < S1: not a candidate either */
    sim->y[cft_node(L, 0, H)] = (double)H + 0.09;
    CFT_REQUIRE(t, fabs(strain(sim, ver) - 0.09) < 1e-12, "set-up: vertical strain %.17g",
                strain(sim, ver));
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == adh, "vertical at 0.09 < S1 must not be a candidate: got %d, want %d",
              cand, adh);

    /* 4. the horizontal spring at 0.15 > S1: the highest candidate breaks */
    sim->x[cft_node(L, L - 1, H)] = (double)(L - 1) + 0.15;
    CFT_REQUIRE(t, fabs(strain(sim, hor) - 0.15) < 1e-12, "set-up: horizontal strain");
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == hor, "horizontal at 0.15 > S1 and highest: candidate %d, want %d", cand, hor);

    /* 5. the vertical spring at 0.2: now the highest */
    sim->y[cft_node(L, 0, H)] = (double)H + 0.2;
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == ver, "vertical at 0.2: candidate %d, want %d", cand, ver);

    /* 6. an adhesion spring above both: 0.3 */
    sim->y[cft_node(L, 2, 0)] = -0.3;
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == adh, "adhesion at 0.3: candidate %d, want %d", cand, adh);

    /* 7. broken springs are never candidates: break them one by one, highest first */
    cft_break_by_hand(sim, adh);
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == ver, "adhesion broken: candidate %d, want %d", cand, ver);
    cft_break_by_hand(sim, ver);
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == hor, "vertical broken too: candidate %d, want %d", cand, hor);
    cft_break_by_hand(sim, hor);
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == -1, "all three broken: candidate %d, want -1", cand);
    cft_sim_close(&w);
}

/* The threshold is strict: strain exactly S is not a candidate. S1 = S2 = 0.125 and lengths
 * 1.125 are exact binary numbers, so the strain is exactly 0.125. */
static void test_threshold_strict(cft *t)
{
    const int L = 5, H = 2;
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int hor, adh, cand;
    cft_film_scene(&s, L, H);
    s.S1 = 0.125;
    s.S2 = 0.125;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    hor = cft_h_index(L, 0, 1);
    adh = cft_v_index(L, H, 4, 0);
    /* move every node of columns 1.. of row 1 right: only spring (0,1)-(1,1) stretches in row 1 */
    {
        int i;
        for (i = 1; i < L; i++) sim->x[cft_node(L, i, 1)] += 0.125;
        for (i = 1; i < L; i++) sim->x[cft_node(L, i, 2)] += 0.125;
        for (i = 1; i < L; i++) sim->x[cft_node(L, i, 0)] += 0.125; /* keep adhesion vertical */
    }
    CFT_REQUIRE(t, strain(sim, hor) == 0.125, "set-up: strain %.17g, want exactly 0.125",
                strain(sim, hor));
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand != hor && cand != cft_h_index(L, 0, 2), "strain == S1 is a candidate (%d): the "
              "rule is strain > S1", cand);
    CFT_CHECK(t, cand == -1, "candidate %d, want -1", cand);
    sim->y[cft_node(L, 4, 0)] = -0.125;
    CFT_REQUIRE(t, strain(sim, adh) == 0.125, "set-up: adhesion strain %.17g", strain(sim, adh));
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == -1, "adhesion strain == S2 is a candidate (%d)", cand);
    /* one ulp-ish above: a candidate */
    sim->x[cft_node(L, 0, 1)] -= 0x1p-40;
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == hor, "strain 0.125 + 2^-40 > S1: candidate %d, want %d", cand, hor);
    cft_sim_close(&w);
}

/* The threshold stays strict inside a tie: with S1 = 1, a spring near the centre at natural
 * length 1/2 has strain (1 - 1/2) / (1/2) = 1 exactly, not above S1, so it is no candidate
 * even though a candidate far from the centre (spring 0, natural length one ulp below 1/2:
 * strain 1 + 2^-52) shares the highest strain within tie_tol (1e-9) with it: spring 0 breaks. */
static void test_threshold_strict_in_a_tie(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int centre, cand;
    cft_film_scene(&s, 9, 1);
    s.S1 = 1.0;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    centre = cft_h_index(9, 4, 1);
    sim->l0[centre] = 0.5;
    sim->l0[0] = nextafter(0.5, 0.0);
    CFT_REQUIRE(t, strain(sim, centre) == 1.0 && strain(sim, 0) > 1.0 &&
                   strain(sim, 0) - 1.0 < 1e-9 * strain(sim, 0),
                "set-up: strains %.17g, %.17g", strain(sim, centre), strain(sim, 0));
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == 0, "strain == S1 near the centre tied with a candidate: want spring 0, "
              "got %d", cand);
    cft_sim_close(&w);
}

/* Each spring against its own threshold, strictly: with S1 = 0.25 < S2 = 1, an adhesion spring
 * at strain exactly S2 (natural length 1/2) is no candidate, and does not hide the one candidate,
 * a horizontal spring at strain 0.6 > S1 (natural length 0.625), by its larger strain: the
 * horizontal spring breaks. */
static void test_threshold_strict_per_kind(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int adh, hor, cand;
    cft_film_scene(&s, 9, 2);
    s.S1 = 0.25;
    s.S2 = 1.0;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    adh = cft_v_index(9, 2, 4, 0);
    hor = cft_h_index(9, 1, 2);
    sim->l0[adh] = 0.5;
    sim->l0[hor] = 0.625;
    CFT_REQUIRE(t, strain(sim, adh) == 1.0 && strain(sim, hor) > 0.25 && strain(sim, hor) < 1.0,
                "set-up: strains %.17g, %.17g", strain(sim, adh), strain(sim, hor));
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == hor, "adhesion at exactly S2, horizontal above S1: want %d, got %d", hor,
              cand);
    cft_sim_close(&w);
}

/* ---- tension only vs |strain| ---------------------------------------------------------- */

static void test_tension_only(cft *t)
{
    const int L = 6, H = 2;
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int hor, adh, cand;
    cft_film_scene(&s, L, H);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    CFT_REQUIRE(t, sim->sc.tension_only == 1, "default tension_only is not 1");
    hor = cft_h_index(L, L - 2, H);
    adh = cft_v_index(L, H, 1, 0);

    /* a horizontal spring compressed to -0.15 (|e| > S1) */
    sim->x[cft_node(L, L - 1, H)] = (double)(L - 1) - 0.15;
    CFT_REQUIRE(t, fabs(strain(sim, hor) + 0.15) < 1e-12, "set-up: strain %.17g", strain(sim, hor));
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == -1, "tension_only = 1: compressed spring is candidate %d", cand);
    sim->sc.tension_only = 0;
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == hor, "tension_only = 0: candidate %d, want the compressed %d", cand, hor);

    /* a compressed adhesion spring at -0.07: |e| > S2 */
    sim->sc.tension_only = 1;
    sim->x[cft_node(L, L - 1, H)] = (double)(L - 1);
    sim->y[cft_node(L, 1, 0)] = 0.07;
    CFT_REQUIRE(t, fabs(strain(sim, adh) + 0.07) < 1e-12, "set-up: adhesion strain");
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == -1, "tension_only = 1: compressed adhesion is candidate %d", cand);
    sim->sc.tension_only = 0;
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == adh, "tension_only = 0: candidate %d, want compressed adhesion %d", cand, adh);

    /* both: |-0.15| > |-0.07| -> the horizontal; and a stretched spring at 0.12 loses to |-0.15| */
    sim->x[cft_node(L, L - 1, H)] = (double)(L - 1) - 0.15;
    sim->y[cft_node(L, 0, H)] = (double)H + 0.12; /* top-left vertical: +0.12 */
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == hor, "|strain| 0.15 vs 0.12 vs 0.07: candidate %d, want %d", cand, hor);
    sim->sc.tension_only = 1;
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == cft_v_index(L, H, 0, H - 1), "tension_only = 1: candidate %d, want the "
              "stretched vertical %d", cand, cft_v_index(L, H, 0, H - 1));
    cft_sim_close(&w);
}

/* ---- the maximum, the tolerance, the centre -------------------------------------------- */

static void test_highest_wins(cft *t)
{
    const int L = 10, H = 3;
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int far, mid, ver, adh, cand;
    cft_film_scene(&s, L, H);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    far = cft_h_index(L, 0, 1);   /* farthest from the centre */
    mid = cft_h_index(L, 4, 2);   /* the central spring of row 2 */
    ver = cft_v_index(L, H, 7, 1);
    adh = cft_v_index(L, H, 3, 0);
    set_strain(sim, far, 0.2);
    set_strain(sim, mid, 0.15);
    set_strain(sim, ver, 0.18);
    set_strain(sim, adh, 0.19);
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == far, "strains 0.2 (edge) 0.19 0.18 0.15 (centre): candidate %d, want %d",
              cand, far);
    set_strain(sim, adh, 0.21);
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == adh, "adhesion raised to 0.21: candidate %d, want %d", cand, adh);
    cft_sim_close(&w);
}

/* Candidates whose strains differ by less than tie_tol (relative) are tied and the one nearest
 * the centre breaks; by more, the higher strain breaks. A = edge spring (highest strain),
 * B = off-centre spring within the tolerance, C = central spring outside it. */
static void test_tie_tolerance(cft *t)
{
    const int L = 10, H = 2;
    static const double rels[] = {3e-10, 3e-9, 1e-6, 1e-4};
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int A, B, C, k;
    cft_film_scene(&s, L, H);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    A = cft_h_index(L, 0, 2);
    B = cft_h_index(L, 2, 1);
    C = cft_h_index(L, 4, 2);
    for (k = 0; k < (int)(sizeof rels / sizeof rels[0]); k++) {
        double eA, eB, rel;
        int cand;
        set_strain(sim, A, 0.15);
        set_strain(sim, B, 0.15 * (1.0 - rels[k]));
        set_strain(sim, C, 0.12);
        eA = strain(sim, A);
        eB = strain(sim, B);
        rel = (eA - eB) / eA;
        CFT_REQUIRE(t, rel > 0.5 * rels[k] && rel < 2.0 * rels[k], "set-up: rel %.3e, want ~%.1e",
                    rel, rels[k]);
        /* default tolerance 1e-9 */
        sim->sc.tie_tol = 1e-9;
        cand = cfi_break_candidate(sim);
        if (rel < 1e-9)
            CFT_CHECK(t, cand == B, "rel diff %.3e < tie_tol 1e-9: tied, nearer-centre %d must win, "
                      "got %d", rel, B, cand);
        else
            CFT_CHECK(t, cand == A, "rel diff %.3e > tie_tol 1e-9: highest %d must win, got %d",
                      rel, A, cand);
        /* tolerance just above and just below the actual relative difference */
        sim->sc.tie_tol = rel * 1.5;
        if (sim->sc.tie_tol <= 1e-2) {
            cand = cfi_break_candidate(sim);
            CFT_CHECK(t, cand == B, "tie_tol %.3e > rel %.3e: want %d, got %d", sim->sc.tie_tol, rel,
                      B, cand);
        }
        sim->sc.tie_tol = rel * 0.5;
        cand = cfi_break_candidate(sim);
        CFT_CHECK(t, cand == A, "tie_tol %.3e < rel %.3e: want %d, got %d", sim->sc.tie_tol, rel, A,
                  cand);
        /* the central C (0.12) is never inside the tolerance here */
        CFT_CHECK(t, cand != C, "the central spring outside the tolerance won");
    }
    /* a large tolerance takes C in: it is the nearest to the centre */
    sim->sc.tie_tol = 1e-2;
    set_strain(sim, C, 0.15 * (1.0 - 5e-3));
    CFT_CHECK(t, cfi_break_candidate(sim) == C, "C within 5e-3 of the max, tie_tol 1e-2: want %d, "
              "got %d", C, cfi_break_candidate(sim));
    /* tie_tol = 0: only exact equals tie */
    sim->sc.tie_tol = 0.0;
    set_strain(sim, B, 0.15);
    set_strain(sim, A, 0.15);
    CFT_REQUIRE(t, strain(sim, A) == strain(sim, B), "set-up: equal strains");
    CFT_CHECK(t, cfi_break_candidate(sim) == B, "tie_tol 0, bit-equal strains: nearer %d must win, "
              "got %d", B, cfi_break_candidate(sim));
    cft_sim_close(&w);
}

/* Mirror pairs and other exact ties in distance: the lowest canonical index. Even L = 10: the
 * centre is at 4.5 (spring i = 4 of a row); odd L = 9: the centre is the column 4. */
static void test_mirror_pairs(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int cand, a, b, c;

    /* even L */
    cft_film_scene(&s, 10, 3);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    a = cft_h_index(10, 3, 2);
    b = cft_h_index(10, 5, 2);
    CFT_REQUIRE(t, mirror_of(sim, a) == b, "set-up: mirror");
    set_strain(sim, b, 0.2);
    set_strain(sim, a, 0.2);
    CFT_REQUIRE(t, strain(sim, a) == strain(sim, b), "set-up: equal strains");
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == a, "even L, mirror pair (3,2)/(5,2): want the left %d, got %d", a, cand);
    /* set the right one very slightly higher, inside the tolerance: still the left */
    set_strain(sim, b, 0.2 * (1.0 + 1e-12));
    CFT_REQUIRE(t, strain(sim, b) > strain(sim, a), "set-up: right higher");
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == a, "even L, right one higher by 1e-12 (inside tie_tol): want %d, got %d",
              a, cand);
    /* a central spring in a higher row at equal strain beats both (distance 0 < 2) */
    c = cft_h_index(10, 4, 3);
    set_strain(sim, c, 0.2);
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == c, "central spring of row 3 at equal strain: want %d, got %d", c, cand);
    /* same distance in two rows: the lower row */
    set_strain(sim, cft_h_index(10, 4, 1), 0.2);
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == cft_h_index(10, 4, 1), "central springs of rows 1 and 3 tied: want row 1 %d, "
              "got %d", cft_h_index(10, 4, 1), cand);
    cft_sim_close(&w);

    /* even L: vertical springs of columns 4 and 5 and the adhesion spring of column 4 (all at
     * distance 1); the adhesion spring has the lowest index */
    cft_film_scene(&s, 10, 3);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    a = cft_v_index(10, 3, 5, 1);
    b = cft_v_index(10, 3, 4, 1);
    c = cft_v_index(10, 3, 4, 0);
    set_strain(sim, a, 0.2);
    set_strain(sim, b, 0.2);
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == b, "vertical springs of columns 4 and 5 tied: want column 4 %d, got %d",
              b, cand);
    set_strain(sim, c, 0.2);
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == c, "adhesion (column 4) tied with verticals: want adhesion %d, got %d", c,
              cand);
    cft_sim_close(&w);

    /* odd L = 9: horizontal springs i = 3 and 4 are a mirror pair at distance 1 */
    cft_film_scene(&s, 9, 2);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    a = cft_h_index(9, 3, 1);
    b = cft_h_index(9, 4, 1);
    CFT_REQUIRE(t, mirror_of(sim, a) == b, "set-up: odd mirror");
    set_strain(sim, b, 0.2);
    set_strain(sim, a, 0.2);
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == a, "odd L, central pair (3,1)/(4,1): want the left %d, got %d", a, cand);
    /* the pair of row 2 too: lower row first */
    set_strain(sim, cft_h_index(9, 3, 2), 0.2);
    set_strain(sim, cft_h_index(9, 4, 2), 0.2);
    CFT_CHECK(t, cfi_break_candidate(sim) == a, "odd L, pairs in rows 1 and 2: want %d, got %d", a,
              cfi_break_candidate(sim));
    /* the vertical spring of the central column 4 is at distance 0: it wins */
    c = cft_v_index(9, 2, 4, 1);
    set_strain(sim, c, 0.2);
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == c, "odd L, central column vertical at equal strain: want %d, got %d", c,
              cand);
    cft_sim_close(&w);
}

/* "Nearest the centre" is measured on the undeformed lattice: translate the sample one spacing
 * left, so that spring i = 4 of the top row has its current midpoint on the centre 3.5 of L = 8,
 * tie it with the undeformed-central i = 3, and i = 3 must still win. */
static void test_undeformed_midpoint(cft *t)
{
    const int L = 8, H = 2;
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int a, b, n, cand;
    cft_film_scene(&s, L, H);
    s.S2 = 10.0; /* the tilted adhesion springs (strain sqrt(2) - 1) are no candidates */
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    for (n = L; n < sim->nodes; n++) sim->x[n] -= 1.0;
    a = cft_h_index(L, 3, H);
    b = cft_h_index(L, 4, H);
    set_strain(sim, a, 0.2);
    set_strain(sim, b, 0.2);
    CFT_REQUIRE(t, strain(sim, a) == strain(sim, b), "set-up: equal strains");
    {
        int pa, pb;
        double mid;
        cfi_spring_nodes(sim, b, &pa, &pb);
        mid = 0.5 * (sim->x[pa] + sim->x[pb]);
        CFT_REQUIRE(t, mid == 0.5 * (L - 1), "set-up: current midpoint of %d is %g", b, mid);
    }
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == a, "tie between undeformed-central %d and currently-central %d: got %d "
              "(the rule uses the undeformed midpoint)", a, b, cand);
    cft_sim_close(&w);
}

/* ---- real runs ------------------------------------------------------------------------- */

/* Step a fresh run of scene s until the first break (at most max_t timesteps). */
static cf_sim *run_to_first_break(cft *t, cft_sim *w, const cf_scene *s, int max_t)
{
    cf_sim *sim = cft_sim_open(w, s);
    if (!sim) {
        CFT_CHECK(t, 0, "cf_init failed");
        return 0;
    }
    while (sim->n_breaks == 0 && sim->T < max_t) {
        const cf_status st = cf_step(sim);
        if (st != CF_OK) {
            CFT_CHECK(t, 0, "cf_step at T=%d: %s", sim->T, cf_status_name(st));
            cft_sim_close(w);
            return 0;
        }
    }
    if (sim->n_breaks == 0) {
        CFT_CHECK(t, 0, "no break within %d timesteps", max_t);
        cft_sim_close(w);
        return 0;
    }
    return sim;
}

/* Even L: the first break of the symmetric film is the central horizontal spring
 * i = L/2 - 1 of the row that breaks. */
static void first_break_even(cft *t, int L, int H)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    const cf_break_event *ev;
    int n, s0, row, i;
    cft_film_scene(&s, L, H);
    sim = run_to_first_break(t, &w, &s, 30);
    if (!sim) return;
    ev = cf_breaks(sim, &n);
    s0 = ev[0].spring;
    CFT_CHECK(t, n == 1, "CF_BREAK_ONE broke %d springs in the first timestep", n);
    CFT_REQUIRE(t, s0 >= 0 && s0 < sim->n_horizontal, "first break %d (T=%d) is not horizontal",
                s0, ev[0].timestep);
    row = s0 / (L - 1) + 1;
    i = s0 % (L - 1);
    CFT_CHECK(t, i == L / 2 - 1, "L=%d H=%d: first break is (%d,%d), want the central i = %d",
              L, H, i, row, L / 2 - 1);
    CFT_CHECK(t, mirror_of(sim, s0) == s0, "first break is not its own mirror image");
    CFT_CHECK(t, ev[0].strain > s.S1, "recorded strain %.17g not above S1", ev[0].strain);
    /* the record of the break, and the spring is gone */
    CFT_CHECK(t, ev[0].timestep == sim->T, "event timestep %d, T %d", ev[0].timestep, sim->T);
    CFT_CHECK(t, sim->broken[s0] == 1 && sim->k[s0] == 0.0, "spring %d not removed", s0);
    CFT_CHECK(t, ev[0].strain == strain(sim, s0), "event strain %.17g, current %.17g (nothing "
              "moved after the break)", ev[0].strain, strain(sim, s0));
    CFT_CHECK(t, ev[0].updates == sim->updates && ev[0].updates > 0, "event updates %lld, run %lld",
              (long long)ev[0].updates, (long long)sim->updates);
    CFT_CHECK(t, cfi_break_candidate(sim) != s0, "a broken spring is still a candidate");
    if (t->verbose)
        printf("    L=%d H=%d: first break T=%d spring %d = (%d,%d), strain %.17g\n", L, H,
               ev[0].timestep, s0, i, row, ev[0].strain);
    cft_sim_close(&w);
}

static void test_first_break_even_small(cft *t) { first_break_even(t, 12, 3); }
static void test_first_break_even_default(cft *t) { first_break_even(t, 20, 8); }

/* Odd L = 21: the two central springs i = 9 and 10 are a mirror pair. Their strains agree to
 * within tie_tol (floating point: not necessarily bit for bit); the left one must break. With
 * tie_tol = 0 only a bitwise tie counts, and the strictly higher one breaks. */
static void test_first_break_odd(cft *t)
{
    const int L = 21, H = 4;
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int n, s0, left, right, row;
    double eL, eR;
    const cf_break_event *ev;
    cft_film_scene(&s, L, H);
    sim = run_to_first_break(t, &w, &s, 30);
    if (!sim) return;
    ev = cf_breaks(sim, &n);
    s0 = ev[0].spring;
    CFT_REQUIRE(t, s0 >= 0 && s0 < sim->n_horizontal, "first break %d is not horizontal", s0);
    row = s0 / (L - 1) + 1;
    left = cft_h_index(L, 9, row);
    right = cft_h_index(L, 10, row);
    /* CF_BREAK_ONE: nothing moved after the break, so the strains are those it was chosen on */
    eL = strain(sim, left);
    eR = strain(sim, right);
    CFT_CHECK(t, fabs(eL - eR) <= s.tie_tol * (eL > eR ? eL : eR), "central pair strains %.17g "
              "%.17g differ by more than tie_tol", eL, eR);
    CFT_CHECK(t, s0 == left, "odd L=21: first break %d = i %d of row %d, want the left of the "
              "central pair, %d", s0, s0 % (L - 1), row, left);
    if (t->verbose)
        printf("    L=21 H=4: T=%d row %d, strains left %.17g right %.17g\n", ev[0].timestep, row,
               eL, eR);
    cft_sim_close(&w);

    s.tie_tol = 0.0;
    sim = run_to_first_break(t, &w, &s, 30);
    if (!sim) return;
    ev = cf_breaks(sim, &n);
    {
        const int want = eR > eL ? right : left;
        CFT_CHECK(t, ev[0].spring == want, "tie_tol = 0: want the strictly higher %d, got %d", want,
                  ev[0].spring);
    }
    cft_sim_close(&w);
}

/* In a symmetric film every break is its own mirror image until the first that is not: that
 * one must be the left (lower index) of a mirror pair whose strains agree within tie_tol. */
static void test_first_asymmetric_break(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int k = 0, found = 0;
    cft_film_scene(&s, 12, 3);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    while (!found && sim->T < 60 && !sim->done) {
        cf_status st = cf_step(sim);
        CFT_REQUIRE(t, st == CF_OK, "cf_step T=%d: %s", sim->T, cf_status_name(st));
        for (; k < sim->n_breaks; k++) {
            const int sp = sim->history[k].spring, m = mirror_of(sim, sp);
            double e, em;
            if (m == sp) continue;
            found = 1;
            e = strain(sim, sp);
            em = strain(sim, m);
            CFT_CHECK(t, fabs(e - em) <= s.tie_tol * (e > em ? e : em), "T=%d: spring %d and its "
                      "mirror %d: strains %.17g %.17g not tied", sim->T, sp, m, e, em);
            CFT_CHECK(t, sp < m, "T=%d: first asymmetric break %d is the right one of the pair "
                      "(%d, %d)", sim->T, sp, m, sp);
            if (t->verbose)
                printf("    first asymmetric break: T=%d spring %d (mirror %d), strains %.17g %.17g\n",
                       sim->history[k].timestep, sp, m, e, em);
            break;
        }
    }
    CFT_CHECK(t, found, "no asymmetric break within %d timesteps", sim->T);
    cft_sim_close(&w);
}

/* Break counts per timestep from the history, and the run state after each step. */
static void run_modes(cft *t, cf_break_mode mode, int steps, int *max_per_step, int *total)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int k = 0;
    cft_film_scene(&s, 12, 3);
    s.S2 = 0.03;
    s.breaks = mode;
    *max_per_step = 0;
    *total = 0;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    while (sim->T < steps && !sim->done) {
        int here = 0;
        cf_status st = cf_step(sim);
        CFT_REQUIRE(t, st == CF_OK, "cf_step T=%d: %s", sim->T, cf_status_name(st));
        for (; k < sim->n_breaks; k++) {
            const cf_break_event *e = &sim->history[k];
            const double th = cfi_spring_kind_of(sim, e->spring) == CF_SPRING_ADHESION ? s.S2 : s.S1;
            CFT_CHECK(t, e->timestep == sim->T, "event %d has timestep %d in step %d", k,
                      e->timestep, sim->T);
            CFT_CHECK(t, e->strain > th, "event %d: strain %.17g not above threshold %g", k,
                      e->strain, th);
            CFT_CHECK(t, k == 0 || e->updates >= sim->history[k - 1].updates, "updates decrease");
            here++;
        }
        if (here > *max_per_step) *max_per_step = here;
        if (mode == CF_BREAK_UNTIL_STABLE)
            CFT_CHECK(t, cfi_break_candidate(sim) == -1, "until_stable: T=%d left candidate %d",
                      sim->T, cfi_break_candidate(sim));
    }
    *total = sim->n_breaks;
    cft_sim_close(&w);
}

static void test_break_modes(cft *t)
{
    int one_max, one_total, us_max, us_total;
    run_modes(t, CF_BREAK_ONE, 10, &one_max, &one_total);
    run_modes(t, CF_BREAK_UNTIL_STABLE, 10, &us_max, &us_total);
    CFT_CHECK(t, one_total > 1, "CF_BREAK_ONE: only %d breaks in 10 timesteps", one_total);
    CFT_CHECK(t, one_max == 1, "CF_BREAK_ONE: %d breaks in one timestep (max 1)", one_max);
    CFT_CHECK(t, us_max >= 2, "CF_BREAK_UNTIL_STABLE: never more than %d break per timestep "
              "(L=12 H=3 S2=0.03, 10 timesteps)", us_max);
    if (t->verbose)
        printf("    one: %d breaks, max %d/step; until_stable: %d breaks, max %d/step\n", one_total,
               one_max, us_total, us_max);
}

/* Rule 4 at the very first spring: spring 0, (0, 1)-(1, 1), and its mirror (L - 2, 1)-(L - 1, 1)
 * at the same strain are at the same distance L - 2 from the centre, so the lowest canonical
 * index, 0, breaks; then, spring 0 already broken in place of a tie, the mirror. A candidate
 * found first at index 0 must be kept against one at an equal distance, as at any other index. */
static void test_mirror_pair_at_spring_0(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int cand, b;
    cft_film_scene(&s, 9, 2);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    b = mirror_of(sim, 0);
    CFT_REQUIRE(t, b == cft_h_index(9, 7, 1), "set-up: mirror of spring 0 is %d", b);
    set_strain(sim, 0, 0.2);
    set_strain(sim, b, 0.2);
    CFT_REQUIRE(t, strain(sim, 0) == strain(sim, b), "set-up: equal strains");
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == 0, "mirror pair of spring 0 and %d: want 0, got %d", b, cand);
    cft_break_by_hand(sim, 0);
    cand = cfi_break_candidate(sim);
    CFT_CHECK(t, cand == b, "spring 0 broken: want its mirror %d, got %d", b, cand);
    cft_sim_close(&w);
}

/* Breaking a spring (docs/model.md, Breaking): it is marked broken with stiffness 0, the event
 * (timestep, index, strain at the break, the run's updates) is appended to the history, and the
 * state is marked as changed since the last relaxation (sim.h: dirty), so that the next step
 * relaxes even when drying no longer changes any length (with breaks = one the break's step does
 * not relax after it); a checkpoint carries that mark. */
static void test_break_spring_record(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int a;
    cft_film_scene(&s, 6, 2);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim && sim->dirty == 0 && sim->n_breaks == 0, "cf_init failed");
    a = cft_v_index(6, 2, 2, 0);
    set_strain(sim, a, 0.5);
    sim->T = 7;
    sim->updates = 1234;
    cfi_break_spring(sim, a);
    CFT_CHECK(t, sim->broken[a] == 1 && sim->k[a] == 0.0, "spring %d: broken %d, k %g", a,
              sim->broken[a], sim->k[a]);
    CFT_CHECK(t, sim->n_breaks == 1 && sim->history[0].timestep == 7 && sim->history[0].spring == a &&
                 sim->history[0].strain == strain(sim, a) && sim->history[0].updates == 1234,
              "event: %d breaks, T %d, spring %d, strain %g, updates %lld", sim->n_breaks,
              sim->history[0].timestep, sim->history[0].spring, sim->history[0].strain,
              (long long)sim->history[0].updates);
    CFT_CHECK(t, sim->dirty == 1, "after a break the state is marked %d, want 1 (changed)",
              sim->dirty);
    cft_sim_close(&w);
}

void suite_fracture(cft *t)
{
    cft_run(t, "fracture/undeformed_no_candidate", CFT_QUICK, test_undeformed_no_candidate);
    cft_run(t, "fracture/thresholds_S1_S2", CFT_QUICK, test_thresholds);
    cft_run(t, "fracture/threshold_is_strict", CFT_QUICK, test_threshold_strict);
    cft_run(t, "fracture/threshold_strict_in_a_tie", CFT_QUICK, test_threshold_strict_in_a_tie);
    cft_run(t, "fracture/threshold_strict_per_kind", CFT_QUICK, test_threshold_strict_per_kind);
    cft_run(t, "fracture/tension_only_vs_abs", CFT_QUICK, test_tension_only);
    cft_run(t, "fracture/highest_strain_wins", CFT_QUICK, test_highest_wins);
    cft_run(t, "fracture/tie_tolerance", CFT_QUICK, test_tie_tolerance);
    cft_run(t, "fracture/mirror_pairs_lowest_index", CFT_QUICK, test_mirror_pairs);
    cft_run(t, "fracture/mirror_pair_at_spring_0", CFT_QUICK, test_mirror_pair_at_spring_0);
    cft_run(t, "fracture/break_spring_record", CFT_QUICK, test_break_spring_record);
    cft_run(t, "fracture/centre_of_undeformed_lattice", CFT_QUICK, test_undeformed_midpoint);
    cft_run(t, "fracture/first_break_central_L12H3", CFT_QUICK, test_first_break_even_small);
    cft_run(t, "fracture/first_break_central_L20H8", CFT_FULL, test_first_break_even_default);
    cft_run(t, "fracture/first_break_odd_L21H4_pair", CFT_FULL, test_first_break_odd);
    cft_run(t, "fracture/first_asymmetric_break_left", CFT_FULL, test_first_asymmetric_break);
    cft_run(t, "fracture/one_vs_until_stable", CFT_FULL, test_break_modes);
}
