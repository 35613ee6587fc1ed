/* paper_fit.c - the quadratic least-squares fit of paper_fit.h. The normal equations are solved
 * with x centred and scaled to [-1, 1] (S2 spans 0.02-0.2: raw powers would square the
 * condition number); the coefficients and covariance are then carried back to raw x exactly
 * (a linear map of the coefficients). */
#include "paper_fit.h"

#include <math.h>
#include <string.h>

/* Invert the symmetric 3 x 3 matrix m by Gauss-Jordan with partial pivoting; 0, or -1 when a
 * pivot vanishes relative to the matrix's size. */
static int invert3(const double m[3][3], double inv[3][3])
{
    double a[3][6], scale = 0;
    int i, j, k;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            a[i][j] = m[i][j];
            a[i][j + 3] = i == j;
            if (fabs(m[i][j]) > scale) scale = fabs(m[i][j]);
        }
    for (k = 0; k < 3; k++) {
        int p = k;
        for (i = k + 1; i < 3; i++)
            if (fabs(a[i][k]) > fabs(a[p][k])) p = i;
        if (!(fabs(a[p][k]) > 1e-12 * scale)) return -1;
        if (p != k)
            for (j = 0; j < 6; j++) {
                const double t = a[k][j];
                a[k][j] = a[p][j];
                a[p][j] = t;
            }
        for (j = 5; j >= k; j--) a[k][j] /= a[k][k];
        for (i = 0; i < 3; i++)
            if (i != k) {
                const double f = a[i][k];
                for (j = k; j < 6; j++) a[i][j] -= f * a[k][j];
            }
    }
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) inv[i][j] = a[i][j + 3];
    return 0;
}

void paper_fit_quadratic(const double *x, const double *y, int n, paper_fit *out)
{
    double lo, hi, mid, half, m[3][3], inv[3][3], rhs[3], u[3], T[3][3], cov[3][3];
    double rss = 0, tss = 0, mean = 0, s2;
    int i, j, k, l;
    memset(out, 0, sizeof *out);
    out->n = n;
    if (n < 3) return;
    lo = hi = x[0];
    for (i = 1; i < n; i++) {
        if (x[i] < lo) lo = x[i];
        if (x[i] > hi) hi = x[i];
    }
    mid = (lo + hi) / 2;
    half = (hi - lo) / 2;
    if (!(half > 0)) return;
    memset(m, 0, sizeof m);
    memset(rhs, 0, sizeof rhs);
    for (i = 0; i < n; i++) {
        const double t = (x[i] - mid) / half, p[3] = {1, t, t * t};
        for (j = 0; j < 3; j++) {
            rhs[j] += p[j] * y[i];
            for (k = 0; k < 3; k++) m[j][k] += p[j] * p[k];
        }
    }
    if (invert3((const double (*)[3])m, inv)) return;
    for (j = 0; j < 3; j++) {
        u[j] = 0;
        for (k = 0; k < 3; k++) u[j] += inv[j][k] * rhs[k];
    }
    for (i = 0; i < n; i++) {
        const double t = (x[i] - mid) / half, r = y[i] - (u[0] + u[1] * t + u[2] * t * t);
        rss += r * r;
        mean += y[i];
    }
    mean /= n;
    for (i = 0; i < n; i++) tss += (y[i] - mean) * (y[i] - mean);
    /* raw coefficients c = T u, with t = (x - mid) / half */
    memset(T, 0, sizeof T);
    T[0][0] = 1;
    T[0][1] = -mid / half;
    T[0][2] = mid * mid / (half * half);
    T[1][1] = 1 / half;
    T[1][2] = -2 * mid / (half * half);
    T[2][2] = 1 / (half * half);
    s2 = n > 3 ? rss / (n - 3) : 0;
    for (j = 0; j < 3; j++) {
        out->coef[j] = 0;
        for (k = 0; k < 3; k++) out->coef[j] += T[j][k] * u[k];
    }
    for (j = 0; j < 3; j++)
        for (k = 0; k < 3; k++) {
            cov[j][k] = 0;
            for (i = 0; i < 3; i++)
                for (l = 0; l < 3; l++) cov[j][k] += T[j][i] * inv[i][l] * T[k][l];
            cov[j][k] *= s2;
        }
    for (j = 0; j < 3; j++) out->se[j] = sqrt(cov[j][j] > 0 ? cov[j][j] : 0);
    out->rms = sqrt(rss / n);
    out->r2 = tss > 0 ? 1 - rss / tss : (rss == 0 ? 1 : 0);
    out->ok = 1;
}
