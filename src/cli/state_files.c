/* state_files.c - nodes.csv, springs.csv and final.lammpstrj (formats in state_files.h). */
#include "state_files.h"

static char kind_letter(int kind)
{
    return kind == CF_SPRING_HORIZONTAL ? 'h' : kind == CF_SPRING_VERTICAL ? 'v'
         : kind == CF_SPRING_ADHESION ? 'a' : '?';
}

int state_write_nodes(FILE *f, const film_data *fd)
{
    int n;
    fprintf(f, "index,row,column,x,y\n");
    for (n = 0; n < fd->nodes; n++)
        fprintf(f, "%d,%d,%d,%.17g,%.17g\n", n, n / fd->L, n % fd->L, fd->x[n], fd->y[n]);
    return ferror(f) ? -1 : 0;
}

int state_write_springs(FILE *f, const film_data *fd)
{
    int k;
    fprintf(f, "index,kind,a,b,natural,length,strain,broken,break_timestep\n");
    for (k = 0; k < fd->springs; k++) {
        const film_spring *s = &fd->sp[k];
        fprintf(f, "%d,%c,%d,%d,%.17g,%.17g,%.17g,%d,%d\n", k, kind_letter(s->kind), s->a, s->b,
                s->natural, s->length, s->strain, s->broken, s->break_step);
    }
    return ferror(f) ? -1 : 0;
}

/* Box: the nodes' extent plus one lattice spacing, free (ff) boundaries since the film is not
 * periodic; z is a thin slab because OVITO wants three dimensions. */
int state_write_lammps(FILE *f, const film_data *fd)
{
    double xlo = 0.0, xhi = 0.0, ylo = 0.0, yhi = 0.0;
    int n;
    for (n = 0; n < fd->nodes; n++) {
        if (!n || fd->x[n] < xlo) xlo = fd->x[n];
        if (!n || fd->x[n] > xhi) xhi = fd->x[n];
        if (!n || fd->y[n] < ylo) ylo = fd->y[n];
        if (!n || fd->y[n] > yhi) yhi = fd->y[n];
    }
    fprintf(f, "ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\n", fd->step, fd->nodes);
    fprintf(f, "ITEM: BOX BOUNDS ff ff ff\n%.17g %.17g\n%.17g %.17g\n-0.5 0.5\n", xlo - 1.0,
            xhi + 1.0, ylo - 1.0, yhi + 1.0);
    fprintf(f, "ITEM: ATOMS id type x y z\n");
    for (n = 0; n < fd->nodes; n++)
        fprintf(f, "%d %d %.17g %.17g 0\n", n + 1, n < fd->L ? 1 : 2, fd->x[n], fd->y[n]);
    return ferror(f) ? -1 : 0;
}
