/* state_files.h - the final state of a run as files other programs read directly:
 *   nodes.csv    header `index,row,column,x,y`: node index j L + i, row j (0 = substrate),
 *                column i, position (x, y) in lattice spacings, %.17g so it reads back exactly;
 *   springs.csv  header `index,kind,a,b,natural,length,strain,broken,break_timestep`: canonical
 *                spring index, kind h/v/a (horizontal, vertical, adhesion), node indices a < b,
 *                natural length, length, strain (length - natural) / natural, broken 0/1 and the
 *                timestep it broke (0 = intact);
 *   final.lammpstrj  a LAMMPS text dump of the nodes (ITEM: TIMESTEP / NUMBER OF ATOMS / BOX
 *                BOUNDS / ATOMS id type x y z; type 1 substrate, 2 sample; z = 0) for OVITO.
 * Each returns 0, or -1 on a stream error. */
#ifndef CF_STATE_FILES_H
#define CF_STATE_FILES_H

#include <stdio.h>

#include "film_data.h"

int state_write_nodes(FILE *f, const film_data *fd);
int state_write_springs(FILE *f, const film_data *fd);
int state_write_lammps(FILE *f, const film_data *fd);

#endif
