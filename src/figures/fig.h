/* Figures with PLplot's cairo driver: the device follows the file's extension
   (.png pngcairo, .svg svgcairo, .pdf pdfcairo), white background, black axes,
   and the file appears only when fig_close succeeds (temporary file + rename).
   Plotting between fig_open and fig_close uses the PLplot API directly.
   PLplot's own messages (errors, warnings) are captured meanwhile: any of
   them fails the figure with one line (fig_error); a fatal PLplot error
   removes every temporary file and exits with status 1 after one line. The
   cairo driver does not report write errors, so fig_close checks the file
   is complete (PNG: the IEND chunk, SVG: the closing tag, PDF: %%EOF). */
#ifndef FOILX_FIG_H
#define FOILX_FIG_H

#include "output.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    foilx_outfile_struct out;
    int open;
    const char *device;
    int saved_stderr;   /* standard error while PLplot's messages are captured, or -1 */
    FILE *captured;     /* PLplot's messages */
}
fig_struct;

typedef fig_struct fig_t[1];

/* Default page for one journal column: 3.5 x 2.6 inches at 90 dpi is too
   small on screen; we use points (PLplot cairo: 1 unit = 1/72 inch). */
#define FIG_COLUMN_WIDTH 504
#define FIG_COLUMN_HEIGHT 378

/* Returns the device name for path's extension, or NULL if unsupported. */
const char *fig_device_for_path(const char *path);

/* Opens a figure of width x height points. Returns 0 on success, -1 with
   a message in msg (one line) for an unsupported extension or an unwritable
   path. */
int fig_open(fig_t f, const char *path, int width, int height, char *msg, size_t msg_len);
/* Ends the plot, checks the file is complete and moves it into place (in a
   foilx_outfile group: when the group ends). Returns 0 on success, else -1
   with a one-line reason in fig_error(). */
int fig_close(fig_t f);
/* The reason of the last failure of fig_open or fig_close, one line
   ("PATH: ..."). */
const char *fig_error(void);
/* Ends the plot and removes the temporary file. */
void fig_abort(fig_t f);

/* Colour map 0 index 1 set to black etc.: a palette readable in grey print:
   index 1 black, 2 dark grey, 3 mid grey, 4 light grey, 5 red, 6 blue. */
void fig_palette_print(void);

#ifdef __cplusplus
}
#endif

#endif
