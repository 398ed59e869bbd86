/* placeholder until implemented */
#include <stdio.h>
#include "commands.h"
int cmd_scatter(int argc, char **argv)
{
    (void) argc; (void) argv;
    fprintf(stderr, "foilx scatter: not implemented yet\n");
    return 1;
}
