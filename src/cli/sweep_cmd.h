/* The body of foilx sweep, shared with foilx merge: argv as for
   "foilx sweep ..."; parts (nparts > 0): partial files of --shard whose
   units are taken as computed (merge). Returns the exit status. */
#ifndef FOILX_SWEEP_CMD_H
#define FOILX_SWEEP_CMD_H

int sweep_core(int argc, char **argv, char *const *parts, int nparts, int rank, int size);

#endif
