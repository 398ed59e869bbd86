/* placeholder until implemented */
#include <stdio.h>
#include "commands.h"
int cmd_streamlines(int argc, char **argv)
{
    (void) argc; (void) argv;
    fprintf(stderr, "foilx streamlines: not implemented yet\n");
    return 1;
}
