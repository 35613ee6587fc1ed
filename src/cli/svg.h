/* svg.h - pictures of a film's state as SVG, written with stdio only (no external library).
 *
 * Every picture has a caption, the film, and a legend:
 *  - intact springs are lines coloured by strain on a fixed diverging scale: blue at strain
 *    -0.1 or less (compressed), grey at 0, red at +0.1 or more (stretched; 0.1 is the paper's
 *    S1), linear in between (svg_strain_colour);
 *  - broken springs are short black ticks across their midpoints (class "broken", one per
 *    broken spring);
 *  - the substrate is a brown band under row 0;
 *  - slip: each substrate node displaced from its rest position (i, 0) gets a green line in the
 *    substrate band from its rest x along its displacement (class "slip"), magnified by a power
 *    of ten so the largest is 0.05 to 0.5 spacings long; the caption gives the largest slip and
 *    the magnification; the legend names the slip mark only when some panel has slip.
 * One lattice spacing is 24 px for lattices up to 50 x 33 spacings, smaller for larger ones so
 * that a panel stays about 1200 px wide and 800 px high. */
#ifndef CF_SVG_H
#define CF_SVG_H

#include <stdio.h>

#include "clayfilm.h"
#include "film_data.h"

/* The strain scale: |strain| >= SVG_STRAIN_FULL gets the full colour. */
#define SVG_STRAIN_FULL 0.1

/* One film: caption from fd->label (and title as the SVG <title>). Returns 0, or -1 on a
 * stream error. */
int svg_write_film(FILE *f, const film_data *fd, const char *title);

/* Several films stacked top to bottom in one picture, one caption each, one legend. */
int svg_write_strip(FILE *f, const film_data *films, int count, const char *title);

/* The current state of sim (a film_from_sim copy drawn by svg_write_film). -1 on error. */
int svg_write_state(FILE *f, const cf_sim *sim, const char *title);

/* The colour of strain e as 0..255 components (the scale above). */
void svg_strain_colour(double e, int *r, int *g, int *b);

/* Text with &, <, > and " escaped for SVG/XML. */
void svg_escape(FILE *f, const char *s);

#endif
