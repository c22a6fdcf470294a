/* dedit-file.c - documents to and from files, and recovery files.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Documents are read and saved by the library (trim-io.h).  Recovery
 * files use the same .tree grammar but are written and read here,
 * without the library's geometric checks: their purpose is to keep work
 * that may well be invalid at the moment of a crash.  The surface block
 * is still the library's (Trim_write_nurbs / Trim_read_nurbs).
 */
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <glib/gi18n-lib.h>
#include <glib/gstdio.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "dedit-file.h"
#include "dedit-tree.h"

#define RECOVERY_TAG "# dedit-recovery: "
#define MAX_DEPTH 256

static void
set_io_error(GError **error, const char *what)
{
	g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_IO, "%s%s",
	    what, Trim_error_msg());
}

DeditModel *
dedit_model_load_tree(const char *path, gboolean *tree_differs, GError **error)
{
	Trimmed_nurbs_t *t = NULL;

	if (Trim_read_trimmed_nurbs_file(path, &t) != 0) {
		set_io_error(error, "");
		return NULL;
	}
	DeditModel *m
	    = dedit_model_new_from_trimmed_nurbs(t, tree_differs, error);
	Trim_free_trimmed_nurbs(t);
	return m;
}

DeditModel *
dedit_model_load_surface(const char *path, GError **error)
{
	nurbs_surface *s = NULL;

	if (Trim_read_nurbs_file(path, &s) != 0) {
		set_io_error(error, "");
		return NULL;
	}
	DeditModel *m = dedit_model_new_from_surface(s, error);
	Trim_free_nurbs(s);
	return m;
}

gboolean
dedit_model_save(DeditModel *model, const char *path, GError **error)
{
	Trimmed_nurbs_t *t = dedit_model_to_trimmed_nurbs(model);
	int rc = Trim_save_trimmed_nurbs_file(path, t);

	dedit_model_free_trimmed_nurbs(t);
	if (rc != 0) {
		set_io_error(error, "");
		return FALSE;
	}
	dedit_model_mark_saved(model);
	return TRUE;
}

/* ==== Recovery: names =============================================== */

char *
dedit_recovery_dir(void)
{
	/* Read the variable each time (GLib caches its own answer), so a
	 * test can point it elsewhere. */
	const char *cache = g_getenv("XDG_CACHE_HOME");

	if (!cache || !g_path_is_absolute(cache))
		cache = g_get_user_cache_dir();
	return g_build_filename(cache, "trim", "recovery", NULL);
}

char *
dedit_recovery_path_for(const char *doc_path)
{
	char *dir = dedit_recovery_dir(), *name, *path;

	if (!doc_path) {
		name = g_strdup("untitled.tree");
	} else {
		char *base = g_path_get_basename(doc_path);
		char *dot = strrchr(base, '.');
		if (dot && dot != base)
			*dot = '\0';
		g_strcanon(
		    base, G_CSET_a_2_z G_CSET_A_2_Z G_CSET_DIGITS "-_.", '_');
		char *sum = g_compute_checksum_for_string(
		    G_CHECKSUM_SHA1, doc_path, -1);
		sum[10] = '\0';
		name = g_strdup_printf("%s-%s.tree", base, sum);
		g_free(base);
		g_free(sum);
	}
	path = g_build_filename(dir, name, NULL);
	g_free(dir);
	g_free(name);
	return path;
}

/* ==== Recovery: writing ============================================= */

/* A number as the readers want it: with a decimal point whatever the
 * user's locale (g_string_append_printf would follow LC_NUMERIC). */
static void
append_real(GString *out, double v, char end)
{
	char buf[G_ASCII_DTOSTR_BUF_SIZE];
	g_string_append(out, g_ascii_formatd(buf, sizeof buf, "%.17g", v));
	g_string_append_c(out, end);
}

static void
write_level(GString *out, const Trimming_tree_t *tree)
{
	g_string_append_printf(
	    out, "HOLES %d CURVES %d\n", tree->holes ? 1 : 0, tree->ncurves);
	for (int i = 1; i <= tree->ncurves; i++) {
		const Trimming_curve_t *c = &tree->curves[i];
		const nurbs_curve *nc = c->nurbs;
		if (!nc) {
			g_string_append_printf(
			    out, "POLYLINE %d\n", c->num_vertices);
			for (int j = 1; j <= c->num_vertices; j++) {
				append_real(out, c->vertices[j].x, ' ');
				append_real(out, c->vertices[j].y, '\n');
			}
		} else {
			g_string_append_printf(
			    out, "NURBS %d %d %d\n", nc->deg, nc->ncp, nc->nk);
			for (int j = 1; j <= nc->ncp; j++) {
				append_real(out, nc->cp[j].x, ' ');
				append_real(out, nc->cp[j].y, ' ');
				append_real(out, nc->cp[j].z, '\n');
			}
			for (int j = 1; j <= nc->nk; j++)
				append_real(out, nc->knot[j], '\n');
		}
		write_level(out, &c->sub);
	}
}

/* The .db block of the surface, as the library writes it. */
static gboolean
surface_text(const nurbs_surface *s, GString *out, GError **error)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&buf, &len);

	if (!f) {
		g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_IO,
		    "%s", g_strerror(errno));
		return FALSE;
	}
	int rc = Trim_write_nurbs(f, s);
	fclose(f);
	if (rc == 0)
		g_string_append_len(out, buf, (gssize)len);
	free(buf);
	if (rc != 0)
		set_io_error(error, "");
	return rc == 0;
}

/* A temporary file in the same directory, written, fsync()ed and
 * renamed over path: there is never half a recovery file.  (Its name
 * does not end in .tree, so a left-over one is never listed.) */
static gboolean
write_atomically(const char *path, const char *data, gsize len, GError **error)
{
	char *tmp = g_strconcat(path, ".XXXXXX", NULL);
	int fd = g_mkstemp_full(tmp, O_WRONLY, 0600), err = 0;

	if (fd < 0)
		err = errno;
	for (gsize done = 0; fd >= 0 && !err && done < len;) {
		ssize_t w = write(fd, data + done, len - done);
		if (w < 0 && errno != EINTR)
			err = errno;
		else if (w > 0)
			done += (gsize)w;
	}
	if (fd >= 0 && !err && fsync(fd) != 0)
		err = errno;
	if (fd >= 0 && close(fd) != 0 && !err)
		err = errno;
	if (!err && g_rename(tmp, path) != 0)
		err = errno;
	if (err) {
		g_unlink(tmp);
		g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_IO,
		    _("Cannot write %s: %s"), path, g_strerror(err));
	}
	g_free(tmp);
	return err == 0;
}

gboolean
dedit_recovery_save(DeditModel *model, const char *doc_path, GError **error)
{
	char *path = dedit_recovery_path_for(doc_path);
	char *dir = g_path_get_dirname(path);
	GString *out = g_string_new(NULL);
	gboolean ok = FALSE;

	if (g_mkdir_with_parents(dir, 0700) != 0) {
		g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_IO,
		    _("Cannot create %s: %s"), dir, g_strerror(errno));
		goto done;
	}
	if (!surface_text(dedit_model_get_surface(model), out, error))
		goto done;
	char *esc = g_strescape(doc_path ? doc_path : "", NULL);
	g_string_append_printf(out, "TRIMMING_TREE\n" RECOVERY_TAG "%s%s\n",
	    doc_path ? "=" : "-", esc);
	g_free(esc);
	Trimmed_nurbs_t *t = dedit_model_to_trimmed_nurbs(model);
	write_level(out, &t->tree);
	dedit_model_free_trimmed_nurbs(t);
	ok = write_atomically(path, out->str, out->len, error);
done:
	g_string_free(out, TRUE);
	g_free(dir);
	g_free(path);
	return ok;
}

/* ==== Recovery: reading ============================================= */

typedef struct {
	const char *p, *end;
} Lex;

static void
skip_space(Lex *lx)
{
	while (lx->p < lx->end) {
		if (*lx->p == '#') {
			while (lx->p < lx->end && *lx->p != '\n')
				lx->p++;
		} else if (g_ascii_isspace(*lx->p))
			lx->p++;
		else
			break;
	}
}

/* The next token must be the keyword kw (case-insensitive). */
static gboolean
expect(Lex *lx, const char *kw)
{
	size_t n = strlen(kw);

	skip_space(lx);
	if ((size_t)(lx->end - lx->p) < n
	    || g_ascii_strncasecmp(lx->p, kw, n) != 0)
		return FALSE;
	lx->p += n;
	return TRUE;
}

static gboolean
number(Lex *lx, double *v)
{
	char buf[64], *endp;
	size_t n = 0;

	skip_space(lx);
	while (lx->p + n < lx->end && n + 1 < sizeof buf
	    && !g_ascii_isspace(lx->p[n]) && lx->p[n] != '#') {
		buf[n] = lx->p[n];
		n++;
	}
	buf[n] = '\0';
	*v = g_ascii_strtod(buf, &endp);
	if (n == 0 || *endp != '\0')
		return FALSE;
	lx->p += n;
	return TRUE;
}

/* An integer count in [lo, hi]; hi also bounds it by what the rest of
 * the text could hold (each item takes at least 2 characters). */
static gboolean
count(Lex *lx, int lo, int hi, int *out)
{
	double v;

	if (!number(lx, &v) || v != (int)v || v < lo || v > hi
	    || v > (double)(lx->end - lx->p) / 2.0 + 1.0)
		return FALSE;
	*out = (int)v;
	return TRUE;
}

static gboolean parse_level(Lex *lx, Trimming_tree_t *tree, int depth);

static gboolean
parse_curve(Lex *lx, Trimming_curve_t *c, int depth)
{
	if (expect(lx, "POLYLINE")) {
		int n;
		if (!count(lx, 0, 1 << 24, &n))
			return FALSE;
		c->num_vertices = n;
		c->vertices = g_new0(point_r2, n + 1);
		for (int j = 1; j <= n; j++)
			if (!number(lx, &c->vertices[j].x)
			    || !number(lx, &c->vertices[j].y))
				return FALSE;
		return parse_level(lx, &c->sub, depth + 1);
	}
	if (!expect(lx, "NURBS"))
		return FALSE;
	nurbs_curve *nc = c->nurbs = g_new0(nurbs_curve, 1);
	if (!count(lx, 1, 64, &nc->deg) || !count(lx, 1, 1 << 24, &nc->ncp)
	    || !count(lx, 1, (1 << 24) + 65, &nc->nk))
		return FALSE;
	nc->cp = g_new0(point_r3, nc->ncp + 1);
	nc->knot = g_new0(REAL, nc->nk + 1);
	for (int j = 1; j <= nc->ncp; j++)
		if (!number(lx, &nc->cp[j].x) || !number(lx, &nc->cp[j].y)
		    || !number(lx, &nc->cp[j].z))
			return FALSE;
	for (int j = 1; j <= nc->nk; j++)
		if (!number(lx, &nc->knot[j]))
			return FALSE;
	c->num_vertices = nc->ncp;
	c->vertices = g_new0(point_r2, nc->ncp + 1);
	for (int j = 1; j <= nc->ncp; j++) {
		c->vertices[j].x = nc->cp[j].x;
		c->vertices[j].y = nc->cp[j].y;
	}
	return parse_level(lx, &c->sub, depth + 1);
}

static gboolean
parse_level(Lex *lx, Trimming_tree_t *tree, int depth)
{
	int flag, n;

	if (depth > MAX_DEPTH || !expect(lx, "HOLES") || !count(lx, 0, 1, &flag)
	    || !expect(lx, "CURVES") || !count(lx, 0, 1 << 20, &n))
		return FALSE;
	tree->holes = flag;
	tree->curves = n ? g_new0(Trimming_curve_t, n + 1) : NULL;
	/* Count the curves as they are filled, so a partial level frees
	 * cleanly. */
	for (int i = 1; i <= n; i++) {
		tree->ncurves = i;
		if (!parse_curve(lx, &tree->curves[i], depth))
			return FALSE;
	}
	tree->ncurves = n;
	return TRUE;
}

/* The document path of a recovery text (after RECOVERY_TAG: "=" and the
 * escaped path, or "-"), or NULL. */
static char *
recovery_doc_path(const char *text)
{
	const char *tag = strstr(text, "\n" RECOVERY_TAG);

	if (!tag)
		return NULL;
	tag += strlen("\n" RECOVERY_TAG);
	if (*tag != '=')
		return NULL;
	const char *eol = strchr(tag, '\n');
	char *esc = g_strndup(
	    tag + 1, eol ? (gsize)(eol - tag - 1) : strlen(tag + 1));
	char *path = g_strcompress(esc);
	g_free(esc);
	return path;
}

/* Split text at its TRIMMING_TREE line: the surface (read by the
 * library from the part before) and the tree (parsed here). */
static Trimmed_nurbs_t *
parse_recovery(const char *text, gsize len, GError **error)
{
	const char *mark = g_strstr_len(text, (gssize)len, "\nTRIMMING_TREE\n");
	Trimmed_nurbs_t *t = g_new0(Trimmed_nurbs_t, 1);

	if (mark) {
		FILE *f
		    = fmemopen((void *)text, (size_t)(mark - text + 1), "r");
		if (f) {
			if (Trim_read_nurbs(f, &t->nurbs) != 0)
				t->nurbs = NULL;
			fclose(f);
		}
	}
	Lex lx
	    = { mark ? mark + strlen("\nTRIMMING_TREE\n") : text, text + len };
	if (!mark || !t->nurbs || !parse_level(&lx, &t->tree, 0)) {
		g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_IO,
		    _("The recovery file is damaged (near byte %ld)."),
		    (long)(lx.p - text));
		dedit_model_free_trimmed_nurbs(t);
		return NULL;
	}
	return t;
}

DeditModel *
dedit_recovery_load(const char *path, char **doc_path, GError **error)
{
	char *text = NULL;
	gsize len = 0;

	if (doc_path)
		*doc_path = NULL;
	if (!g_file_get_contents(path, &text, &len, error))
		return NULL;
	Trimmed_nurbs_t *t = parse_recovery(text, len, error);
	DeditModel *m
	    = t ? dedit_model_new_from_trimmed_nurbs(t, NULL, error) : NULL;
	dedit_model_free_trimmed_nurbs(t);
	if (m) {
		dedit_model_mark_modified(m);
		if (doc_path)
			*doc_path = recovery_doc_path(text);
	}
	g_free(text);
	return m;
}

/* ==== Recovery: listing ============================================= */

static void
info_free(DeditRecoveryInfo *info)
{
	g_free(info->path);
	g_free(info->doc_path);
	g_free(info);
}

static int
newest_first(gconstpointer pa, gconstpointer pb)
{
	const DeditRecoveryInfo *a = *(DeditRecoveryInfo *const *)pa;
	const DeditRecoveryInfo *b = *(DeditRecoveryInfo *const *)pb;

	if (a->mtime != b->mtime)
		return a->mtime > b->mtime ? -1 : 1;
	return strcmp(a->path, b->path);
}

GPtrArray *
dedit_recovery_list(void)
{
	GPtrArray *list
	    = g_ptr_array_new_with_free_func((GDestroyNotify)info_free);
	char *dir = dedit_recovery_dir();
	GDir *d = g_dir_open(dir, 0, NULL);
	const char *name;

	while (d && (name = g_dir_read_name(d))) {
		if (!g_str_has_suffix(name, ".tree"))
			continue;
		DeditRecoveryInfo *info = g_new0(DeditRecoveryInfo, 1);
		GStatBuf st;
		char *text = NULL;
		info->path = g_build_filename(dir, name, NULL);
		if (g_stat(info->path, &st) == 0)
			info->mtime = (gint64)st.st_mtime;
		if (g_file_get_contents(info->path, &text, NULL, NULL))
			info->doc_path = recovery_doc_path(text);
		g_free(text);
		g_ptr_array_add(list, info);
	}
	if (d)
		g_dir_close(d);
	g_free(dir);
	g_ptr_array_sort(list, newest_first);
	return list;
}

gboolean
dedit_recovery_discard(const char *path, GError **error)
{
	if (g_unlink(path) != 0 && errno != ENOENT) {
		g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_IO,
		    _("Cannot remove %s: %s"), path, g_strerror(errno));
		return FALSE;
	}
	return TRUE;
}
