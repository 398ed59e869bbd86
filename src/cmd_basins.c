/* placeholder until implemented */
#include <stdio.h>
#include "commands.h"
int cmd_basins(int argc, char **argv)
{
    (void) argc; (void) argv;
    fprintf(stderr, "foilx basins: not implemented yet\n");
    return 1;
}
