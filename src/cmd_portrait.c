/* placeholder until implemented */
#include <stdio.h>
#include "commands.h"
int cmd_portrait(int argc, char **argv)
{
    (void) argc; (void) argv;
    fprintf(stderr, "foilx portrait: not implemented yet\n");
    return 1;
}
