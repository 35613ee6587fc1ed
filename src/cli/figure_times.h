/* figure_times.h - times.svg: the completion times t_crack and t_peel of a sweep against its
 * last swept key (the x axis), one pair of curves per combination of the other swept keys.
 * Read from DIR/results.csv (written by merge); a time of 0 (never completed) and failed runs
 * draw no point. t_crack: solid line with circles (class "tc"), t_peel: dashed line with open
 * squares (class "tp"), one point element per drawn value; a circle shows inside a square
 * where both times are equal. Each group is drawn a few pixels right of the one before, so
 * that groups with equal times all stay visible. Values of the x key that are not numbers
 * (e.g. inf) are placed at equal spacing in their order instead. */
#ifndef CF_FIGURE_TIMES_H
#define CF_FIGURE_TIMES_H

#include <stddef.h>

/* Write DIR/times.svg (atomic). Returns 0, or -1 with a message in err. */
int times_write(const char *dir, char *err, size_t errlen);

#endif
