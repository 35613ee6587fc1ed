/* detmath.c - deterministic exp and log from + - * / and bit manipulation only, so the drying law
 * gives the same bits on every IEEE-754 target (libm's last bit differs between platforms).
 *
 * The algorithms and coefficients are those of fdlibm's e_exp.c and e_log.c (error < 1 ulp):
 *   Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
 *   Developed at SunSoft, a Sun Microsystems, Inc. business.
 *   Permission to use, copy, modify, and distribute this software is freely granted,
 *   provided that this notice is preserved.
 * Rewritten here for C99 on 64-bit integer bit patterns (a union, which C99 TC3 allows). */
#include "clayfilm.h"

typedef union { double d; uint64_t u; } bits64;

static double from_bits(uint64_t u) { bits64 b; b.u = u; return b.d; }
static uint64_t to_bits(double d) { bits64 b; b.d = d; return b.u; }

static const double ln2_hi = 6.93147180369123816490e-01; /* 0x3fe62e42 fee00000 */
static const double ln2_lo = 1.90821492927058770002e-10; /* 0x3dea39ef 35793c76 */
static const double inv_ln2 = 1.44269504088896338700e+00;

/* exp(x): x = k ln2 + r, |r| <= ln2/2; exp(r) = 1 + r + r c/(2 - c) with c = r - r^2 R(r^2)
 * (Remez, error < 2^-59); then scale by 2^k through the exponent bits. */
double cf_exp(double x)
{
    static const double P1 = 1.66666666666666019037e-01, P2 = -2.77777777770155933842e-03,
                        P3 = 6.61375632143793436117e-05, P4 = -1.65339022054652515390e-06,
                        P5 = 4.13813679705723846039e-08;
    double hi, lo, r, t, c, y;
    int k;
    if (x != x) return x;
    if (x > 709.782712893383973096) return from_bits(0x7ff0000000000000ull); /* overflow */
    if (x < -745.13321910194110842) return 0.0;                           /* underflow */
    if (x > -3.7252902984e-09 && x < 3.7252902984e-09) return 1.0 + x;    /* |x| < 2^-28 */
    k = (int)(inv_ln2 * x + (x < 0.0 ? -0.5 : 0.5));
    hi = x - (double)k * ln2_hi; /* exact: k * ln2_hi has few significant bits */
    lo = (double)k * ln2_lo;
    r = hi - lo;
    t = r * r;
    c = r - t * (P1 + t * (P2 + t * (P3 + t * (P4 + t * P5))));
    y = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
    if (k >= -1021) {
        /* y in [0.7, 1.5): adding k to its exponent field is an exact scaling by 2^k. */
        return from_bits(to_bits(y) + ((uint64_t)(int64_t)k << 52));
    }
    /* Subnormal result: scale by 2^(k+1000) exactly, then by 2^-1000 (one rounding). */
    return from_bits(to_bits(y) + ((uint64_t)(int64_t)(k + 1000) << 52)) *
           from_bits((uint64_t)(1023 - 1000) << 52);
}

/* log(x): x = 2^k (1 + f), sqrt(2)/2 < 1 + f < sqrt(2); with s = f / (2 + f),
 * log(1 + f) = f - s (f - R(s^2)) where R is a Remez polynomial (error < 2^-58.45);
 * log(x) = k ln2_hi + (f - (hfsq - (s (hfsq + R) + k ln2_lo))). */
double cf_log(double x)
{
    static const double Lg1 = 6.666666666666735130e-01, Lg2 = 3.999999999940941908e-01,
                        Lg3 = 2.857142874366239149e-01, Lg4 = 2.222219843214978396e-01,
                        Lg5 = 1.818357216161805012e-01, Lg6 = 1.531383769920937332e-01,
                        Lg7 = 1.479819860511658591e-01;
    uint64_t u = to_bits(x);
    uint32_t hx, i;
    int k = 0;
    double f, s, z, w, t1, t2, R, hfsq, dk;
    if (x != x) return x;
    if (x < 0.0) return (x - x) / (x - x);          /* NaN */
    if (x == 0.0) return -1.0 / (x * x + 0.0 * x);   /* -inf */
    if (u >= 0x7ff0000000000000ull) return x;        /* +inf */
    if (u < 0x0010000000000000ull) {                 /* subnormal: scale up by 2^54 */
        k = -54;
        x *= 18014398509481984.0;
        u = to_bits(x);
    }
    hx = (uint32_t)(u >> 32);
    k += (int)(hx >> 20) - 1023;
    hx &= 0x000fffffu;
    i = (hx + 0x95f64u) & 0x100000u; /* 1 when the mantissa exceeds sqrt(2) */
    /* normalise x (or x/2) into [sqrt(2)/2, sqrt(2)) */
    x = from_bits(((uint64_t)(hx | (i ^ 0x3ff00000u)) << 32) | (u & 0xffffffffull));
    k += (int)(i >> 20);
    f = x - 1.0;
    dk = (double)k;
    if ((0x000fffffu & (2u + hx)) < 3u) { /* |f| < 2^-20: a short series is exact enough */
        if (f == 0.0) return k == 0 ? 0.0 : dk * ln2_hi + dk * ln2_lo;
        R = f * f * (0.5 - 0.33333333333333333 * f);
        return k == 0 ? f - R : dk * ln2_hi - ((R - dk * ln2_lo) - f);
    }
    s = f / (2.0 + f);
    z = s * s;
    w = z * z;
    t1 = w * (Lg2 + w * (Lg4 + w * Lg6));
    t2 = z * (Lg1 + w * (Lg3 + w * (Lg5 + w * Lg7)));
    R = t2 + t1;
    if ((int32_t)(hx - 0x6147au) >= 0 && (int32_t)(0x6b851u - hx) >= 0) {
        /* mantissa near sqrt(2): fdlibm subtracts the half-square separately here */
        hfsq = 0.5 * f * f;
        if (k == 0) return f - (hfsq - s * (hfsq + R));
        return dk * ln2_hi - ((hfsq - (s * (hfsq + R) + dk * ln2_lo)) - f);
    }
    if (k == 0) return f - s * (f - R);
    return dk * ln2_hi - ((s * (f - R) - dk * ln2_lo) - f);
}
