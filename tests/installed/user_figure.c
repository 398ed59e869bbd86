/* A user's figure through libfoilx-figures (pkg-config foilx-figures): the
   contours of U of (2.1) with its certified equilibria, and a small map.
   Usage: user_figure DIR. */
#include <stdio.h>
#include <foilx/foilx.h>
#include <foilx/foilx_figures.h>

int main(int argc, char **argv)
{
    char path[4096], msg[512];
    int map[12] = { 0, 1, 2, 3, 1, 1, 3, 3, 2, 0, 5, 3 };
    foilx_params *p = foilx_params_new();
    foilx_equilibria_t res;
    int bad = 0;
    if (argc < 2)
        return 2;
    foilx_equilibria_init(res);
    foilx_equilibria_solve(res, p, NULL);
    snprintf(path, sizeof path, "%s/potential.svg", argv[1]);
    if (foilx_figure_potential(path, p, -5, 5, -4, 4, res, msg, sizeof msg) != FOILX_OK)
        printf("potential: %s\n", msg), bad = 1;
    snprintf(path, sizeof path, "%s/map.png", argv[1]);
    if (foilx_figure_map(path, map, 4, 3, 0, 4, -1, 1, "a", "q#d2#u/q#d1#u", "counts", msg, sizeof msg) != FOILX_OK)
        printf("map: %s\n", msg), bad = 1;
    snprintf(path, sizeof path, "%s/bad.gif", argv[1]);
    if (foilx_figure_map(path, map, 4, 3, 0, 4, -1, 1, NULL, NULL, NULL, msg, sizeof msg) != FOILX_EBADNAME)
        printf("gif accepted\n"), bad = 1;
    foilx_equilibria_clear(res);
    foilx_params_free(p);
    flint_cleanup();
    return bad;
}
