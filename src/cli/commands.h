/* The foilx commands: one cmd_*.c file each, all called as
   cmd_NAME(argc, argv) with argv[0] the command name; each returns the
   process exit status (0 success, 2 bad input, 1 other failure). */
#ifndef FOILX_COMMANDS_H
#define FOILX_COMMANDS_H

/* model */
int cmd_eval(int argc, char **argv);

/* exact systems and certified equilibria (poly/) */
int cmd_system(int argc, char **argv);
int cmd_equilibria(int argc, char **argv);

/* continuation, bifurcations, dipole (continuation/) */
int cmd_continue(int argc, char **argv);
int cmd_dipole(int argc, char **argv);
int cmd_bifurcation(int argc, char **argv);
int cmd_diagram(int argc, char **argv);
int cmd_atlas(int argc, char **argv);

/* dynamics and figures */
int cmd_orbit(int argc, char **argv);
int cmd_portrait(int argc, char **argv);
int cmd_hill(int argc, char **argv);
int cmd_surface(int argc, char **argv);
int cmd_streamlines(int argc, char **argv);
int cmd_basins(int argc, char **argv);
int cmd_boundary(int argc, char **argv);
int cmd_dimension(int argc, char **argv);
int cmd_scatter(int argc, char **argv);
int cmd_periodic(int argc, char **argv);
int cmd_manifold(int argc, char **argv);
int cmd_sweep(int argc, char **argv); int cmd_merge(int argc, char **argv);  /* sweeps (MPI) */

/* paper audit */
int cmd_audit(int argc, char **argv);

/* main job */
int cmd_reproduce(int argc, char **argv);

#endif
