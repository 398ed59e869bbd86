/* placeholder until implemented */
#include <stdio.h>
#include "commands.h"
int cmd_surface(int argc, char **argv)
{
    (void) argc; (void) argv;
    fprintf(stderr, "foilx surface: not implemented yet\n");
    return 1;
}
