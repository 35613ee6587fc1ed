/* diff.h - `clayfilm diff A B`: the first point at which two traces, or two dumps, of runs
 * differ (diff.c). */
#ifndef CF_DIFF_H
#define CF_DIFF_H

/* argv[1] is "diff". Exit 0 when identical, 1 when they differ, 2 on bad input or usage. */
int diff_main(int argc, char **argv);

#endif
