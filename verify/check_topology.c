/* check_topology.c - suite "topology": pieces, completion of a crack, of peeling and of a
 * horizontal crack, and the four crack counts and the widths (docs/model.md, Outcomes and Crack
 * counts and widths; src/core/topology.c), white box through sim.h. Also peeling judged per side
 * of a crack (peel_rule = side, open choice 34).
 *
 * Hand-built broken sets: a spring is broken by setting sim->broken[s] = 1 and sim->k[s] = 0,
 * then cfi_topology_update() classifies; every case states the whole expected classification
 * (pieces, cracked, peeled, hcracked, cracks_top, cracks_through, cracks_half, cracks_pieces,
 * the widths) and cf_result_get() must report the same numbers. Cases: intact film, one and two
 * straight cuts, a cut through the top half only, a staircase crack with and without its
 * vertical steps (connectivity of broken springs on the dual lattice), all adhesion springs
 * broken (peeling), a horizontal cut above row 1 (horizontal crack), a small corner piece.
 * Real runs: t_crack, t_peel and t_hcrack are set at the timestep the condition first holds and
 * never change after; the outcome follows from (t_crack, t_peel); the widths describe the
 * current state. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "runner.h"
#include "sim.h"
#include "util.h"

static cf_sim *film(cft_sim *w, int L, int H)
{
    cf_scene s;
    cft_film_scene(&s, L, H);
    return cft_sim_open(w, &s);
}

/* Break the horizontal springs (c, j) for rows j = from..to: a straight vertical cut between
 * columns c and c+1. */
static void cut(cf_sim *sim, int c, int from, int to)
{
    int j;
    for (j = from; j <= to; j++) cft_break_by_hand(sim, cft_h_index(sim->L, c, j));
}

/* Shift every sample node right of column c by dx (opens the cuts at c). */
static void open_at(cf_sim *sim, int c, double dx)
{
    int i, j;
    for (j = 1; j <= sim->H; j++)
        for (i = c + 1; i < sim->L; i++) sim->x[cft_node(sim->L, i, j)] += dx;
}

typedef struct expect {
    int pieces, cracked, peeled, hcracked, top, through, half, cpieces;
} expect;

static void check_topo(cft *t, const char *what, cf_sim *sim, expect e, int nw, const double *w)
{
    int cracked = -1, peeled = -1, hcracked = -1, n = -1, k;
    const double *got;
    cf_result r;
    cfi_topology_update(sim, &cracked, &peeled, &hcracked);
    CFT_CHECK(t, sim->pieces == e.pieces, "%s: pieces %d, want %d", what, sim->pieces, e.pieces);
    CFT_CHECK(t, cracked == e.cracked, "%s: cracked %d, want %d", what, cracked, e.cracked);
    CFT_CHECK(t, peeled == e.peeled, "%s: peeled %d, want %d", what, peeled, e.peeled);
    CFT_CHECK(t, hcracked == e.hcracked, "%s: hcracked %d, want %d", what, hcracked, e.hcracked);
    CFT_CHECK(t, sim->cracks_top == e.top, "%s: cracks_top %d, want %d", what, sim->cracks_top, e.top);
    CFT_CHECK(t, sim->cracks_through == e.through, "%s: cracks_through %d, want %d", what,
              sim->cracks_through, e.through);
    CFT_CHECK(t, sim->cracks_half == e.half, "%s: cracks_half %d, want %d", what, sim->cracks_half,
              e.half);
    CFT_CHECK(t, sim->cracks_pieces == e.cpieces, "%s: cracks_pieces %d, want %d", what,
              sim->cracks_pieces, e.cpieces);
    cf_result_get(sim, &r);
    CFT_CHECK(t, r.pieces == e.pieces && r.cracks_top == e.top && r.cracks_through == e.through &&
                     r.cracks_half == e.half && r.cracks_pieces == e.cpieces,
              "%s: cf_result_get reports pieces %d top %d through %d half %d pieces-def %d", what,
              r.pieces, r.cracks_top, r.cracks_through, r.cracks_half, r.cracks_pieces);
    got = cf_crack_widths(sim, &n);
    CFT_CHECK(t, n == e.top, "%s: %d widths for %d top openings", what, n, e.top);
    if (w) {
        CFT_CHECK(t, n == nw, "%s: %d widths, want %d", what, n, nw);
        for (k = 0; k < n && k < nw; k++)
            CFT_CHECK(t, fabs(got[k] - w[k]) < 1e-12, "%s: width %d = %.17g, want %.17g", what, k,
                      got[k], w[k]);
    }
}

static expect ex(int pieces, int cracked, int peeled, int hcracked, int top, int through, int half,
                 int cpieces)
{
    expect e;
    e.pieces = pieces;
    e.cracked = cracked;
    e.peeled = peeled;
    e.hcracked = hcracked;
    e.top = top;
    e.through = through;
    e.half = half;
    e.cpieces = cpieces;
    return e;
}

/* ---- hand-built cases (L = 10, H = 4 unless stated; 2H = 8 nodes make a "big" piece) ------ */

static void test_intact(cft *t)
{
    cft_sim w;
    cf_sim *sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    check_topo(t, "intact", sim, ex(1, 0, 0, 0, 0, 0, 0, 0), 0, 0);
    cft_sim_close(&w);
}

static void test_one_cut(cft *t)
{
    const double want[1] = {1.25};
    cft_sim w;
    cf_sim *sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cut(sim, 4, 1, 4);
    open_at(sim, 4, 0.25);
    /* two pieces of 20 nodes, both on row 1: a crack; one opening 1.25 wide; one cluster in
     * all 4 rows */
    check_topo(t, "one straight cut", sim, ex(2, 1, 0, 0, 1, 1, 1, 1), 1, want);
    cft_sim_close(&w);
}

static void test_two_cuts(cft *t)
{
    const double want[2] = {1.25, 1.5};
    cft_sim w;
    cf_sim *sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cut(sim, 2, 1, 4);
    cut(sim, 6, 1, 4);
    open_at(sim, 2, 0.25);
    open_at(sim, 6, 0.5);
    /* pieces of 12, 16, 12 nodes: 3 pieces, cracks_pieces 3 - 1 = 2 */
    check_topo(t, "two straight cuts", sim, ex(3, 1, 0, 0, 2, 2, 2, 2), 2, want);
    cft_sim_close(&w);
}

/* A run of two adjacent broken top springs is one opening; its width spans both. */
static void test_top_run(cft *t)
{
    const double want[2] = {2.0, 1.0};
    cft_sim w;
    cf_sim *sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cft_break_by_hand(sim, cft_h_index(10, 3, 4));
    cft_break_by_hand(sim, cft_h_index(10, 4, 4));
    cft_break_by_hand(sim, cft_h_index(10, 7, 4));
    /* only the top row: clusters reach 1 row < ceil(4/2) */
    check_topo(t, "top-row openings", sim, ex(1, 0, 0, 0, 2, 0, 0, 0), 2, want);
    cft_sim_close(&w);
}

/* A cut through the top half only: an opening at the top, no split. */
static void test_half_cut(cft *t)
{
    const double want[1] = {1.5};
    cft_sim w;
    cf_sim *sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cut(sim, 4, 3, 4);
    {
        int i;
        for (i = 5; i < 10; i++) sim->x[cft_node(10, i, 4)] += 0.5;
    }
    check_topo(t, "cut through rows 3-4 of 4", sim, ex(1, 0, 0, 0, 1, 0, 1, 0), 1, want);
    cft_sim_close(&w);
    /* rows 4 only: reaches 1 < 2 rows */
    sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cut(sim, 4, 4, 4);
    check_topo(t, "cut through row 4 of 4", sim, ex(1, 0, 0, 0, 1, 0, 0, 0), 0, 0);
    cft_sim_close(&w);
    /* H = 2: two adjacent broken springs of the top row joined by the broken vertical spring
     * below the node between them, (2, 1)-(2, 2): one cluster, in one row (half of 2 rows, not
     * through), since a row counts once however many of its springs a cluster holds. Node
     * (2, 2) is cut off alone: a piece off row 1 (hcracked), too small to count. */
    sim = film(&w, 6, 2);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cut(sim, 1, 2, 2);
    cut(sim, 2, 2, 2);
    cft_break_by_hand(sim, cft_v_index(6, 2, 2, 1));
    check_topo(t, "H=2, two top springs and the vertical between", sim,
               ex(2, 0, 0, 1, 1, 0, 1, 0), 0, 0);
    cft_sim_close(&w);
    /* odd H = 3: ceil(3/2) = 2 rows make half */
    sim = film(&w, 10, 3);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cut(sim, 4, 2, 3);
    check_topo(t, "H=3, cut through rows 2-3", sim, ex(1, 0, 0, 0, 1, 0, 1, 0), 0, 0);
    cft_sim_close(&w);
    /* a cut from the bottom through rows 1-3 of 4: no top opening, half yes, through no */
    sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cut(sim, 4, 1, 3);
    check_topo(t, "cut through rows 1-3 of 4", sim, ex(1, 0, 0, 0, 0, 0, 1, 0), 0, 0);
    cft_sim_close(&w);
}

/* A staircase crack from the top at column 2 down to the bottom at column 5. On the dual lattice
 * the horizontal breaks are joined by the vertical breaks at the steps. Without one step the
 * sample holds together and the clusters fall apart into two that reach 2 rows each. */
static void staircase(cf_sim *sim, int with_all_steps)
{
    const int L = sim->L, H = sim->H;
    int j;
    for (j = H; j >= 1; j--) {
        const int c = 2 + (H - j); /* row 4: c = 2, row 3: c = 3, ... row 1: c = 5 */
        cft_break_by_hand(sim, cft_h_index(L, c, j));
        /* the step from row j+1 (cut at c-1) down to row j (cut at c): the vertical spring
         * from (c, j) to (c, j+1) */
        if (j < H && (with_all_steps || j != 2)) cft_break_by_hand(sim, cft_v_index(L, H, c, j));
    }
}

static void test_staircase(cft *t)
{
    cft_sim w;
    cf_sim *sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    staircase(sim, 1);
    /* left piece: columns 0..2 of row 4, 0..3 of row 3, 0..4 of row 2, 0..5 of row 1 = 18 nodes;
     * right piece: 22 nodes; one cluster through all rows */
    check_topo(t, "staircase", sim, ex(2, 1, 0, 0, 1, 1, 1, 1), 0, 0);
    cft_sim_close(&w);
    sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    staircase(sim, 0);
    /* the step between rows 2 and 3 is intact: one piece; clusters {rows 4, 3} and {2, 1} */
    check_topo(t, "staircase without the middle step", sim, ex(1, 0, 0, 0, 1, 0, 2, 0), 0, 0);
    cft_sim_close(&w);
}

/* Broken springs that touch only diagonally across a node are not one cluster; broken springs
 * that meet at a plaquette corner are. */
static void test_dual_adjacency(cft *t)
{
    cft_sim w;
    cf_sim *sim = film(&w, 10, 2);
    CFT_REQUIRE(t, sim, "cf_init failed");
    /* (3,2)-(4,2) and (4,1)-(5,1): their dual edges are x = 3.5 and x = 4.5, no common vertex */
    cft_break_by_hand(sim, cft_h_index(10, 3, 2));
    cft_break_by_hand(sim, cft_h_index(10, 4, 1));
    check_topo(t, "diagonal pair", sim, ex(1, 0, 0, 0, 1, 0, 2, 0), 0, 0);
    /* add the vertical (4,1)-(4,2): its dual edge y = 1.5 from x = 3.5 to 4.5 joins both */
    cft_break_by_hand(sim, cft_v_index(10, 2, 4, 1));
    check_topo(t, "diagonal pair joined by the vertical between", sim, ex(2, 1, 0, 0, 1, 1, 1, 1),
               0, 0);
    cft_sim_close(&w);
}

static void test_peeled(cft *t)
{
    cft_sim w;
    int i;
    cf_sim *sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    for (i = 0; i < 9; i++) cft_break_by_hand(sim, cft_v_index(10, 4, i, 0));
    check_topo(t, "9 of 10 adhesion springs broken", sim, ex(1, 0, 0, 0, 0, 0, 0, 0), 0, 0);
    cft_break_by_hand(sim, cft_v_index(10, 4, 9, 0));
    /* peeling is not a crack, not a horizontal crack, and no cluster: adhesion springs are in
     * none */
    check_topo(t, "all adhesion springs broken", sim, ex(1, 0, 1, 0, 0, 0, 0, 0), 0, 0);
    /* peeled and cracked */
    cut(sim, 4, 1, 4);
    check_topo(t, "peeled and cut", sim, ex(2, 1, 1, 0, 1, 1, 1, 1), 0, 0);
    cft_sim_close(&w);
}

/* A horizontal cut above row 1: the top rows come off as a piece with no node in row 1. */
static void test_horizontal_crack(cft *t)
{
    cft_sim w;
    int i;
    cf_sim *sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    for (i = 0; i < 10; i++) cft_break_by_hand(sim, cft_v_index(10, 4, i, 2)); /* rows 2 | 3 */
    /* two pieces of 20 nodes (>= 8): cracks_pieces counts it; only one piece is on row 1, so no
     * (vertical) crack; broken vertical springs reach no row */
    check_topo(t, "horizontal cut between rows 2 and 3", sim, ex(2, 0, 0, 1, 0, 0, 0, 1), 0, 0);
    cft_sim_close(&w);
    /* a horizontal cut between rows 1 and 2: rows 2..4 come off; row 1 alone stays on the
     * substrate */
    sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    for (i = 0; i < 10; i++) cft_break_by_hand(sim, cft_v_index(10, 4, i, 1));
    check_topo(t, "horizontal cut between rows 1 and 2", sim, ex(2, 0, 0, 1, 0, 0, 0, 1), 0, 0);
    cft_sim_close(&w);
    /* a partial horizontal cut does not split */
    sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    for (i = 0; i < 9; i++) cft_break_by_hand(sim, cft_v_index(10, 4, i, 1));
    check_topo(t, "9 of 10 verticals 1|2 broken", sim, ex(1, 0, 0, 0, 0, 0, 0, 0), 0, 0);
    cft_sim_close(&w);
    /* a flake: a top corner cut off by a vertical and a horizontal cut */
    sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cut(sim, 2, 4, 4);
    for (i = 0; i < 3; i++) cft_break_by_hand(sim, cft_v_index(10, 4, i, 3));
    /* the flake has 3 nodes (< 8) */
    check_topo(t, "top-corner flake", sim, ex(2, 0, 0, 1, 1, 0, 0, 0), 0, 0);
    cft_sim_close(&w);
}

/* A piece smaller than 2H nodes is a piece but does not count for cracks_pieces. */
static void test_small_piece(cft *t)
{
    cft_sim w;
    cf_sim *sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cut(sim, 1, 1, 4); /* columns 0-1: exactly 2H = 8 nodes count */
    check_topo(t, "columns 0-1 cut off (8 nodes)", sim, ex(2, 1, 0, 0, 1, 1, 1, 1), 0, 0);
    cft_sim_close(&w);
    sim = film(&w, 10, 4);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cut(sim, 0, 1, 4); /* column 0 alone: 4 nodes < 8 */
    check_topo(t, "column 0 cut off", sim, ex(2, 1, 0, 0, 1, 1, 1, 0), 0, 0);
    cut(sim, 1, 1, 4); /* column 1 too: top springs 0 and 1 are one run, two clusters */
    check_topo(t, "columns 0 and 1 cut off", sim, ex(3, 1, 0, 0, 1, 2, 2, 0), 0, 0);
    cut(sim, 5, 1, 4); /* pieces 4, 4, 16, 16 */
    check_topo(t, "and a cut at 5", sim, ex(4, 1, 0, 0, 2, 3, 3, 1), 0, 0);
    cft_sim_close(&w);
}

/* H = 1: one row; a cut through it is through, half and top at once. */
static void test_single_row(cft *t)
{
    cft_sim w;
    cf_sim *sim = film(&w, 6, 1);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cut(sim, 2, 1, 1);
    check_topo(t, "H=1 cut", sim, ex(2, 1, 0, 0, 1, 1, 1, 1), 0, 0);
    cft_sim_close(&w);
    /* one node cut off: 1 < 2H = 2 nodes, so only the other piece (5 nodes) counts */
    sim = film(&w, 6, 1);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cut(sim, 0, 1, 1);
    check_topo(t, "H=1, node 0 cut off", sim, ex(2, 1, 0, 0, 1, 1, 1, 0), 0, 0);
    cft_sim_close(&w);
    /* L = 2 cut in two: no piece of 2 nodes, cracks_pieces 0 (not -1) */
    sim = film(&w, 2, 1);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cut(sim, 0, 1, 1);
    check_topo(t, "L=2 H=1 cut in two", sim, ex(2, 1, 0, 0, 1, 1, 1, 0), 0, 0);
    cft_sim_close(&w);
}

/* ---- outcome logic --------------------------------------------------------------------- */

static void test_outcome(cft *t)
{
    static const struct { int tc, tp; cf_outcome want; } cases[] = {
        {0, 0, CF_OUTCOME_NONE}, {5, 0, CF_OUTCOME_CRACK}, {0, 5, CF_OUTCOME_PEEL},
        {5, 5, CF_OUTCOME_BOTH}, {3, 7, CF_OUTCOME_CRACK}, {7, 3, CF_OUTCOME_PEEL},
        {1, 2, CF_OUTCOME_CRACK}, {2, 1, CF_OUTCOME_PEEL},
    };
    cft_sim w;
    int k;
    cf_sim *sim = film(&w, 6, 2);
    CFT_REQUIRE(t, sim, "cf_init failed");
    for (k = 0; k < (int)(sizeof cases / sizeof cases[0]); k++) {
        cf_result r;
        sim->t_crack = cases[k].tc;
        sim->t_peel = cases[k].tp;
        sim->t_hcrack = 9;
        cf_result_get(sim, &r);
        CFT_CHECK(t, r.outcome == (int32_t)cases[k].want, "t_crack %d t_peel %d: outcome %s, want %s",
                  cases[k].tc, cases[k].tp, cf_outcome_name(r.outcome),
                  cf_outcome_name(cases[k].want));
        CFT_CHECK(t, r.t_crack == cases[k].tc && r.t_peel == cases[k].tp && r.t_hcrack == 9,
                  "cf_result_get copies t_crack/t_peel/t_hcrack wrongly");
    }
    CFT_CHECK(t, !strcmp(cf_outcome_name(CF_OUTCOME_CRACK), "crack") &&
                     !strcmp(cf_outcome_name(CF_OUTCOME_PEEL), "peel") &&
                     !strcmp(cf_outcome_name(CF_OUTCOME_BOTH), "both") &&
                     !strcmp(cf_outcome_name(CF_OUTCOME_NONE), "none"),
              "outcome names");
    cft_sim_close(&w);
}

/* ---- completion timesteps in real runs ------------------------------------------------- */

/* Step scene s to timestep `steps` (or its end); after every step recompute the classification
 * of the current broken set and check that t_crack / t_peel / t_hcrack were set at exactly the
 * first timestep at which their condition held, and not changed after. */
static void completion_run(cft *t, const char *what, cf_scene *s, int steps, int want_crack,
                           int want_peel, int want_hcrack)
{
    cft_sim w;
    cf_sim *sim = cft_sim_open(&w, s);
    int first_c = 0, first_p = 0, first_h = 0;
    CFT_REQUIRE(t, sim, "%s: cf_init failed", what);
    while (sim->T < steps && !sim->done) {
        int c, p, h;
        cf_status st = cf_step(sim);
        CFT_REQUIRE(t, st == CF_OK, "%s: cf_step T=%d: %s", what, sim->T, cf_status_name(st));
        cfi_topology_update(sim, &c, &p, &h);
        if (c && !first_c) first_c = sim->T;
        if (p && !first_p) first_p = sim->T;
        if (h && !first_h) first_h = sim->T;
        CFT_CHECK(t, sim->t_crack == first_c, "%s: after T=%d t_crack = %d, condition first held "
                  "at %d", what, sim->T, sim->t_crack, first_c);
        CFT_CHECK(t, sim->t_peel == first_p, "%s: after T=%d t_peel = %d, condition first held at "
                  "%d", what, sim->T, sim->t_peel, first_p);
        CFT_CHECK(t, sim->t_hcrack == first_h, "%s: after T=%d t_hcrack = %d, condition first "
                  "held at %d", what, sim->T, sim->t_hcrack, first_h);
        if (t->current_failed) break;
    }
    /* the scenes are chosen so that each event of interest happens */
    CFT_CHECK(t, !want_crack || first_c > 0, "%s: no crack within %d timesteps", what, sim->T);
    CFT_CHECK(t, !want_peel || first_p > 0, "%s: no peeling within %d timesteps", what, sim->T);
    CFT_CHECK(t, !want_hcrack || first_h > 0, "%s: no horizontal crack within %d timesteps", what,
              sim->T);
    if (t->verbose)
        printf("    %s: T=%d t_crack %d t_peel %d t_hcrack %d\n", what, sim->T, sim->t_crack,
               sim->t_peel, sim->t_hcrack);
    cft_sim_close(&w);
}

static void test_completion_crack(cft *t)
{
    cf_scene s;
    cft_small_film(&s);
    completion_run(t, "L12 H3 crack", &s, 12, 1, 0, 0);
}

static void test_completion_peel(cft *t)
{
    cf_scene s;
    cft_small_film(&s);
    s.S2 = 0.01; /* cracks at T = 5, peels at T = 17 */
    completion_run(t, "L12 H3 S2=0.01 crack then peel", &s, 20, 1, 1, 0);
}

static void test_completion_hcrack(cft *t)
{
    cf_scene s;
    cft_film_scene(&s, 10, 5);
    completion_run(t, "L10 H5 crack and horizontal crack", &s, 18, 1, 0, 1);
}

/* Once set, t_peel is never overwritten. A real run peels last (a film floating free of its
 * substrate rarely breaks again), so the film is peeled by hand before timestep 1: completion is
 * recorded in the first timestep that breaks a spring (T=3), and the breaks that follow (T=4, 5:
 * the central cut) must leave t_peel alone. */
static void test_peel_kept(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int i, first_break = 0;
    cft_small_film(&s);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    for (i = 0; i < 12; i++) cft_break_by_hand(sim, cft_v_index(12, 3, i, 0));
    while (sim->T < 8) {
        CFT_REQUIRE(t, cf_step(sim) == CF_OK, "cf_step T=%d", sim->T);
        if (sim->n_breaks && !first_break) first_break = sim->T;
    }
    CFT_REQUIRE(t, first_break && sim->n_breaks >= 2 &&
                       sim->history[sim->n_breaks - 1].timestep > first_break,
                "set-up: no break after the first (breaks %d)", sim->n_breaks);
    CFT_CHECK(t, sim->t_peel == first_break, "t_peel %d, want %d (the first timestep that "
              "recorded completion); later breaks at T=%d overwrote it?", sim->t_peel, first_break,
              sim->history[sim->n_breaks - 1].timestep);
    cft_sim_close(&w);
}

/* Compare cf_crack_widths() with the gaps of the top-row openings in the current positions. */
static void check_widths_now(cft *t, const char *what, const cf_sim *sim, int T_last)
{
    const int L = sim->L, top = sim->H * L;
    const unsigned char *brk_top = sim->broken + (sim->H - 1) * (L - 1);
    const double *x = cf_positions_x(sim), *got;
    int i = 0, k = 0, n = 0;
    got = cf_crack_widths(sim, &n);
    while (i < L - 1) {
        int first;
        if (!brk_top[i]) { i++; continue; }
        first = i;
        while (i < L - 1 && brk_top[i]) i++;
        if (k < n)
            CFT_CHECK(t, got[k] == x[top + i] - x[top + first], "%s: T=%d (last break at T=%d): "
                      "width %d reported %.9f, current gap between nodes %d and %d is %.9f", what,
                      sim->T, T_last, k, got[k], first, i, x[top + i] - x[top + first]);
        k++;
    }
    CFT_CHECK(t, k == n, "%s: %d openings, %d widths", what, k, n);
}

/* A cut made by hand before the first timestep: the timestep moves the nodes (drying, relaxing)
 * and breaks nothing, and the widths must follow the nodes. */
static void test_widths_after_step(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int c, p, h;
    cft_small_film(&s);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cut(sim, 5, 1, 3);
    cfi_topology_update(sim, &c, &p, &h);
    CFT_REQUIRE(t, sim->cracks_top == 1 && c, "set-up: cut not classified");
    check_widths_now(t, "before the first timestep", sim, 0);
    CFT_REQUIRE(t, cf_step(sim) == CF_OK, "cf_step");
    CFT_REQUIRE(t, sim->n_breaks == 0, "set-up: timestep 1 broke a spring");
    CFT_REQUIRE(t, sim->x[cft_node(12, 6, 3)] - sim->x[cft_node(12, 5, 3)] != 1.0,
                "set-up: the opening did not move");
    check_widths_now(t, "hand-made cut, after timestep 1", sim, 0);
    cft_sim_close(&w);
}

/* The widths must describe the current state: after a crack has opened and further timesteps
 * (further drying, no break) have moved the nodes, cf_crack_widths() must still be the gap
 * between the nodes that bound each top-row opening, measured on the current positions. */
static void test_widths_current(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int nb, T_last = 0;
    cft_small_film(&s);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim, "cf_init failed");
    /* run until the first opening exists, then two timesteps past the last break */
    while (sim->T < 40) {
        CFT_REQUIRE(t, cf_step(sim) == CF_OK, "cf_step failed at T=%d", sim->T);
        nb = sim->n_breaks;
        if (nb && sim->history[nb - 1].timestep == sim->T) T_last = sim->T;
        if (sim->cracks_top > 0 && sim->T >= T_last + 2) break;
    }
    CFT_REQUIRE(t, sim->cracks_top > 0, "no top opening by T=%d", sim->T);
    check_widths_now(t, "L12 H3 run", sim, T_last);
    cft_sim_close(&w);
}

/* ---- peel_rule = side --------------------------------------------------------------------- */

static void test_peel_side(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int c, p, h, i, j, rule;
    for (rule = 0; rule < 2; rule++) {
        const int side = rule == 1;
        cft_small_film(&s);
        s.peel_rule = side ? CF_PEEL_SIDE : CF_PEEL_ALL;
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != 0, "no workspace");
        /* no crack, every adhesion spring but the rightmost broken: not peeled by either rule */
        for (i = 0; i < sim->L - 1; i++) cft_break_by_hand(sim, sim->n_horizontal + i);
        cfi_topology_update(sim, &c, &p, &h);
        CFT_CHECK(t, !c && !p, "%s: one spring holds: cracked %d peeled %d", side ? "side" : "all",
                  c, p);
        /* a straight cut between columns 3 and 4: the left side (columns 0..3) is held by
         * nothing, the right side by the last adhesion spring */
        for (j = 1; j <= sim->H; j++) cft_break_by_hand(sim, (j - 1) * (sim->L - 1) + 3);
        cfi_topology_update(sim, &c, &p, &h);
        CFT_CHECK(t, c && p == side, "%s: left side lifted: cracked %d peeled %d, want %d",
                  side ? "side" : "all", c, p, side);
        /* the last adhesion spring too: peeled by both rules */
        cft_break_by_hand(sim, sim->n_horizontal + sim->L - 1);
        cfi_topology_update(sim, &c, &p, &h);
        CFT_CHECK(t, p == 1, "%s: all adhesion broken, peeled %d", side ? "side" : "all", p);
        cft_sim_close(&w);
    }
    /* a piece above a horizontal crack has no node in row 1: it is not a lifted side */
    cft_small_film(&s);
    s.peel_rule = CF_PEEL_SIDE;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    for (i = 0; i < sim->L; i++) cft_break_by_hand(sim, sim->n_horizontal + 2 * sim->L + i); /* rows 2-3 */
    cfi_topology_update(sim, &c, &p, &h);
    CFT_CHECK(t, h && !p && !c, "horizontal crack: hcracked %d peeled %d cracked %d", h, p, c);
    cft_sim_close(&w);
}

/* Each row-1 node is held by its own adhesion spring (peel_rule = side): a 4 x 1 film cut in
 * two pieces of 2 nodes by the spring (1, 1); first the right piece's two adhesion springs
 * broken, then (another film) the left piece's: each time that piece is held by nothing, so
 * peeled, while the other piece holds. Both pieces are on row 1 (a crack), the one opening is
 * in the top row (H = 1), one cluster spans the 1 row, and both pieces have 2H = 2 nodes. And
 * a 6 x 2 film classified once before its left piece lifts: what the first classification
 * left in the scratch arrays does not count. */
static void test_peel_side_own_spring(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int side;
    for (side = 0; side < 2; side++) {
        cft_film_scene(&s, 4, 1);
        s.peel_rule = CF_PEEL_SIDE;
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != 0, "no workspace");
        cut(sim, 1, 1, 1);
        cft_break_by_hand(sim, cft_v_index(4, 1, side ? 0 : 2, 0));
        cft_break_by_hand(sim, cft_v_index(4, 1, side ? 1 : 3, 0));
        check_topo(t, side ? "left piece's adhesion broken" : "right piece's adhesion broken",
                   sim, ex(2, 1, 1, 0, 1, 1, 1, 1), 0, 0);
        cft_sim_close(&w);
    }
    /* peel_rule = all: the leftmost adhesion spring alone still holds the film */
    cft_film_scene(&s, 4, 1);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    for (side = 1; side < 4; side++) cft_break_by_hand(sim, cft_v_index(4, 1, side, 0));
    check_topo(t, "all but the leftmost adhesion spring broken", sim, ex(1, 0, 0, 0, 0, 0, 0, 0),
               0, 0);
    cft_sim_close(&w);
    /* the same after an earlier classification of the same sim: 6 x 2 cut at column 2 and
     * classified, then the left piece's three adhesion springs broken: the left piece lifts */
    cft_film_scene(&s, 6, 2);
    s.peel_rule = CF_PEEL_SIDE;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    cut(sim, 2, 1, 2);
    check_topo(t, "6 x 2 cut at 2", sim, ex(2, 1, 0, 0, 1, 1, 1, 1), 0, 0);
    for (side = 0; side < 3; side++) cft_break_by_hand(sim, cft_v_index(6, 2, side, 0));
    check_topo(t, "6 x 2 cut at 2, left piece's adhesion broken", sim, ex(2, 1, 1, 0, 1, 1, 1, 1),
               0, 0);
    cft_sim_close(&w);
}

/* A second classification must clear what the first left in the scratch: 4 x 2 with the top
 * row's last spring broken (one piece; the crack's cluster is dual vertex (3, 1), whose row
 * mark 2 sits where the next classification keeps node (3, 2)'s row-1 mark), then the vertical
 * spring below node (3, 2) too: that node alone is a piece without a node in row 1, a
 * horizontal crack. */
static void test_reclassify_lone_top_node(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    cft_film_scene(&s, 4, 2);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    cut(sim, 2, 2, 2);
    check_topo(t, "4 x 2, top row's last spring broken", sim, ex(1, 0, 0, 0, 1, 0, 1, 0), 0, 0);
    cft_break_by_hand(sim, cft_v_index(4, 2, 3, 1));
    check_topo(t, "4 x 2, node (3, 2) alone", sim, ex(2, 0, 0, 1, 1, 0, 1, 0), 0, 0);
    cft_sim_close(&w);
}

/* Two cracks that share no broken spring are two, also where each reaches the right edge: on a
 * 4 x 3 film the horizontal spring (1, 1) broken and the vertical springs (2, 1), (3, 1) above
 * it (a crack up row 1, then along it to the edge), the same in row 3 with (2, 2), (3, 2), and
 * (0, 3) broken too. No crack spans 2 rows (half of H = 3, rounded up): cracks_half 0,
 * cracks_through 0. Breaking (1, 2) as well joins the two through all 3 rows: 1 and 1. */
static void test_edge_joins_nothing(cft *t)
{
    static const int h[][2] = {{1, 1}, {1, 3}, {0, 3}}, v[][2] = {{2, 1}, {3, 1}, {2, 2}, {3, 2}};
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int c, k, cracked, peeled, hcracked;
    cft_film_scene(&s, 4, 3);
    for (c = 0; c < 2; c++) {
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL, "init");
        for (k = 0; k < 3; k++) cft_break_by_hand(sim, cft_h_index(4, h[k][0], h[k][1]));
        for (k = 0; k < 4; k++) cft_break_by_hand(sim, cft_v_index(4, 3, v[k][0], v[k][1]));
        if (c) cft_break_by_hand(sim, cft_h_index(4, 1, 2));
        cfi_topology_update(sim, &cracked, &peeled, &hcracked);
        CFT_CHECK(t, sim->cracks_half == c && sim->cracks_through == c,
                  "%s: cracks_half %d, cracks_through %d, want %d and %d",
                  c ? "joined by row 2" : "two cracks", sim->cracks_half, sim->cracks_through, c,
                  c);
        cft_sim_close(&w);
    }
}

/* The last column of springs counts like any other (6 x 3 film). A straight cut through the
 * last horizontal spring of every row (column 4 of 0..4), opened by 0.5: pieces of 15 and 3
 * nodes, both on row 1, so a crack; one opening at the right end of the top row, 1.5 wide (its
 * bounding nodes are columns 4 and 5); one cluster through all 3 rows; only the 15-node piece
 * has 2H = 6 nodes. The same with the adhesion spring of column 0 broken too changes none of
 * that (node (0, 1) is still held by its row). Then two cuts from the bottom through rows 1-2
 * at columns 1 and 3 with the adhesion springs of columns 2 and 3 broken between them: two
 * clusters of 2 rows each (half of H = 3, rounded up), not one: adhesion springs belong to no
 * cluster (the file's header). */
static void test_edge_column(cft *t)
{
    const double want[1] = {1.5};
    cft_sim w;
    cf_sim *sim;
    int c;
    for (c = 0; c < 2; c++) {
        sim = film(&w, 6, 3);
        CFT_REQUIRE(t, sim, "cf_init failed");
        cut(sim, 4, 1, 3);
        open_at(sim, 4, 0.5);
        if (c) cft_break_by_hand(sim, cft_v_index(6, 3, 0, 0));
        check_topo(t, c ? "cut at the last column, adhesion 0 broken" : "cut at the last column",
                   sim, ex(2, 1, 0, 0, 1, 1, 1, 0), 1, want);
        cft_sim_close(&w);
    }
    sim = film(&w, 6, 3);
    CFT_REQUIRE(t, sim, "cf_init failed");
    cut(sim, 1, 1, 2);
    cut(sim, 3, 1, 2);
    cft_break_by_hand(sim, cft_v_index(6, 3, 2, 0));
    cft_break_by_hand(sim, cft_v_index(6, 3, 3, 0));
    check_topo(t, "two cuts from the bottom joined by broken adhesion springs", sim,
               ex(1, 0, 0, 0, 0, 0, 2, 0), 0, 0);
    cft_sim_close(&w);
}

/* The dual vertex at the right edge of one row is not the one at the left edge of the next
 * (dual vertices (a, c), a = 0..L: L + 1 of them to a row). On a 4 x 3 film, crack A is the
 * horizontal spring (1, 1) and the vertical springs (2, 1), (3, 1) above it: up row 1, then
 * along it to the right edge, ending at dual vertex (4, 1). Crack B is the vertical spring
 * (0, 2) and the horizontal spring (0, 3): from the left edge at dual vertex (0, 2) up through
 * row 3. They share no vertex, so each reaches one row: no crack spans 2 rows (half of H = 3,
 * rounded up), cracks_half 0 and cracks_through 0. Joined, they would reach rows 1 and 3. */
static void test_row_ends_apart(cft *t)
{
    static const int h[][2] = {{1, 1}, {0, 3}}, v[][2] = {{2, 1}, {3, 1}, {0, 2}};
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int k, cracked, peeled, hcracked;
    cft_film_scene(&s, 4, 3);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != NULL, "init");
    for (k = 0; k < 2; k++) cft_break_by_hand(sim, cft_h_index(4, h[k][0], h[k][1]));
    for (k = 0; k < 3; k++) cft_break_by_hand(sim, cft_v_index(4, 3, v[k][0], v[k][1]));
    cfi_topology_update(sim, &cracked, &peeled, &hcracked);
    CFT_CHECK(t, sim->cracks_half == 0 && sim->cracks_through == 0,
              "cracks_half %d, cracks_through %d, want 0 and 0 (two cracks of one row each)",
              sim->cracks_half, sim->cracks_through);
    cft_sim_close(&w);
}

/* The classification reads only what the core wrote: the same cut in a workspace first filled
 * with 0x00 and with 0xa5 bytes classifies alike (clayfilm.h, DETERMINISM: every result is a
 * function of the scene alone), and so it does with the entries of widths past n_widths (which
 * nothing reads; a checkpoint carries only n_widths of them) filled after cf_init too. A 6 x 2
 * film, whose (L + 1)(H + 1) = 21 dual vertices leave padding after the scratch arrays, cut
 * straight through at columns 1 and 3: three pieces of 4 nodes (2H), two cracks through both
 * rows, two top openings. */
static void test_workspace_bytes_ignored(cft *t)
{
    cf_scene s;
    size_t need = 0;
    int fill;
    cft_film_scene(&s, 6, 2);
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &need) == CF_OK, "workspace size");
    for (fill = 0; fill < 2; fill++) {
        unsigned char *mem = malloc(need);
        cf_sim *sim = NULL;
        CFT_REQUIRE(t, mem != NULL, "malloc");
        memset(mem, fill ? 0xa5 : 0x00, need);
        CFT_REQUIRE(t, cf_init(&s, mem, need, &sim) == CF_OK, "cf_init");
        if (fill)
            memset(sim->widths + sim->n_widths, 0xa5,
                   (size_t)(s.L - sim->n_widths) * sizeof(double));
        cut(sim, 1, 1, 2);
        cut(sim, 3, 1, 2);
        check_topo(t, fill ? "cuts at 1 and 3, workspace of 0xa5" : "cuts at 1 and 3, workspace "
                   "of 0x00", sim, ex(3, 1, 0, 0, 2, 2, 2, 2), 0, 0);
        free(mem);
    }
}

/* The topology's union-find arrays are scratch (sim.h: parent, and scratch twice its length):
 * each classification writes every entry it reads, so what a call left there, or any other
 * bytes, cannot change the next one. After cf_init (whose classification leaves its own values
 * there), parent and scratch (their whole (L + 1)(H + 1) and 2 (L + 1)(H + 1) ints) are filled
 * with a canary, 0x5a or 0xa5 bytes (a large positive and a large negative int), and a 10 x 4
 * film is classified with the cases of topology/small_pieces whose first piece, rooted at node
 * (0, 1), is just below or at 2H = 8 nodes: column 0 cut off (4 nodes: no "big" piece but the
 * rest), then columns 0-1 (8 nodes: two big pieces). */
static void test_scratch_bytes_ignored(cft *t)
{
    static const unsigned char canary[2] = {0x5a, 0xa5};
    static const int big[2] = {0, 1}; /* cracks_pieces with columns 0..c cut off */
    const size_t nuf = (size_t)(10 + 1) * (4 + 1);
    int fill, c;
    for (fill = 0; fill < 2; fill++)
        for (c = 0; c < 2; c++) {
            cft_sim w;
            cf_sim *sim = film(&w, 10, 4);
            char what[96];
            CFT_REQUIRE(t, sim, "cf_init failed");
            memset(sim->parent, canary[fill], nuf * sizeof(int));
            memset(sim->scratch, canary[fill], 2 * nuf * sizeof(int));
            cut(sim, c, 1, 4);
            sprintf(what, "columns 0..%d cut off, scratch of 0x%02x", c, canary[fill]);
            check_topo(t, what, sim, ex(2, 1, 0, 0, 1, 1, 1, big[c]), 0, 0);
            cft_sim_close(&w);
        }
}

void suite_topology(cft *t)
{
    cft_run(t, "topology/intact", CFT_QUICK, test_intact);
    cft_run(t, "topology/one_straight_cut", CFT_QUICK, test_one_cut);
    cft_run(t, "topology/two_straight_cuts", CFT_QUICK, test_two_cuts);
    cft_run(t, "topology/top_row_runs", CFT_QUICK, test_top_run);
    cft_run(t, "topology/partial_cuts", CFT_QUICK, test_half_cut);
    cft_run(t, "topology/staircase_dual_clusters", CFT_QUICK, test_staircase);
    cft_run(t, "topology/dual_adjacency", CFT_QUICK, test_dual_adjacency);
    cft_run(t, "topology/edge_joins_nothing", CFT_QUICK, test_edge_joins_nothing);
    cft_run(t, "topology/row_ends_apart", CFT_QUICK, test_row_ends_apart);
    cft_run(t, "topology/edge_column", CFT_QUICK, test_edge_column);
    cft_run(t, "topology/workspace_bytes_ignored", CFT_QUICK, test_workspace_bytes_ignored);
    cft_run(t, "topology/scratch_bytes_ignored", CFT_QUICK, test_scratch_bytes_ignored);
    cft_run(t, "topology/peeled", CFT_QUICK, test_peeled);
    cft_run(t, "topology/horizontal_crack", CFT_QUICK, test_horizontal_crack);
    cft_run(t, "topology/small_pieces", CFT_QUICK, test_small_piece);
    cft_run(t, "topology/single_row", CFT_QUICK, test_single_row);
    cft_run(t, "topology/outcome_logic", CFT_QUICK, test_outcome);
    cft_run(t, "topology/peel_side", CFT_QUICK, test_peel_side);
    cft_run(t, "topology/peel_side_own_spring", CFT_QUICK, test_peel_side_own_spring);
    cft_run(t, "topology/reclassify_lone_top_node", CFT_QUICK, test_reclassify_lone_top_node);
    cft_run(t, "topology/widths_follow_nodes", CFT_QUICK, test_widths_after_step);
    cft_run(t, "topology/widths_of_final_state_run", CFT_FULL, test_widths_current);
    cft_run(t, "topology/t_crack_first_timestep", CFT_FULL, test_completion_crack);
    cft_run(t, "topology/t_peel_first_timestep", CFT_FULL, test_completion_peel);
    cft_run(t, "topology/t_hcrack_first_timestep", CFT_FULL, test_completion_hcrack);
    cft_run(t, "topology/t_peel_not_overwritten", CFT_FULL, test_peel_kept);
}
