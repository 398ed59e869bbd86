/* foilx: the public interface, one header per module of the pipeline
   model -> exact systems -> certified isolation -> branches -> dynamics. */
#ifndef FOILX_H
#define FOILX_H

#include "params.h"
#include "model.h"
#include "output.h"

#endif
