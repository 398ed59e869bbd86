/* The main job's interface for the commands that contribute to it. A job
   writes its files under r->outdir (each through foilx_outfile, so each file
   is whole or absent) and lists them with reproduce_add_file. */
#ifndef FOILX_CMD_REPRODUCE_H
#define FOILX_CMD_REPRODUCE_H

#include <stdio.h>

typedef struct
{
    const char *outdir;
    FILE *index;      /* the Markdown index being assembled (in memory) */
    int nfiles;
}
reproduce_struct;

typedef reproduce_struct reproduce_t[1];

/* Joins outdir and name into buf. */
void reproduce_path(char *buf, size_t len, const reproduce_t r, const char *name);
/* Lists a written file in the index with a one-line description (Markdown). */
void reproduce_add_file(reproduce_t r, const char *name, const char *description);
/* Adds a Markdown paragraph (caption, parameters used) to the index. */
void reproduce_add_text(reproduce_t r, const char *fmt, ...);
/* Embeds a written image in the index with its caption. */
void reproduce_add_figure(reproduce_t r, const char *name, const char *caption);

/* Jobs: each returns 0 on success. One per module, defined in its cmd_*.c. */

/* exact systems and certified equilibria */
int reproduce_equilibria(reproduce_t r);

/* continuation, bifurcations, dipole */
int reproduce_fig10(reproduce_t r);
int reproduce_bifurcation(reproduce_t r);
int reproduce_atlas(reproduce_t r);
int reproduce_dipole(reproduce_t r);

/* dynamics and figures */
/* Runs the foilx command cmd with the NULL-terminated args (args[0] the
   command name; "@" in an argument is replaced by r->outdir), its standard
   output into outdir/log (listed in the index). Returns the status. */
int reproduce_dyn_run(reproduce_t r, int (*cmd)(int, char **), const char *log, const char *const *args);
int reproduce_dyn_surfaces(reproduce_t r);
int reproduce_dyn_portraits(reproduce_t r);
int reproduce_dyn_hill(reproduce_t r);
int reproduce_dyn_basins(reproduce_t r);
int reproduce_dyn_scatter(reproduce_t r);
int reproduce_dyn_streamlines(reproduce_t r);

/* paper audit */
int reproduce_audit(reproduce_t r);


#endif
