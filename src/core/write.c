/* write.c - the .db and .tree writers (saved atomically: save.h).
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
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "core/c-locale.h"
#include "core/error.h"
#include "core/lexer.h"
#include "core/nurbs-alloc.h"
#include "core/save.h"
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
	return trim_save_atomic(path, write_nurbs_obj, nurbs);
}

int
Trim_save_trimmed_nurbs_file(const char *path, const Trimmed_nurbs_t *tnurbs)
{
	if (Trim_check_trimmed_nurbs(tnurbs) || check_name(tnurbs->nurbs))
		return _TRIM_ERR_GENERIC;
	return trim_save_atomic(path, write_tnurbs_obj, tnurbs);
}
