/* paper_fit.h - the least-squares fit of the paper's Fig. 4, t_p = A + B S2 + C S2^2, with the
 * standard errors of A, B, C from the covariance s^2 (X^T X)^-1 (s^2 = RSS / (n - 3)) and the
 * residual as RMS (sqrt(RSS / n)) and R^2 (1 - RSS / TSS). */
#ifndef CF_PAPER_FIT_H
#define CF_PAPER_FIT_H

typedef struct paper_fit {
    int n;             /* points fitted */
    int ok;            /* 1 when n >= 3 and the normal matrix is not singular */
    double coef[3];    /* A, B, C */
    double se[3];      /* their standard errors (0 when n == 3: no residual degree of freedom) */
    double rms, r2;    /* residual RMS; R^2 (1 when TSS is 0 and the fit is exact) */
} paper_fit;

/* Fit y = A + B x + C x^2 to n points. */
void paper_fit_quadratic(const double *x, const double *y, int n, paper_fit *out);

#endif
