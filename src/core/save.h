/* save.h - saving a file so that a failed or interrupted write never
 * leaves half a file where a good one was (internal; owner: core io).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * A regular file, or a name that does not exist yet, is written under a
 * temporary name beside it, flushed to disk and renamed over it (then
 * the directory is flushed too): a crash leaves the old file or the new
 * one.  Through a symbolic link the file it points to is replaced, not
 * the link.  Anything else that exists under the name (a device such
 * as /dev/null, a FIFO), and any link under /dev or /proc (/dev/stdout,
 * whatever it leads to), is appended to in place: a rename would
 * replace the device node itself (a rename over /dev/null breaks the
 * whole system), or the file stdout was redirected to.
 */
#ifndef TRIM_CORE_SAVE_H
#define TRIM_CORE_SAVE_H

#include <limits.h>
#include <stdio.h>

#ifndef PATH_MAX
#define PATH_MAX 4096
#endif

struct trim_save {
	FILE *f;                  /* write here */
	const char *path;         /* the name given */
	char target[PATH_MAX];    /* the file replaced (links resolved) */
	char tmp[PATH_MAX + 32];  /* the temporary file, "" in place */
};

/* Open path for writing (mode "w" or "wb"); 0, or _TRIM_ERR_FWRITE with
 * the error set (naming the file). */
int trim_save_begin(struct trim_save *s, const char *path, const char *mode);

/* Finish: when ok, flush the data to disk and put the file in place
 * (0, or _TRIM_ERR_FWRITE with the error set); when not, drop the
 * temporary file and return _TRIM_ERR_FWRITE (the caller's error stays).
 * A file written in place keeps what was written. */
int trim_save_end(struct trim_save *s, int ok);

/* begin, fn (nonzero: failed, error set), end. */
typedef int (*trim_save_fn)(FILE *f, const void *obj);
int trim_save_atomic(const char *path, trim_save_fn fn, const void *obj);

#endif /* TRIM_CORE_SAVE_H */
