/* check_drying.c - suite "drying" (docs/model.md, Drying): the deterministic exp/log against
 * the host libm, the drying law d_n = exp(b (r^-n - 1) / ln r) against its libm evaluation and
 * the digits docs/model.md prints, the saturation step, the layer front with its t_d lag, and
 * the front-only schedule (dry_schedule = front, open choice 32) against the schedule written
 * out by hand (white box, through sim.h).
 *
 * libm is the independent oracle here: glibc's exp and log are accurate to well under 1 ulp, so
 * "within 1 ulp of libm" bounds cf_exp/cf_log's own error by about 1.5 ulp in the worst case and
 * catches any wrong coefficient, reduction or scaling step (those cost many ulps). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "runner.h"
#include "sim.h"
#include "util.h"

#define B_PAPER 0.05
#define R_PAPER 1.1

/* Distance in ulps between two finite doubles (or equal infinities): the difference of their
 * positions on the ordered line of doubles. NaN gives a huge distance unless both are NaN. */
static int64_t ordered(double d)
{
    int64_t i;
    memcpy(&i, &d, sizeof i);
    return i < 0 ? INT64_MIN - i : i;
}

static int64_t ulps(double a, double b)
{
    int64_t d;
    if (a != a || b != b) return (a != a && b != b) ? 0 : INT64_MAX;
    d = ordered(a) - ordered(b);
    return d < 0 ? -d : d;
}

/* ulp statistics over one range. */
typedef struct ulp_stats {
    long n, exact, one, worse;
    int64_t max;
    double worst_x;
} ulp_stats;

static void stats_add(ulp_stats *s, double x, double got, double want)
{
    const int64_t u = ulps(got, want);
    s->n++;
    if (u == 0) s->exact++;
    else if (u == 1) s->one++;
    else s->worse++;
    if (u > s->max) { s->max = u; s->worst_x = x; }
}

/* Figures are printed when CFT_VERBOSE is set in the environment (or on a failure). */
static void stats_report(cft *t, const char *what, const ulp_stats *s)
{
    if (t->verbose || s->worse)
        printf("    %s: %ld points, %ld exact, %ld at 1 ulp, %ld worse (max %lld ulp at %.17g)\n",
               what, s->n, s->exact, s->one, s->worse, (long long)s->max, s->worst_x);
}

/* Sweep cf_exp over [lo, hi] with n + 1 evenly spaced points. */
static void sweep_exp(cft *t, const char *what, double lo, double hi, long n)
{
    ulp_stats s;
    long i;
    memset(&s, 0, sizeof s);
    for (i = 0; i <= n; i++) {
        const double x = lo + (hi - lo) * ((double)i / (double)n);
        stats_add(&s, x, cf_exp(x), exp(x));
    }
    stats_report(t, what, &s);
    CFT_CHECK(t, s.max <= 1, "cf_exp on %s: %ld points off by more than 1 ulp, worst %lld ulp "
              "at x = %.17g", what, s.worse, (long long)s.max, s.worst_x);
}

/* Sweep cf_log over [lo, hi] geometrically (evenly in log x) with n + 1 points. */
static void sweep_log_geometric(cft *t, const char *what, double lo, double hi, long n)
{
    ulp_stats s;
    const double llo = log(lo), span = log(hi) - llo;
    long i;
    memset(&s, 0, sizeof s);
    for (i = 0; i <= n; i++) {
        const double x = exp(llo + span * ((double)i / (double)n));
        stats_add(&s, x, cf_log(x), log(x));
    }
    stats_report(t, what, &s);
    CFT_CHECK(t, s.max <= 1, "cf_log on %s: %ld points off by more than 1 ulp, worst %lld ulp "
              "at x = %.17g", what, s.worse, (long long)s.max, s.worst_x);
}

static void sweep_log_linear(cft *t, const char *what, double lo, double hi, long n)
{
    ulp_stats s;
    long i;
    memset(&s, 0, sizeof s);
    for (i = 0; i <= n; i++) {
        const double x = lo + (hi - lo) * ((double)i / (double)n);
        stats_add(&s, x, cf_log(x), log(x));
    }
    stats_report(t, what, &s);
    CFT_CHECK(t, s.max <= 1, "cf_log on %s: %ld points off by more than 1 ulp, worst %lld ulp "
              "at x = %.17g", what, s.worse, (long long)s.max, s.worst_x);
}

static double from_bits(uint64_t u)
{
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

/* ---------------------------------------------------------------------------------------- */

static void test_exp_drying_range(cft *t)
{
    /* the drying law calls exp on -n ln r (n = 0..400: [-38.2, 0]) and on b (p - 1) / ln r
     * in [-b / ln r, 0] = [-0.525, 0] */
    sweep_exp(t, "[-40, 0]", -40.0, 0.0, 200000);
    sweep_exp(t, "[-0.6, 0.6]", -0.6, 0.6, 200000);
    sweep_exp(t, "[-1e-8, 1e-8] (tiny-argument branch)", -1e-8, 1e-8, 20000);
}

static void test_exp_full_range(cft *t)
{
    ulp_stats s;
    uint64_t seed = 12345;
    long i;
    sweep_exp(t, "[-745.2, 709.79] (full domain, subnormal results included)", -745.2, 709.79,
              4000000);
    sweep_exp(t, "[-2, 2]", -2.0, 2.0, 2000000);
    /* random doubles of every magnitude below the overflow threshold */
    memset(&s, 0, sizeof s);
    for (i = 0; i < 1000000; i++) {
        double x = from_bits(cft_lcg_next(&seed));
        if (x != x || fabs(x) > 709.78) continue;
        stats_add(&s, x, cf_exp(x), exp(x));
    }
    stats_report(t, "random bit patterns", &s);
    CFT_CHECK(t, s.max <= 1, "cf_exp on random doubles: worst %lld ulp at %.17g", (long long)s.max,
              s.worst_x);
    /* dense near the branch points: overflow (k = 1024, the scaled y must stay below 1),
     * the switch to the subnormal path (k = -1021, x ~ -707.7) and underflow */
    sweep_exp(t, "[709, 709.7827128933839] (below overflow)", 709.0, 709.782712893383973096,
              200000);
    sweep_exp(t, "[-709, -706] (k = -1021 switch)", -709.0, -706.0, 200000);
    sweep_exp(t, "[-745.1332191019411, -744] (last subnormals)", -745.13321910194110842, -744.0,
              200000);
    {
        double x = 709.782712893383973096;
        int q;
        for (q = 0; q < 1000; q++, x = nextafter(x, 0.0))
            CFT_CHECK(t, ulps(cf_exp(x), exp(x)) <= 1, "cf_exp(%.17g) = %.17g, libm %.17g", x,
                      cf_exp(x), exp(x));
    }
}

static void test_log_drying_range(cft *t)
{
    sweep_log_linear(t, "[0.5, 2]", 0.5, 2.0, 300000);
    sweep_log_linear(t, "[1, 1.2] (r of the paper)", 1.0, 1.2, 100000);
    sweep_log_linear(t, "[1 - 2^-18, 1 + 2^-18] (short-series branch)", 1.0 - 1.0 / 262144.0,
                     1.0 + 1.0 / 262144.0, 100000);
    CFT_CHECK(t, cf_log(1.0) == 0.0, "cf_log(1) = %.17g", cf_log(1.0));
}

static void test_log_full_range(cft *t)
{
    ulp_stats s;
    uint64_t seed = 987654321;
    long i;
    sweep_log_geometric(t, "[2^-1074, 2^1023] (all magnitudes, subnormals included)",
                        4.9406564584124654e-324, 8.98846567431158e307, 4000000);
    sweep_log_linear(t, "[0.25, 4]", 0.25, 4.0, 2000000);
    memset(&s, 0, sizeof s);
    for (i = 0; i < 1000000; i++) {
        const double x = from_bits(cft_lcg_next(&seed) >> 1); /* positive: sign bit clear */
        if (x != x || x == HUGE_VAL || x == 0.0) continue;
        stats_add(&s, x, cf_log(x), log(x));
    }
    stats_report(t, "random positive bit patterns", &s);
    CFT_CHECK(t, s.max <= 1, "cf_log on random doubles: worst %lld ulp at %.17g", (long long)s.max,
              s.worst_x);
}

/* The special cases of cf_exp and cf_log, each a branch of its own that the drying law never
 * reaches: NaN, overflow, underflow, a subnormal result (exp) or argument (log), 0, a negative
 * argument, infinities, and the short series near a power of two other than 1. Cheap, so in the
 * quick tier; the full-domain sweeps above pass through most of them again. */
static void test_exp_log_special(cft *t)
{
    static const double sub_exp[] = {-708.5, -720.0, -740.0, -745.0};
    static const double near_pow2[] = {2.0000000019, 0.50000000001, 1024.0000002, 0.2500000001};
    size_t i;
    CFT_CHECK(t, cf_exp(709.78) == exp(709.78), "exp(709.78)");
    CFT_CHECK(t, cf_exp(710.0) == HUGE_VAL, "cf_exp(710) = %g, want inf", cf_exp(710.0));
    CFT_CHECK(t, cf_exp(-746.0) == 0.0, "cf_exp(-746) = %g, want 0", cf_exp(-746.0));
    CFT_CHECK(t, cf_exp(0.0) == 1.0 && cf_exp(-0.0) == 1.0, "cf_exp(0) = %.17g", cf_exp(0.0));
    CFT_CHECK(t, cf_exp(NAN) != cf_exp(NAN), "cf_exp(NaN) is not NaN");
    CFT_CHECK(t, cf_exp(-HUGE_VAL) == 0.0 && cf_exp(HUGE_VAL) == HUGE_VAL, "cf_exp(+-inf)");
    for (i = 0; i < sizeof sub_exp / sizeof sub_exp[0]; i++)
        CFT_CHECK(t, ulps(cf_exp(sub_exp[i]), exp(sub_exp[i])) <= 1 && cf_exp(sub_exp[i]) < DBL_MIN,
                  "cf_exp(%g) = %.17g (subnormal), libm %.17g", sub_exp[i], cf_exp(sub_exp[i]),
                  exp(sub_exp[i]));
    CFT_CHECK(t, ulps(cf_log(DBL_MAX), log(DBL_MAX)) <= 1, "cf_log(DBL_MAX)");
    CFT_CHECK(t, ulps(cf_log(DBL_MIN), log(DBL_MIN)) <= 1, "cf_log(DBL_MIN)");
    CFT_CHECK(t, ulps(cf_log(nextafter(1.0, 2.0)), log(nextafter(1.0, 2.0))) <= 1, "cf_log(1+)");
    CFT_CHECK(t, ulps(cf_log(nextafter(1.0, 0.0)), log(nextafter(1.0, 0.0))) <= 1, "cf_log(1-)");
    CFT_CHECK(t, cf_log(0.0) == -HUGE_VAL, "cf_log(0) = %g, want -inf", cf_log(0.0));
    CFT_CHECK(t, cf_log(-1.0) != cf_log(-1.0), "cf_log(-1) is not NaN");
    CFT_CHECK(t, cf_log(HUGE_VAL) == HUGE_VAL, "cf_log(inf)");
    CFT_CHECK(t, cf_log(NAN) != cf_log(NAN), "cf_log(NaN) is not NaN");
    CFT_CHECK(t, ulps(cf_log(4.9406564584124654e-324), log(4.9406564584124654e-324)) <= 1,
              "cf_log(min subnormal)");
    CFT_CHECK(t, ulps(cf_log(1e-310), log(1e-310)) <= 1, "cf_log(1e-310)");
    for (i = 0; i < sizeof near_pow2 / sizeof near_pow2[0]; i++)
        CFT_CHECK(t, ulps(cf_log(near_pow2[i]), log(near_pow2[i])) <= 1,
                  "cf_log(%.17g) = %.17g, libm %.17g", near_pow2[i], cf_log(near_pow2[i]),
                  log(near_pow2[i]));
}

/* cf_exp's underflow edge: the double x0 = -745.13321910194110842 is the first argument at
 * which cf_exp stops returning 0 (clayfilm.h: "0 below -745.1332"). It lies 9.9e-14 above
 * -1075 ln 2 = -745.13321910194120762 (bc -l: x0 = -6554261109157969 / 2^43), so e^x0 is
 * 2^-1075 (1 + 9.9e-14), just above half the smallest subnormal 2^-1074: rounded to nearest
 * it is 2^-1074, not 0. One double lower (x0 - 1.1e-13) is below -1075 ln 2, where e^x is
 * under half of 2^-1074 and the answer is 0. */
static void test_exp_underflow_edge(cft *t)
{
    const double x0 = -745.13321910194110842, tiny = from_bits(1); /* 2^-1074 */
    CFT_CHECK(t, cf_exp(x0) == tiny, "cf_exp(%.17g) = %a, want 2^-1074 (e^x0 is just above "
              "2^-1075)", x0, cf_exp(x0));
    CFT_CHECK(t, cf_exp(nextafter(x0, -HUGE_VAL)) == 0.0, "cf_exp(%.17g) = %a, want 0",
              nextafter(x0, -HUGE_VAL), cf_exp(nextafter(x0, -HUGE_VAL)));
}

/* detmath.c is fdlibm's e_log.c, so cf_log gives fdlibm's bits, not only an answer within
 * 1 ulp. Check them beside fdlibm's two special branches, where the paths round differently
 * (each within 1 ulp), with x given by its top 20 mantissa bits hx:
 *  - the short series, taken for hx = 0x00000, 0xfffff, 0xffffe (|f| < 2^-20 around 1):
 *    x = 1 + 9 2^-25 and 1 + 2669 2^-32 (hx 0x00000, in it), x = 1 - 4413 2^-32 and
 *    1 - 5030 2^-32 (hx 0xffffd, just outside: the full polynomial), x = 1 + 5343 2^-32
 *    (hx 0x00001, outside), 1 - 1863 2^-31 (hx 0xffffe, in) and 1 - 15 2^-25 (hx 0xfffff, in);
 *  - the half-square form, taken for hx in [0x6147a, 0x6b851] (mantissa 1.38..1.42, near
 *    sqrt 2): x = 1.380859375 = 707/512 and 1.3974609375 = 5724/4096 (k = 0),
 *    0.705078125 = 361/512 and 0.6907958984375 = 5659/8192 (mantissas 1.41 and 1.38 with
 *    k = -1); and at the ends of the range, hx = 0x61479 (out), 0x6147a (in), 0x6b851 (in),
 *    0x6b852 (out): x = 1 + 0x614796 2^-24, 1 + 0x6147a04 2^-28, 1 + 0x6b85102 2^-28,
 *    1 + 0x6b8520b 2^-28;
 *  - the choice between x and x / 2, made at hx = 0x6a09c (x > 1.41421 keeps x / 2):
 *    x = 1 + 0x6a09b78 2^-28 (hx 0x6a09b, kept) and 1 + 0x6a09c02 2^-28 (hx 0x6a09c, halved).
 * The expected bits are fdlibm's, computed by two ports of it that share no code with ours:
 * Java's StrictMath.log (specified to be fdlibm) and V8's Math.log (node), which agree on all
 * seventeen. */
static void test_log_fdlibm_bits(cft *t)
{
    static const double x[17] = {0x1.0000048p+0, 0x1.00000a6dp+0, 0x1.ffffdd86p-1,
                                 0x1.ffffd8b4p-1, 0x1.618p+0,     0x1.65cp+0,
                                 0x1.69p-1,       0x1.61bp-1,     0x1.614796p+0,
                                 0x1.6147a04p+0,  0x1.6b85102p+0, 0x1.6b8520bp+0,
                                 0x1.000014dfp+0, 0x1.ffffe2e4p-1, 0x1.fffff1p-1,
                                 0x1.6a09b78p+0,  0x1.6a09c02p+0};
    static const double fdlibm[17] = {0x1.1ffffd780007ap-22, 0x1.4d9ff934d99f4p-21,
                                      -0x1.13d0094944b2cp-20, -0x1.3a600c107dbe1p-20,
                                      0x1.4a7373cecf998p-2,   0x1.56b0515a18324p-2,
                                      -0x1.65d558d4ce00ap-2,  -0x1.7ac9ea46b071ep-2,
                                      0x1.49cffbf1fbaaep-2,   0x1.49d019a7c951dp-2,
                                      0x1.67126f31efc78p-2,   0x1.67129dd99a0ep-2,
                                      0x1.4deff2632eb56p-20,  -0x1.d1c00d3d6cc07p-21,
                                      -0x1.e000070800232p-22, 0x1.62e3ab43fcf6ep-2,
                                      0x1.62e3c3a92a9c1p-2};
    int i;
    for (i = 0; i < 17; i++)
        CFT_CHECK(t, cf_log(x[i]) == fdlibm[i], "cf_log(%a) = %a, fdlibm gives %a", x[i],
                  cf_log(x[i]), fdlibm[i]);
}

/* cf_exp is fdlibm's e_exp.c, so it gives fdlibm's bits too. Points beside its branches:
 *  - |x| < 3.7252902984e-9 (just under 2^-28) returns 1 + x, which is not always what the full
 *    reduction gives there: x = -0x1.f2747681d9311p-29 and 0x1.cd07baf39545dp-29 (-3.6e-9 and
 *    3.4e-9, where the two differ by 1 ulp);
 *  - the overflow threshold 709.782712893383973096 itself, 2.4e-14 below ln(DBL_MAX) =
 *    709.782712893383996732 (bc -l: l(2) * 1024 + l(1 - 2^-53)), so e^x is finite:
 *    0x1.fffffffffff2ap+1023;
 *  - the exponent add of the normal path at k = 14, 144, 1010 and -29 (x = 10, 100, 700, -20).
 * The expected bits are Java's StrictMath.exp (specified to be fdlibm); V8's Math.exp agrees
 * on all seven. */
static void test_exp_fdlibm_bits(cft *t)
{
    static const double x[7] = {-0x1.f2747681d9311p-29, 0x1.cd07baf39545dp-29,
                                709.782712893383973096, 10.0, 100.0, 700.0, -20.0};
    static const double fdlibm[7] = {0x1.ffffffe0d8b89p-1,   0x1.0000000e683ddp+0,
                                     0x1.fffffffffff2ap+1023, 0x1.5829dcf95056p+14,
                                     0x1.3494a9b171bf5p+144, 0x1.d945df4f8ec8ep+1009,
                                     0x1.1b48655f37267p-29};
    int i;
    for (i = 0; i < 7; i++)
        CFT_CHECK(t, cf_exp(x[i]) == fdlibm[i], "cf_exp(%a) = %a, fdlibm gives %a", x[i],
                  cf_exp(x[i]), fdlibm[i]);
}

/* The exact arguments of the drying law, n = 0..400, with the core's own evaluation order:
 * ln r, then exp(-n ln r), then exp((b (p - 1)) / ln r). */
static void test_exp_log_drying_arguments(cft *t)
{
    static const double rs[] = {1.1, 1.01, 1.5, 2.0, 3.7};
    static const double bs[] = {0.05, 0.01, 0.2, 1.0};
    size_t ir, ib;
    int n;
    for (ir = 0; ir < sizeof rs / sizeof rs[0]; ir++) {
        const double lnr = cf_log(rs[ir]);
        CFT_CHECK(t, ulps(lnr, log(rs[ir])) <= 1, "cf_log(%g) = %.17g, libm %.17g", rs[ir], lnr,
                  log(rs[ir]));
        for (n = 0; n <= 400; n++) {
            const double a = -(double)n * lnr, p = cf_exp(a);
            CFT_CHECK(t, ulps(p, exp(a)) <= 1, "cf_exp(%.17g) (n = %d, r = %g)", a, n, rs[ir]);
            for (ib = 0; ib < sizeof bs / sizeof bs[0]; ib++) {
                const double e = (bs[ib] * (p - 1.0)) / lnr;
                CFT_CHECK(t, ulps(cf_exp(e), exp(e)) <= 1, "cf_exp(%.17g) (n = %d, r = %g, b = %g)",
                          e, n, rs[ir], bs[ib]);
            }
        }
    }
}

/* The libm evaluation of the law as docs/model.md states it: exp(b (r^-n - 1) / ln r). */
static double libm_dry(double b, double r, int n)
{
    return exp(b * (pow(r, -(double)n) - 1.0) / log(r));
}

/* The spacing of doubles at d (d > 0). */
static double ulp_of(double d) { return nextafter(d, HUGE_VAL) - d; }

static void test_dry_length_vs_libm(cft *t)
{
    static const double rs[] = {1.1, 1.01, 1.05, 1.5, 2.0};
    static const double bs[] = {0.05, 0.02, 0.5, 2.0};
    size_t ir, ib;
    int n, worst_n = 0;
    int64_t worst = 0;
    for (n = 0; n <= 400; n++) {
        const double d = cf_dry_length(B_PAPER, R_PAPER, n);
        const int64_t u = ulps(d, libm_dry(B_PAPER, R_PAPER, n));
        if (u > worst) { worst = u; worst_n = n; }
        CFT_CHECK(t, u <= 1, "d_%d = %.17g, libm %.17g (%lld ulp)", n, d,
                  libm_dry(B_PAPER, R_PAPER, n), (long long)u);
    }
    if (t->verbose) printf("    d_n (b 0.05, r 1.1), n = 0..400: max %lld ulp (n = %d)\n",
                           (long long)worst, worst_n);
    /* Other parameters the scene accepts. There the law itself is ill-conditioned: an argument
     * a = b (r^-n - 1) / ln r carries a rounding error of order |a| eps, which exp turns into a
     * relative error of the same size, in any evaluation (libm's too). So compare with a
     * long double evaluation (x86: 64-bit mantissa) and allow 2 + 2 b / ln r ulps: measured
     * errors are about 1.1 b / ln r + 1 (b 0.5, r 1.01: 55 ulps; b 0.05, r 1.1: 1.1 ulps).
     * A wrong formula (r^-(n+1), b / log10 r, ...) is off by ~1e12 ulps. Where long double is
     * double the oracle has the same error again, so the allowance doubles. */
    for (ir = 0; ir < sizeof rs / sizeof rs[0]; ir++)
        for (ib = 0; ib < sizeof bs / sizeof bs[0]; ib++) {
            const double b = bs[ib], r = rs[ir];
            const double allow = (LDBL_MANT_DIG > DBL_MANT_DIG ? 1.0 : 2.0) *
                                 (2.0 + 2.0 * b / log(r));
            double worst_u = 0.0;
            for (n = 0; n <= 400; n++) {
                const long double w = expl((long double)b *
                                           (powl((long double)r, -(long double)n) - 1.0L) /
                                           logl((long double)r));
                const double d = cf_dry_length(b, r, n);
                const double u = fabs((double)(((long double)d - w) / (long double)ulp_of(d)));
                if (u > worst_u) worst_u = u;
                CFT_CHECK(t, u <= allow, "d_%d(b %g, r %g) = %.17g, long double %.17Lg: %.2f ulp "
                          "> %.2f allowed", n, b, r, d, w, u, allow);
            }
            if (t->verbose) printf("    d_n (b %g, r %g), n = 0..400: max %.2f ulp from the long "
                                   "double law (allowed %.2f)\n", b, r, worst_u, allow);
        }
    /* d_min against exp(-b / ln r) */
    CFT_CHECK(t, ulps(cf_dry_min(B_PAPER, R_PAPER), exp(-B_PAPER / log(R_PAPER))) <= 1,
              "d_min = %.17g, libm %.17g", cf_dry_min(B_PAPER, R_PAPER),
              exp(-B_PAPER / log(R_PAPER)));
    CFT_CHECK(t, cf_dry_length(B_PAPER, R_PAPER, 0) == 1.0, "d_0 = %.17g, want 1",
              cf_dry_length(B_PAPER, R_PAPER, 0));
    CFT_CHECK(t, cf_dry_length(B_PAPER, R_PAPER, -3) == 1.0, "d_-3 = %.17g, want 1 (no drying)",
              cf_dry_length(B_PAPER, R_PAPER, -3));
}

/* The digits docs/model.md prints (Drying) and the value the LAMMPS reference used. */
static void test_dry_model_digits(cft *t)
{
    const double d1 = cf_dry_length(B_PAPER, R_PAPER, 1), dmin = cf_dry_min(B_PAPER, R_PAPER);
    CFT_CHECK(t, d1 >= 0.95342818326400 && d1 < 0.95342818326401,
              "d_1 = %.17g does not start 0.95342818326400", d1);
    CFT_CHECK(t, dmin >= 0.591790297 && dmin < 0.591790298,
              "d_min = %.17g does not start 0.591790297", dmin);
    /* verify/data/README.md: d_1 = 0.9534281832640076 (17 digits round-trip exactly) */
    CFT_CHECK(t, d1 == strtod("0.9534281832640076", 0), "d_1 = %.17g, the reference used "
              "0.9534281832640076", d1);
    /* far past saturation r^-n - 1 rounds to -1 and d_n is d_min to the last bit */
    CFT_CHECK(t, cf_dry_length(B_PAPER, R_PAPER, 1000) == dmin, "d_1000 = %.17g != d_min %.17g",
              cf_dry_length(B_PAPER, R_PAPER, 1000), dmin);
}

static void test_dry_monotone(cft *t)
{
    const double dmin = cf_dry_min(B_PAPER, R_PAPER);
    double prev = cf_dry_length(B_PAPER, R_PAPER, 0);
    int n, strict_until = 0;
    for (n = 1; n <= 2000; n++) {
        const double d = cf_dry_length(B_PAPER, R_PAPER, n);
        CFT_CHECK(t, d <= prev, "d_%d = %.17g > d_%d = %.17g", n, d, n - 1, prev);
        CFT_CHECK(t, d >= dmin, "d_%d = %.17g below d_min %.17g", n, d, dmin);
        if (d < prev && strict_until == n - 1) strict_until = n;
        prev = d;
    }
    /* the decrement d_n - d_n+1 ~ 0.028 r^-n exceeds a few ulps of 0.6 up to n ~ 300 */
    CFT_CHECK(t, strict_until >= 300, "d_n stops decreasing strictly at n = %d", strict_until + 1);
    if (t->verbose) printf("    d_n strictly decreasing for n <= %d\n", strict_until);
}

/* First n with d_n - d_min < tol, evaluated with libm only. */
static int libm_saturation(double b, double r, double tol)
{
    const double dmin = exp(-b / log(r));
    int n;
    for (n = 0; n < 100000; n++)
        if (libm_dry(b, r, n) - dmin < tol) return n;
    return -1;
}

static void test_dry_saturation(cft *t)
{
    static const double tols[] = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-12};
    static const double rs[] = {1.1, 1.5, 1.02};
    static const double bs[] = {0.05, 0.3};
    size_t it, ir, ib;
    CFT_CHECK(t, libm_saturation(B_PAPER, R_PAPER, 1e-7) == 157,
              "libm: the top layer saturates (1e-7) at step %d, docs/model.md says 157",
              libm_saturation(B_PAPER, R_PAPER, 1e-7));
    CFT_CHECK(t, cf_dry_saturation_step(B_PAPER, R_PAPER, 1e-7) == 157,
              "cf_dry_saturation_step(0.05, 1.1, 1e-7) = %d, docs/model.md says 157",
              cf_dry_saturation_step(B_PAPER, R_PAPER, 1e-7));
    /* "the first n with d_n - d_min < tol" is strict: with tol exactly d_5 - d_min (as the
     * scan computes it) step 5 does not qualify, and step 6 (d_6 < d_5) does */
    {
        const double tol5 = cf_dry_length(B_PAPER, R_PAPER, 5) - cf_dry_min(B_PAPER, R_PAPER);
        CFT_CHECK(t, cf_dry_length(B_PAPER, R_PAPER, 6) < cf_dry_length(B_PAPER, R_PAPER, 5) &&
                         cf_dry_saturation_step(B_PAPER, R_PAPER, tol5) == 6,
                  "tol = d_5 - d_min: saturation step %d, want 6",
                  cf_dry_saturation_step(B_PAPER, R_PAPER, tol5));
    }
    /* the scan starts at n = 0: d_0 - d_min = 1 - 0.5918 = 0.408 is below tol 0.5 already */
    CFT_CHECK(t, cf_dry_saturation_step(B_PAPER, R_PAPER, 0.5) == 0,
              "cf_dry_saturation_step(0.05, 1.1, 0.5) = %d, want 0 (d_0 - d_min = 0.408)",
              cf_dry_saturation_step(B_PAPER, R_PAPER, 0.5));
    for (ir = 0; ir < sizeof rs / sizeof rs[0]; ir++)
        for (ib = 0; ib < sizeof bs / sizeof bs[0]; ib++)
            for (it = 0; it < sizeof tols / sizeof tols[0]; it++) {
                const double b = bs[ib], r = rs[ir], tol = tols[it];
                const int want = libm_saturation(b, r, tol);
                const int got = cf_dry_saturation_step(b, r, tol);
                /* the two can only disagree if d_n - d_min is within rounding of tol */
                const double gap = libm_dry(b, r, want) - exp(-b / log(r)) - tol;
                if (fabs(gap) < 1e-15) continue;
                CFT_CHECK(t, got == want, "saturation step (b %g, r %g, tol %g) = %d, libm %d", b,
                          r, tol, got, want);
            }
}

/* ---- the layer front through cfi_drying_apply (white box) ------------------------------- */

/* Which layer a spring belongs to (docs/model.md, Drying): layer p = horizontal springs of row
 * p and vertical springs from row p up; the adhesion springs (row 0 -> 1) are "layer 0".
 * Computed from cf_spring_info (end nodes), not from the core's index arithmetic. */
static int layer_of(const cf_sim *sim, int s)
{
    cf_spring_state st;
    cf_spring_info(sim, s, &st);
    return st.a / sim->L; /* the row of the lower end: the row of a horizontal spring */
}

static void check_front(cft *t, int L, int H, int td, int adhesion_dries, double dry_tol)
{
    cf_scene sc;
    cft_sim sb;
    cf_sim *sim;
    int T, s, sat_step, last_T, sat_seen = 0;
    double *prev;
    cft_film_scene(&sc, L, H);
    sc.td = td;
    sc.adhesion_dries = adhesion_dries;
    sc.dry_tol = dry_tol;
    CFT_REQUIRE(t, cft_sim_open(&sb, &sc), "cf_init failed");
    sim = sb.sim;
    prev = malloc((size_t)sim->springs * sizeof *prev);
    CFT_REQUIRE(t, prev != 0, "malloc");
    for (s = 0; s < sim->springs; s++) prev[s] = sim->l0[s];
    sat_step = cf_dry_saturation_step(sc.b, sc.r, dry_tol);
    /* the lowest drying layer (1, or 0 with adhesion_dries) reaches sat_step at this T */
    last_T = sat_step + (H - (adhesion_dries ? 0 : 1)) * td;
    for (T = 1; T <= last_T + td + 2; T++) {
        int saturated = -1, changed, any = 0, all_close = 1;
        changed = cfi_drying_apply(sim, T, &saturated);
        for (s = 0; s < sim->springs; s++) {
            const int p = layer_of(sim, s);
            double want;
            if (p == 0 && !adhesion_dries) {
                want = 1.0;
            } else {
                const int step = T - (H - p) * td;
                want = cf_dry_length(sc.b, sc.r, step > 0 ? step : 0);
            }
            CFT_CHECK(t, sim->l0[s] == want, "L%d H%d td%d adh%d T=%d spring %d (layer %d): "
                      "l0 = %.17g, want %.17g", L, H, td, adhesion_dries, T, s, p, sim->l0[s],
                      want);
            if (sim->l0[s] != prev[s]) any = 1;
            prev[s] = sim->l0[s];
            if (!(p == 0 && !adhesion_dries) && !(sim->l0[s] - sim->d_min < dry_tol))
                all_close = 0;
        }
        CFT_CHECK(t, changed == any, "T=%d: cfi_drying_apply says changed=%d, lengths changed=%d",
                  T, changed, any);
        /* saturated exactly when every drying spring is within dry_tol of d_min (docs/model.md, Drying) */
        CFT_CHECK(t, saturated == all_close, "L%d H%d td%d adh%d T=%d: saturated=%d, every "
                  "drying length within tol: %d", L, H, td, adhesion_dries, T, saturated,
                  all_close);
        CFT_CHECK(t, saturated == (T >= last_T), "T=%d: saturated=%d, want %d (lowest layer "
                  "reaches step %d at T=%d)", T, saturated, T >= last_T, sat_step, last_T);
        if (saturated) sat_seen = 1;
    }
    CFT_CHECK(t, sat_seen, "never saturated");
    free(prev);
    cft_sim_close(&sb);
}

static void test_front_small(cft *t)
{
    check_front(t, 3, 4, 1, 0, 1e-3);
    check_front(t, 3, 4, 3, 0, 1e-3);
    check_front(t, 3, 4, 2, 1, 1e-3);
    check_front(t, 2, 1, 1, 0, 1e-3);
    check_front(t, 2, 1, 5, 1, 1e-3);
    /* a long lag: the top layer reaches d_min to the last bit (n ~ 400) while the adhesion
     * layer still dries, so only vertical springs change in those timesteps */
    check_front(t, 2, 1, 300, 1, 1e-3);
}

static void test_front_paper_tol(cft *t)
{
    check_front(t, 4, 3, 1, 0, 1e-7);
    check_front(t, 4, 3, 7, 1, 1e-7);
    check_front(t, 3, 8, 2, 0, 1e-7);
}

/* ---- dry_schedule = front ----------------------------------------------------------------- */

/* The drying step of each layer p = lowest..H read back from the natural lengths. */
static int step_of_length(const cf_scene *s, double l)
{
    int n;
    for (n = 0; n < 2000; n++)
        if (cf_dry_length(s->b, s->r, n) == l) return n;
    return -1;
}

static int layer_length_step(const cf_sim *sim, int p)
{
    const int L = sim->L;
    const double l = p >= 1 ? sim->l0[(p - 1) * (L - 1)] : sim->l0[sim->n_horizontal];
    return step_of_length(&sim->sc, l);
}

static void test_front_schedule(cft *t)
{
    /* H = 3, td = 2: the front spends 2 timesteps at each of layers 3, 2, 1, then starts again */
    static const int want[12][3] = { /* steps of layers 3, 2, 1 after T = 1..12 */
        {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {2, 2, 0}, {2, 2, 1}, {2, 2, 2},
        {3, 2, 2}, {4, 2, 2}, {4, 3, 2}, {4, 4, 2}, {4, 4, 3}, {4, 4, 4}};
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int T, p, sat;
    cft_small_film(&s);
    s.td = 2;
    s.dry_schedule = CF_DRY_FRONT;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    for (T = 1; T <= 12; T++) {
        int changed = cfi_drying_apply(sim, T, &sat), i, ok = 1;
        for (p = 3; p >= 1; p--) {
            const int got = layer_length_step(sim, p);
            CFT_CHECK(t, got == want[T - 1][3 - p], "T=%d layer %d at step %d, want %d", T, p,
                      got, want[T - 1][3 - p]);
        }
        /* every spring of a layer has the layer's length (vertical ones of p < H included) */
        for (i = 0; i < sim->springs; i++) {
            cf_spring_kind k = cfi_spring_kind_of(sim, i);
            int a, b, row;
            cfi_spring_nodes(sim, i, &a, &b);
            row = a / sim->L;
            if (k == CF_SPRING_ADHESION) { ok &= sim->l0[i] == 1.0; continue; }
            ok &= step_of_length(&s, sim->l0[i]) == want[T - 1][3 - row];
        }
        CFT_CHECK(t, ok, "T=%d: a spring's length is not its layer's", T);
        CFT_CHECK(t, changed && !sat, "T=%d: changed %d saturated %d", T, changed, sat);
    }
    /* saturation is reported at the first T at which the lowest layer (the last of a sweep)
     * reaches the saturation step, and every layer has then reached it */
    for (T = 13; T < 2000; T++) {
        const int before = layer_length_step(sim, 1) >= sim->layer_step_sat;
        cfi_drying_apply(sim, T, &sat);
        CFT_REQUIRE(t, !before, "T=%d: layer 1 saturated earlier but not reported", T);
        if (layer_length_step(sim, 1) >= sim->layer_step_sat) break;
        CFT_REQUIRE(t, !sat, "T=%d: saturated before layer 1 is", T);
    }
    CFT_CHECK(t, sat && layer_length_step(sim, 3) >= sim->layer_step_sat &&
                     layer_length_step(sim, 2) >= sim->layer_step_sat,
              "T=%d: saturated %d with layers at %d %d %d", T, sat, layer_length_step(sim, 3),
              layer_length_step(sim, 2), layer_length_step(sim, 1));
    /* the lag schedule (default) at the same T differs: every started layer shrinks */
    cft_sim_close(&w);
    cft_small_film(&s);
    s.td = 2;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    cfi_drying_apply(sim, 8, &sat);
    CFT_CHECK(t, layer_length_step(sim, 3) == 8 && layer_length_step(sim, 2) == 6 &&
                     layer_length_step(sim, 1) == 4,
              "lag schedule at T=8: %d %d %d", layer_length_step(sim, 3),
              layer_length_step(sim, 2), layer_length_step(sim, 1));
    cft_sim_close(&w);
}

/* With adhesion_dries the adhesion springs are one more layer at the end of the sweep. */
static void test_front_with_adhesion(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int sat, nh;
    cft_small_film(&s);
    s.dry_schedule = CF_DRY_FRONT;
    s.adhesion_dries = 1;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    nh = sim->n_horizontal;
    cfi_drying_apply(sim, 3, &sat); /* td = 1: layers 3, 2, 1 have one step, adhesion none */
    CFT_CHECK(t, layer_length_step(sim, 1) == 1 && sim->l0[nh] == 1.0, "T=3: %d, adhesion %g",
              layer_length_step(sim, 1), sim->l0[nh]);
    cfi_drying_apply(sim, 4, &sat);
    CFT_CHECK(t, step_of_length(&s, sim->l0[nh]) == 1 && layer_length_step(sim, 3) == 1,
              "T=4: adhesion at %d, top at %d", step_of_length(&s, sim->l0[nh]),
              layer_length_step(sim, 3));
    cfi_drying_apply(sim, 5, &sat);
    CFT_CHECK(t, layer_length_step(sim, 3) == 2, "T=5: top at %d", layer_length_step(sim, 3));
    cft_sim_close(&w);
}

/* cf_dry_saturation_step stops at 10^7 steps (clayfilm.h): with b = ln r = 1e-7, d_n =
 * exp(r^-n - 1) is still exp(e^-1 - 1) = 0.53 there, 0.16 above d_min = e^-1, far above tol.
 * 10^7 evaluations of the law (0.7 s): in the full tier. */
static void test_saturation_step_cap(cft *t)
{
    const int n = cf_dry_saturation_step(1e-7, 1.0000001, 1e-9);
    CFT_CHECK(t, n == 10000000, "cf_dry_saturation_step(1e-7, 1 + 1e-7, 1e-9) = %d, want the "
              "cap 10^7", n);
}

/* The cap of cf_dry_saturation_step (clayfilm.h: "at most 10^7"), quick: with r = 1 the law is
 * 0 / 0 = NaN for every n >= 1 and d_min = e^(-b / 0) = e^-inf = 0, so d_0 - d_min = 1 is not
 * below tol < 1 and no NaN compares below it: the scan runs to the cap and returns exactly
 * 10^7. Each NaN evaluation is cheap (cf_exp returns NaN at once), 0.15 s in all. d_0 is 1
 * there too. */
static void test_saturation_cap_nan_law(cft *t)
{
    const int n = cf_dry_saturation_step(0.05, 1.0, 1e-7);
    /* d_0 = 1 by definition (clayfilm.h), not by the formula: also where the law has no value */
    CFT_CHECK(t, cf_dry_length(0.05, 1.0, 0) == 1.0, "d_0 with r = 1 is %g, want 1",
              cf_dry_length(0.05, 1.0, 0));
    CFT_CHECK(t, n == 10000000, "cf_dry_saturation_step(0.05, 1, 1e-7) = %d, want the cap 10^7",
              n);
}

void suite_drying(cft *t)
{
    cft_run(t, "drying/exp_drying_range_1ulp", CFT_QUICK, test_exp_drying_range);
    cft_run(t, "drying/log_drying_range_1ulp", CFT_QUICK, test_log_drying_range);
    cft_run(t, "drying/exp_log_exact_law_arguments", CFT_QUICK, test_exp_log_drying_arguments);
    cft_run(t, "drying/dry_length_vs_libm_n0_400", CFT_QUICK, test_dry_length_vs_libm);
    cft_run(t, "drying/model_digits_d1_dmin", CFT_QUICK, test_dry_model_digits);
    cft_run(t, "drying/monotone_decrease", CFT_QUICK, test_dry_monotone);
    cft_run(t, "drying/saturation_step_157", CFT_QUICK, test_dry_saturation);
    cft_run(t, "drying/layer_front_td_lag", CFT_QUICK, test_front_small);
    cft_run(t, "drying/layer_front_paper_tol", CFT_QUICK, test_front_paper_tol);
    cft_run(t, "drying/front_schedule", CFT_QUICK, test_front_schedule);
    cft_run(t, "drying/front_with_adhesion", CFT_QUICK, test_front_with_adhesion);
    cft_run(t, "drying/exp_log_special_values", CFT_QUICK, test_exp_log_special);
    cft_run(t, "drying/exp_underflow_edge", CFT_QUICK, test_exp_underflow_edge);
    cft_run(t, "drying/log_fdlibm_bits", CFT_QUICK, test_log_fdlibm_bits);
    cft_run(t, "drying/exp_fdlibm_bits", CFT_QUICK, test_exp_fdlibm_bits);
    cft_run(t, "drying/saturation_cap_nan_law", CFT_QUICK, test_saturation_cap_nan_law);
    cft_run(t, "drying/exp_full_domain_1ulp", CFT_FULL, test_exp_full_range);
    cft_run(t, "drying/log_full_domain_1ulp", CFT_FULL, test_log_full_range);
    cft_run(t, "drying/saturation_step_cap", CFT_FULL, test_saturation_step_cap);
}
