/* The kind's rule of the atlas' 1-cells and points written out again for the
   tests (t_atlas_cells, t_atlas_irr), independent of cont_atlas_cell1.c's:
   the count at an event of one kind from the counts of its two neighbours. */
#ifndef FOILX_TEST_ATLAS_RULE_H
#define FOILX_TEST_ATLAS_RULE_H
#include <stdio.h>
#include <string.h>
#include <flint/flint.h>

/* the kind's rule on totals (independent of cont_atlas_cell1.c's): 1 when it applies */
static inline int kind_rule(slong *n, slong *ndeg, const char *kind, slong nl, slong nr)
{
    slong lo = FLINT_MIN(nl, nr), hi = FLINT_MAX(nl, nr);
    *ndeg = 0;
    if (strcmp(kind, "fold") == 0)
    {
        if (hi == lo)
            *n = lo;
        else if (hi == lo + 4)
        {
            *n = lo + 2;
            *ndeg = 2;
        }
        else
            return 0;
    }
    else if (strcmp(kind, "fold-axis") == 0)
    {
        if (hi == lo)
            *n = lo;
        else if (hi == lo + 2)
        {
            *n = lo + 1;
            *ndeg = 1;
        }
        else
            return 0;
    }
    else if (strcmp(kind, "pitchfork-y") == 0)
    {
        if (hi != lo && hi != lo + 2)
            return 0;
        *n = lo;   /* the pair is on y = 0 at the centre */
        *ndeg = hi == lo + 2;
    }
    else if (strncmp(kind, "contact-axis", 12) == 0)
    {
        if (hi != lo && hi != lo + 1)
            return 0;
        *n = lo;   /* the root on the circle is not in the domain */
    }
    else if (strcmp(kind, "meets-spurious") == 0)
    {
        if (hi != lo)
            return 0;
        *n = lo;
    }
    else
        return 0;
    return 1;
}

/* the kind without its meets-spurious(-axis) events, which change no count (notes/atlas.md, "Two events at
   one point"): the rule is the other kind's; "meets-spurious" when nothing else is left */
static inline const char *kind_x(char *buf, size_t n, const char *kind)
{
    char tmp[120];
    snprintf(tmp, sizeof tmp, "%s", kind);
    buf[0] = '\0';
    for (char *t = strtok(tmp, "+"); t != NULL; t = strtok(NULL, "+"))
        if (strcmp(t, "meets-spurious") != 0 && strcmp(t, "meets-spurious-axis") != 0)
            snprintf(buf + strlen(buf), n - strlen(buf), "%s%s", buf[0] ? "+" : "", t);
    if (buf[0] == '\0')
        snprintf(buf, n, "meets-spurious");
    return buf;
}

#endif
