/* placeholder until implemented */
#include <stdio.h>
#include "commands.h"
int cmd_hill(int argc, char **argv)
{
    (void) argc; (void) argv;
    fprintf(stderr, "foilx hill: not implemented yet\n");
    return 1;
}
