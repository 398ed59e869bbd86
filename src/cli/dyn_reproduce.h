/* The reproduce jobs of the dynamics figures (src/cmd_{surface,portrait,
   hill,basins,scatter,streamlines}.c): one job step = run a command with its
   printed values logged, then list its figure and data in the index. Defined
   in src/cmd_orbit.c beside reproduce_dyn_run (the executable, not libfoilx:
   it needs the reproduce index). */
#ifndef FOILX_DYN_REPRODUCE_H
#define FOILX_DYN_REPRODUCE_H

#include "cmd_reproduce.h"

/* reproduce_dyn_run(r, cmd, log, args) and, if it succeeds, the figure fig
   with its caption and (when csv is not NULL) the data file csv with its
   description in the index. Returns the command's status. */
int reproduce_dyn_figure(reproduce_t r, int (*cmd)(int, char **), const char *log, const char *const *args,
                         const char *fig, const char *caption, const char *csv, const char *csv_description);

#endif
