/* test-write.c - the writers: exact round trips, refusal of invalid
 * objects, and atomic saves that never lose the previous file.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "io-util.h"
#include "testlib.h"

/* A fresh scratch directory under the build tree. */
static const char *
scratch_dir(void)
{
	static char dir[4096];
	if (!dir[0]) {
		snprintf(dir, sizeof dir, "%s/tests/io/scratch-XXXXXX",
		         TRIM_BUILDDIR);
		if (!mkdtemp(dir))
			snprintf(dir, sizeof dir, "/tmp");
	}
	return dir;
}

static const char *
scratch(const char *name)
{
	static char buf[2][4200];
	static int next;
	char *out = buf[next++ % 2];
	snprintf(out, sizeof buf[0], "%s/%s", scratch_dir(), name);
	return out;
}

/* Files in the scratch directory (temporary files must not linger). */
static int
scratch_count(void)
{
	DIR *d = opendir(scratch_dir());
	struct dirent *e;
	int n = 0;
	if (!d)
		return -1;
	while ((e = readdir(d)) != NULL)
		n += e->d_name[0] != '.' || strstr(e->d_name, ".tmp") != NULL;
	closedir(d);
	return n;
}

static void
round_trip_db_examples_exactly(void)
{
	int i;
	for (i = 0; i < IO_N(io_db_files); i++) {
		char rel[64];
		nurbs_surface *a = NULL, *b = NULL;
		FILE *f = tmpfile();
		snprintf(rel, sizeof rel, "data/%s", io_db_files[i]);
		CHECK_INT(Trim_read_nurbs_file(tl_srcpath(rel), &a), 0);
		CHECK(f != NULL);
		if (!a || !f)
			continue;
		CHECK_INT(Trim_write_nurbs(f, a), 0);
		rewind(f);
		CHECK_INT(Trim_read_nurbs(f, &b), 0);
		CHECK_MSG(b && io_nurbs_equal(a, b), "%s changed in a round "
		          "trip", io_db_files[i]);
		fclose(f);
		Trim_free_nurbs(a);
		Trim_free_nurbs(b);
	}
}

static void
round_trip_tree_examples_exactly(void)
{
	int i;
	for (i = 0; i < IO_N(io_tree_files); i++) {
		char rel[64];
		Trimmed_nurbs_t *a = NULL, *b = NULL;
		FILE *f = tmpfile();
		snprintf(rel, sizeof rel, "data/%s", io_tree_files[i]);
		CHECK_INT(Trim_read_trimmed_nurbs_file(tl_srcpath(rel), &a), 0);
		CHECK(f != NULL);
		if (!a || !f)
			continue;
		CHECK_INT(Trim_write_trimmed_nurbs(f, a), 0);
		rewind(f);
		CHECK_INT(Trim_read_trimmed_nurbs(f, &b), 0);
		CHECK_MSG(b && io_tnurbs_equal(a, b), "%s changed in a round "
		          "trip", io_tree_files[i]);
		fclose(f);
		Trim_free_trimmed_nurbs(a);
		Trim_free_trimmed_nurbs(b);
	}
}

/* The committed examples are exactly what the writer makes of them. */
static void
examples_are_in_canonical_form(void)
{
	int i;
	for (i = 0; i < IO_N(io_tree_files); i++) {
		char rel[64], *want, *got;
		Trimmed_nurbs_t *t = NULL;
		snprintf(rel, sizeof rel, "data/%s", io_tree_files[i]);
		CHECK_INT(Trim_read_trimmed_nurbs_file(tl_srcpath(rel), &t), 0);
		if (!t)
			continue;
		CHECK_INT(Trim_save_trimmed_nurbs_file(scratch("canon.tree"),
		                                       t), 0);
		want = io_slurp(tl_srcpath(rel));
		got = io_slurp(scratch("canon.tree"));
		CHECK_MSG(want && got && strcmp(want, got) == 0,
		          "%s is not what the writer writes", rel);
		free(want);
		free(got);
		Trim_free_trimmed_nurbs(t);
	}
	unlink(scratch("canon.tree"));
}

/* Awkward doubles survive: tiny, huge, negative zero, 0.1, 1/3. */
static void
round_trip_awkward_numbers(void)
{
	static const REAL v[] = { 0.1, 1.0 / 3, -0.0, 1e-300, 4.9e-324,
	                          1.7976931348623157e308, -123456.789e10,
	                          0.30000000000000004 };
	nurbs_surface *a = NULL, *b = NULL;
	FILE *f = tmpfile();
	int i;
	CHECK_INT(Trim_read_nurbs_file(tl_srcpath("data/wave.db"), &a), 0);
	if (!a || !f)
		return;
	/* The weights too, as far as they may differ (a factor of 1e12). */
	for (i = 0; i < IO_N(v); i++) {
		REAL w = fabs(v[i]);
		a->cp[i + 1].x = v[i];
		a->cp[i + 1].w = w >= 1e-5 && w <= 1e5 ? w : 1.0 / 3;
	}
	CHECK_INT(Trim_write_nurbs(f, a), 0);
	rewind(f);
	CHECK_INT(Trim_read_nurbs(f, &b), 0);
	CHECK(b && io_nurbs_equal(a, b));
	if (b)
		CHECK(signbit(b->cp[3].x));
	fclose(f);
	Trim_free_nurbs(a);
	Trim_free_nurbs(b);
}

static void
writer_refuses_invalid_objects(void)
{
	nurbs_surface *a = NULL;
	Trimmed_nurbs_t *t = NULL;
	FILE *f = tmpfile();
	CHECK_INT(Trim_read_nurbs_file(tl_srcpath("data/plane.db"), &a), 0);
	CHECK_INT(Trim_read_trimmed_nurbs_file(tl_srcpath("data/islands.tree"),
	                                       &t), 0);
	if (!a || !t || !f)
		return;
	a->cp[2].w = 0.0;
	CHECK_INT(Trim_write_nurbs(f, a), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "control point 2 has weight 0");
	CHECK_INT(ftell(f), 0);
	CHECK_INT(Trim_save_nurbs_file(scratch("bad.db"), a),
	          _TRIM_ERR_GENERIC);
	CHECK(access(scratch("bad.db"), F_OK) != 0);
	a->cp[2].w = 1.0;
	a->kv[3] = -1.0;
	CHECK_INT(Trim_write_nurbs(f, a), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "knots in v: knot 3 (-1)");
	a->kv[3] = 0.5;
	free(a->name);
	a->name = strdup("two\nlines");
	CHECK_INT(Trim_write_nurbs(f, a), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "control character");
	/* Wrong alternation inside the tree, and a point outside. */
	t->tree.curves[1].sub.curves[2].sub.holes = TRUE;
	CHECK_INT(Trim_write_trimmed_nurbs(f, t), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "subtree of trimming curve 1.2 has "
	                                 "holes = 1");
	t->tree.curves[1].sub.curves[2].sub.holes = FALSE;
	t->tree.curves[1].sub.curves[1].vertices[2].x = 1.5;
	CHECK_INT(Trim_write_trimmed_nurbs(f, t), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "trimming curve 1.1: point 2 (1.5, ");
	CHECK_INT(ftell(f), 0);
	CHECK_INT(Trim_write_nurbs(NULL, a), _TRIM_ERR_FWRITE);
	fclose(f);
	Trim_free_nurbs(a);
	Trim_free_trimmed_nurbs(t);
}

static void
save_replaces_and_keeps_mode(void)
{
	nurbs_surface *a = NULL, *b = NULL;
	const char *path = scratch("mode.db");
	struct stat st;
	FILE *f = fopen(path, "w");
	CHECK(f != NULL);
	if (!f)
		return;
	fputs("old\n", f);
	fclose(f);
	chmod(path, 0640);
	CHECK_INT(Trim_read_nurbs_file(tl_srcpath("data/vase.db"), &a), 0);
	CHECK_INT(Trim_save_nurbs_file(path, a), 0);
	CHECK_INT(Trim_read_nurbs_file(path, &b), 0);
	CHECK(a && b && io_nurbs_equal(a, b));
	CHECK(stat(path, &st) == 0 && (st.st_mode & 07777) == 0640);
	CHECK_INT(scratch_count(), 1);
	unlink(path);
	Trim_free_nurbs(a);
	Trim_free_nurbs(b);
}

static void
save_into_missing_directory_fails_cleanly(void)
{
	nurbs_surface *a = NULL;
	CHECK_INT(Trim_read_nurbs_file(tl_srcpath("data/plane.db"), &a), 0);
	if (!a)
		return;
	CHECK_INT(Trim_save_nurbs_file(scratch("no/such/dir/x.db"), a),
	          _TRIM_ERR_FWRITE);
	CHECK_CONTAINS(Trim_error_msg(), "no/such/dir/x.db: cannot create a "
	                                 "temporary file");
	CHECK_INT(Trim_save_nurbs_file("", a), _TRIM_ERR_FWRITE);
	Trim_free_nurbs(a);
}

/* A directory is no file to save to: the save fails before writing,
 * saying so, and the directory and its content stay. */
static void
save_over_a_directory_keeps_it(void)
{
	nurbs_surface *a = NULL;
	const char *dir = scratch("adir");
	char inner[4300];
	CHECK_INT(Trim_read_nurbs_file(tl_srcpath("data/plane.db"), &a), 0);
	CHECK(mkdir(dir, 0755) == 0);
	snprintf(inner, sizeof inner, "%s/keep", dir);
	fclose(fopen(inner, "w"));
	if (!a)
		return;
	CHECK_INT(Trim_save_nurbs_file(dir, a), _TRIM_ERR_FWRITE);
	CHECK_CONTAINS(Trim_error_msg(), "is a directory");
	CHECK(access(inner, F_OK) == 0);
	CHECK_INT(scratch_count(), 1); /* no temporary file left */
	unlink(inner);
	rmdir(dir);
	Trim_free_nurbs(a);
}

/* Saving through a symbolic link updates its target; the link stays. */
static void
save_through_a_symlink(void)
{
	nurbs_surface *a = NULL, *b = NULL;
	char target[4300];
	const char *link = scratch("link.db");
	struct stat st;
	snprintf(target, sizeof target, "%s", scratch("target.db"));
	CHECK_INT(Trim_read_nurbs_file(tl_srcpath("data/wave.db"), &a), 0);
	fclose(fopen(target, "w"));
	CHECK(symlink("target.db", link) == 0);
	if (!a)
		return;
	CHECK_INT(Trim_save_nurbs_file(link, a), 0);
	CHECK(lstat(link, &st) == 0 && S_ISLNK(st.st_mode));
	CHECK_INT(Trim_read_nurbs_file(target, &b), 0);
	CHECK(b && io_nurbs_equal(a, b));
	CHECK_INT(scratch_count(), 2);
	unlink(link);
	unlink(target);
	Trim_free_nurbs(a);
	Trim_free_nurbs(b);
}

/* A write that fails midway (file size limit: EFBIG) leaves the
 * previous file byte for byte. */
static void
failed_save_keeps_the_old_file(void)
{
	Trimmed_nurbs_t *t = NULL;
	const char *path = scratch("old.tree");
	struct rlimit old, small;
	char *before, *after;
	CHECK_INT(Trim_read_trimmed_nurbs_file(
		          tl_srcpath("data/nurbs-trim.tree"), &t), 0);
	if (!t)
		return;
	CHECK_INT(Trim_save_trimmed_nurbs_file(path, t), 0);
	before = io_slurp(path);
	Trim_free_trimmed_nurbs(t);
	t = NULL;
	CHECK_INT(Trim_read_trimmed_nurbs_file(tl_srcpath("data/baseline.tree"),
	                                       &t), 0);
	if (!t || !before || getrlimit(RLIMIT_FSIZE, &old) != 0) {
		free(before);
		Trim_free_trimmed_nurbs(t);
		return;
	}
	signal(SIGXFSZ, SIG_IGN);
	small = old;
	small.rlim_cur = 1000; /* baseline.tree is about 5 kB */
	CHECK(setrlimit(RLIMIT_FSIZE, &small) == 0);
	CHECK_INT(Trim_save_trimmed_nurbs_file(path, t), _TRIM_ERR_FWRITE);
	setrlimit(RLIMIT_FSIZE, &old);
	CHECK_CONTAINS(Trim_error_msg(), "File too large");
	after = io_slurp(path);
	CHECK(after && strcmp(before, after) == 0);
	CHECK_INT(scratch_count(), 1);
	unlink(path);
	free(before);
	free(after);
	Trim_free_trimmed_nurbs(t);
}

/* The public stream save: what a caller writes lands atomically
 * through a symbolic link (the link stays); a save closed with ok = 0
 * leaves the previous file and no temporary one; a bad mode is named. */
static void
stream_save_follows_the_rules(void)
{
	char target[4300], link[4300];
	Trim_save_t *s;
	struct stat st;
	char *got;
	/* scratch() reuses its buffers: keep copies */
	snprintf(target, sizeof target, "%s", scratch("figure-target.svg"));
	snprintf(link, sizeof link, "%s", scratch("figure.svg"));
	fclose(fopen(target, "w"));
	CHECK(symlink("figure-target.svg", link) == 0);
	s = Trim_save_open(link, "wb");
	CHECK(s != NULL && Trim_save_stream(s) != NULL);
	if (!s)
		return;
	fputs("<svg/>\n", Trim_save_stream(s));
	CHECK_INT(scratch_count(), 3); /* the temporary file beside it */
	CHECK_INT(Trim_save_close(s, 1), 0);
	CHECK(lstat(link, &st) == 0 && S_ISLNK(st.st_mode));
	got = io_slurp(target);
	CHECK_STR(got ? got : "", "<svg/>\n");
	free(got);
	/* A failed writer: the old content stays, nothing lingers. */
	s = Trim_save_open(link, "w");
	CHECK(s != NULL);
	if (s) {
		fputs("half a fig", Trim_save_stream(s));
		CHECK_INT(Trim_save_close(s, 0), _TRIM_ERR_FWRITE);
	}
	got = io_slurp(target);
	CHECK_STR(got ? got : "", "<svg/>\n");
	free(got);
	CHECK_INT(scratch_count(), 2);
	CHECK(Trim_save_open(link, "a") == NULL);
	CHECK_CONTAINS(Trim_error_msg(), "save mode \"a\"");
	CHECK(Trim_save_open(scratch("no/dir/x.png"), "wb") == NULL);
	CHECK_CONTAINS(Trim_error_msg(), "no/dir/x.png: cannot create");
	CHECK_INT(Trim_save_close(NULL, 1), _TRIM_ERR_FWRITE);
	unlink(link);
	unlink(target);
}

/* Read the FIFO open at fd until its writer closes it; never waits
 * more than 20 s for data, so that a save that renamed a file over
 * the FIFO fails the test instead of hanging it. */
static size_t
drain(int fd, char *buf, size_t cap)
{
	struct pollfd p = { fd, POLLIN, 0 };
	size_t got = 0;
	while (got + 1 < cap && poll(&p, 1, 20000) > 0) {
		ssize_t n = read(fd, buf + got, cap - 1 - got);
		if (n > 0)
			got += (size_t)n;
		else if (n == 0 || errno != EAGAIN)
			break; /* the writer closed it */
	}
	buf[got] = '\0';
	return got;
}

/* A FIFO is written in place (a rename would replace the node): the
 * reader gets the data, and the FIFO is still one. */
static void
stream_save_writes_into_a_fifo(void)
{
	const char *fifo = scratch("pipe");
	Trim_save_t *s;
	struct stat st;
	char buf[64];
	int fd, status = -1;
	pid_t child;
	CHECK(mkfifo(fifo, 0600) == 0);
	/* The read end first, so that the writer's open does not wait. */
	fd = open(fifo, O_RDONLY | O_NONBLOCK);
	CHECK(fd >= 0);
	if (fd < 0)
		return;
	child = fork();
	if (child == 0) { /* the writer */
		alarm(30);
		s = Trim_save_open(fifo, "wb");
		if (!s)
			_exit(2);
		fputs("through the pipe\n", Trim_save_stream(s));
		_exit(Trim_save_close(s, 1) == 0 ? 0 : 1);
	}
	CHECK(child > 0);
	if (child > 0) {
		drain(fd, buf, sizeof buf);
		CHECK_STR(buf, "through the pipe\n");
		CHECK(waitpid(child, &status, 0) == child);
		CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0);
	}
	close(fd);
	CHECK(lstat(fifo, &st) == 0 && S_ISFIFO(st.st_mode));
	CHECK_INT(scratch_count(), 1);
	unlink(fifo);
}

/* Copies are deep and equal; a new trimmed surface has the whole
 * square active. */
static void
copy_and_new_from(void)
{
	Trimmed_nurbs_t *t = NULL, *c, *n;
	CHECK_INT(Trim_read_trimmed_nurbs_file(tl_srcpath("data/baseline.tree"),
	                                       &t), 0);
	if (!t)
		return;
	c = Trim_copy_trimmed_nurbs(t);
	CHECK(c && io_tnurbs_equal(t, c));
	if (c) {
		CHECK(c->nurbs != t->nurbs && c->nurbs->cp != t->nurbs->cp);
		CHECK(c->tree.curves != t->tree.curves);
		c->tree.curves[1].vertices[1].x = 0.5;
		CHECK(t->tree.curves[1].vertices[1].x == 0.0);
	}
	n = Trim_new_trimmed_nurbs_from(t->nurbs);
	CHECK(n != NULL);
	if (n) {
		CHECK_INT(n->tree.holes, TRUE);
		CHECK_INT(n->tree.ncurves, 0);
		CHECK(io_nurbs_equal(n->nurbs, t->nurbs));
		CHECK_INT(Trim_check_trimmed_nurbs(n), 0);
	}
	CHECK(Trim_copy_trimmed_nurbs(NULL) == NULL);
	CHECK(Trim_new_trimmed_nurbs_from(NULL) == NULL);
	Trim_free_trimmed_nurbs(t);
	Trim_free_trimmed_nurbs(c);
	Trim_free_trimmed_nurbs(n);
}

int
main(void)
{
	TL_RUN(round_trip_db_examples_exactly);
	TL_RUN(round_trip_tree_examples_exactly);
	TL_RUN(examples_are_in_canonical_form);
	TL_RUN(round_trip_awkward_numbers);
	TL_RUN(writer_refuses_invalid_objects);
	TL_RUN(save_replaces_and_keeps_mode);
	TL_RUN(save_into_missing_directory_fails_cleanly);
	TL_RUN(save_over_a_directory_keeps_it);
	TL_RUN(save_through_a_symlink);
	TL_RUN(failed_save_keeps_the_old_file);
	TL_RUN(stream_save_follows_the_rules);
	TL_RUN(stream_save_writes_into_a_fifo);
	TL_RUN(copy_and_new_from);
	rmdir(scratch_dir());
	return tl_done();
}
