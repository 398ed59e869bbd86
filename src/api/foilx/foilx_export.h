/* FOILX_API marks the entry points of the public interface: libfoilx is
   built with -fvisibility=hidden, so only these names are exported. */
#ifndef FOILX_EXPORT_H
#define FOILX_EXPORT_H

#if defined(__GNUC__) || defined(__clang__)
#define FOILX_API __attribute__((visibility("default")))
#else
#define FOILX_API
#endif

#endif
