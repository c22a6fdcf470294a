/* write.c - the .db and .tree writers, and atomic saves.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Writers check the object first (validate.h), so the library never
 * writes a file its readers would refuse.  Reals are written with the
 * fewest significant digits, from 15 up to 17, that read back to the
 * same double: exact round trips without printing 0.1 as
 * 0.10000000000000001.
 */
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "core/c-locale.h"
#include "core/error.h"
#include "core/lexer.h"
#include "core/nurbs-alloc.h"
#include "core/validate.h"

static int
write_error(FILE *f)
{
	char name[TRIM_ERROR_FILE_MAX];
	int e = errno;
	trim_stream_name(f, name, sizeof name);
	return trim_error_set_file(_TRIM_ERR_FWRITE, name, 0, 0,
	                           "write error: %s",
	                           e ? strerror(e) : "stream error");
}

static int
write_reals(FILE *f, const char *indent, const REAL *v, int n)
{
	char buf[40];
	int i;
	if (fputs(indent, f) < 0)
		return -1;
	for (i = 0; i < n; i++)
		if (fprintf(f, "%s%s", i ? " " : "",
		            trim_c_fmt_real(buf, sizeof buf, v[i])) < 0)
			return -1;
	return fputc('\n', f) < 0 ? -1 : 0;
}

static int
write_db(FILE *f, const nurbs_surface *s)
{
	int i, n = s->ncpu * s->ncpv;
	if (fprintf(f, "FILENAME : %s\nDEGREE_U_V\n%10d%10d\nN.C.P._U_V\n"
	            "%10d%10d\nKNOTS_U_V\n%10d%10d\nCOORD.C.P.(X,Y,Z,W)\n",
	            s->name ? s->name : "", s->degu, s->degv, s->ncpu,
	            s->ncpv, s->nku, s->nkv) < 0)
		return -1;
	for (i = 1; i <= n; i++) {
		REAL p[4] = { s->cp[i].x, s->cp[i].y, s->cp[i].z, s->cp[i].w };
		if (write_reals(f, "", p, 4))
			return -1;
	}
	if (fputs("KNOTS_U\n", f) < 0)
		return -1;
	for (i = 1; i <= s->nku; i++)
		if (write_reals(f, "", &s->ku[i], 1))
			return -1;
	if (fputs("KNOTS_V\n", f) < 0)
		return -1;
	for (i = 1; i <= s->nkv; i++)
		if (write_reals(f, "", &s->kv[i], 1))
			return -1;
	return 0;
}

/* A name goes on the FILENAME line: no line breaks (nor other control
 * characters the reader would refuse). */
static int
check_name(const nurbs_surface *s)
{
	const char *p;
	for (p = s->name ? s->name : ""; *p; p++)
		if ((unsigned char)*p < 0x20 && *p != '\t')
			return trim_error_set(_TRIM_ERR_GENERIC, "the surface "
			                      "name holds a control character "
			                      "(0x%02x)", (unsigned)*p);
	return 0;
}

static int
finish(FILE *f, int failed)
{
	if (failed || fflush(f) != 0 || ferror(f))
		return write_error(f);
	return 0;
}

int
Trim_write_nurbs(FILE *f, const nurbs_surface *nurbs)
{
	if (!f)
		return trim_error_set(_TRIM_ERR_FWRITE, "no file to write");
	if (trim_nurbs_validate(nurbs, _TRIM_ERR_GENERIC) || check_name(nurbs))
		return _TRIM_ERR_GENERIC;
	errno = 0;
	return finish(f, write_db(f, nurbs));
}

/* ---------------------------------------------------------------------
 * Trees
 * ------------------------------------------------------------------- */

static int write_level(FILE *f, const Trimming_tree_t *t, int depth);

static const char *
indent_of(int depth)
{
	static const char spaces[] = "                                ";
	int n = 2 * depth;
	if (n > (int)sizeof spaces - 1)
		n = (int)sizeof spaces - 1;
	return spaces + (sizeof spaces - 1) - (size_t)n;
}

static int
write_nurbs_curve(FILE *f, const nurbs_curve *c, const char *in,
                  const char *in2)
{
	int i;
	if (fprintf(f, "%sNURBS %d %d %d\n", in, c->deg, c->ncp, c->nk) < 0)
		return -1;
	for (i = 1; i <= c->ncp; i++) {
		REAL p[3] = { c->cp[i].x, c->cp[i].y, c->cp[i].z };
		if (write_reals(f, in2, p, 3))
			return -1;
	}
	/* Knots eight to a line. */
	for (i = 1; i <= c->nk; i += 8)
		if (write_reals(f, in2, &c->knot[i],
		                c->nk - i + 1 < 8 ? c->nk - i + 1 : 8))
			return -1;
	return 0;
}

static int
write_curve(FILE *f, const Trimming_curve_t *c, int depth)
{
	const char *in = indent_of(depth + 1), *in2 = indent_of(depth + 2);
	int i;
	if (c->nurbs) {
		if (write_nurbs_curve(f, c->nurbs, in, in2) != 0)
			return -1;
	} else {
		if (fprintf(f, "%sPOLYLINE %d\n", in, c->num_vertices) < 0)
			return -1;
		for (i = 1; i <= c->num_vertices; i++) {
			REAL p[2] = { c->vertices[i].x, c->vertices[i].y };
			if (write_reals(f, in2, p, 2))
				return -1;
		}
	}
	return write_level(f, &c->sub, depth + 1);
}

static int
write_level(FILE *f, const Trimming_tree_t *t, int depth)
{
	int i;
	if (fprintf(f, "%sHOLES %d CURVES %d\n", indent_of(depth),
	            t->holes ? 1 : 0, t->ncurves) < 0)
		return -1;
	for (i = 1; i <= t->ncurves; i++)
		if (write_curve(f, &t->curves[i], depth))
			return -1;
	return 0;
}

int
Trim_write_trimmed_nurbs(FILE *f, const Trimmed_nurbs_t *tnurbs)
{
	if (!f)
		return trim_error_set(_TRIM_ERR_FWRITE, "no file to write");
	if (Trim_check_trimmed_nurbs(tnurbs) || check_name(tnurbs->nurbs))
		return _TRIM_ERR_GENERIC;
	errno = 0;
	return finish(f, write_db(f, tnurbs->nurbs)
	                 || fputs("TRIMMING_TREE\n", f) < 0
	                 || write_level(f, &tnurbs->tree, 0));
}

/* ---------------------------------------------------------------------
 * Atomic saves
 * ------------------------------------------------------------------- */

static int
save_error(const char *path, const char *what)
{
	int e = errno;
	return trim_error_set_file(_TRIM_ERR_FWRITE, path, 0, 0, "%s: %s",
	                           what, e ? strerror(e) : "failed");
}

/* Create a new temporary file next to path, with open(O_EXCL) and mode
 * 0666 so that the umask applies as to any new file (mkstemp would make
 * it 0600).  Returns the fd, or -1 with the error set. */
static int
create_temp(const char *path, char *tmp, size_t n)
{
	static _Thread_local unsigned counter;
	const char *slash = strrchr(path, '/');
	int dirlen = slash ? (int)(slash - path + 1) : 0, tries, fd;

	for (tries = 0; tries < 100; tries++) {
		unsigned r = (unsigned)getpid() * 2654435761u
		             ^ (unsigned)time(NULL) ^ (++counter * 40503u);
		if ((size_t)snprintf(tmp, n, "%.*s.%s.%08x.tmp", dirlen, path,
		                     slash ? slash + 1 : path, r) >= n) {
			errno = ENAMETOOLONG;
			return save_error(path, "cannot make a temporary name"),
			       -1;
		}
		fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
		if (fd >= 0 || errno != EEXIST)
			break;
	}
	if (fd < 0)
		save_error(path, "cannot create a temporary file beside it");
	return fd;
}

/* Make the data durable: fsync the file, then (after the rename) the
 * directory, so a crash leaves either the old or the new file. */
static void
sync_dir(const char *path)
{
	char dir[4096];
	const char *slash = strrchr(path, '/');
	int fd;
	if (slash)
		snprintf(dir, sizeof dir, "%.*s", (int)(slash - path + 1),
		         path);
	else
		snprintf(dir, sizeof dir, ".");
	fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
	if (fd >= 0) {
		fsync(fd);
		close(fd);
	}
}

typedef int (*write_fn)(FILE *f, const void *obj);

static int
save_atomic(const char *path, write_fn fn, const void *obj)
{
	char tmp[PATH_MAX + 32], real[PATH_MAX];
	struct stat st;
	FILE *f;
	int fd, r;

	if (!path || !*path)
		return trim_error_set(_TRIM_ERR_FWRITE, "no file name to save "
		                      "to");
	/* Saving through a symbolic link replaces the file it points to,
	 * not the link (as editors do); a dangling link is replaced. */
	if (lstat(path, &st) == 0 && S_ISLNK(st.st_mode)
	    && realpath(path, real))
		path = real;
	fd = create_temp(path, tmp, sizeof tmp);
	if (fd < 0)
		return _TRIM_ERR_FWRITE;
	/* An existing file keeps its permissions. */
	if (stat(path, &st) == 0)
		(void)fchmod(fd, st.st_mode & 07777);
	f = fdopen(fd, "w");
	if (!f) {
		save_error(path, "cannot write");
		close(fd);
		unlink(tmp);
		return _TRIM_ERR_FWRITE;
	}
	r = fn(f, obj);
	if (r == 0 && (fflush(f) != 0 || fsync(fd) != 0))
		r = save_error(path, "cannot write the data to disk");
	if (fclose(f) != 0 && r == 0)
		r = save_error(path, "cannot close the temporary file");
	if (r == 0 && rename(tmp, path) != 0)
		r = save_error(path, "cannot replace the file");
	if (r) {
		unlink(tmp);
		return r;
	}
	sync_dir(path);
	return 0;
}

static int
write_nurbs_obj(FILE *f, const void *obj)
{
	return Trim_write_nurbs(f, obj);
}

static int
write_tnurbs_obj(FILE *f, const void *obj)
{
	return Trim_write_trimmed_nurbs(f, obj);
}

int
Trim_save_nurbs_file(const char *path, const nurbs_surface *nurbs)
{
	/* Check before creating anything, so a bad object leaves no trace. */
	if (trim_nurbs_validate(nurbs, _TRIM_ERR_GENERIC) || check_name(nurbs))
		return _TRIM_ERR_GENERIC;
	return save_atomic(path, write_nurbs_obj, nurbs);
}

int
Trim_save_trimmed_nurbs_file(const char *path, const Trimmed_nurbs_t *tnurbs)
{
	if (Trim_check_trimmed_nurbs(tnurbs) || check_name(tnurbs->nurbs))
		return _TRIM_ERR_GENERIC;
	return save_atomic(path, write_tnurbs_obj, tnurbs);
}
