/* svg.h - a picture of a film's state as SVG, written with stdio only (no external library). */
#ifndef CF_SVG_H
#define CF_SVG_H

#include <stdio.h>

#include "clayfilm.h"

/* The film at its current state: intact springs shaded by strain (blue compressed, grey near
 * zero, red stretched), broken springs as short black ticks across their current midpoints, the
 * substrate as a brown band, and each substrate node's slip as a green line from its start.
 * Returns 0, or -1 on a stream error. */
int svg_write_state(FILE *f, const cf_sim *sim, const char *title);

/* Text with &, < and > escaped for SVG/XML. */
void svg_escape(FILE *f, const char *s);

#endif
