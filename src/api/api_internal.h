/* INTERNAL to src/api (not installed): helpers shared by the files of the
   public façade. */
#ifndef FOILX_API_INTERNAL_H
#define FOILX_API_INTERNAL_H

#include <foilx/foilx_status.h>
#include <foilx/foilx_params.h>
#include "params.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The field of p named name ("a", ... "m") and its text, or NULL. */
fmpq *api_params_field(const foilx_params *p, const char *name, char **text);

/* A code of foilx_params_check as a status. */
foilx_status api_params_status(int code);

/* *dst = a malloc'ed copy of src ("" kept as the constant api_empty);
   the previous *dst freed. 0, or -1 out of memory (then *dst = api_empty). */
extern char api_empty[1];
int api_reason_set(char **dst, const char *src);
void api_reason_free(char **dst);

#ifdef __cplusplus
}
#endif

#endif
