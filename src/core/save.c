/* save.c - atomic saves (see save.h).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "core/error.h"
#include "core/save.h"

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
	int dirlen = slash ? (int)(slash - path + 1) : 0, tries, fd = -1;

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

/* Make the rename durable: fsync the directory of path. */
static void
sync_dir(const char *path)
{
	char dir[PATH_MAX];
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

/* Writing in place: the name exists and is no regular file, or names
 * a descriptor (/dev/stdout).  Appending, which for a device or a FIFO
 * is writing: stdout redirected to a file must not lose what is in it
 * (">>", or what the program printed before). */
static int
begin_in_place(struct trim_save *s, const char *path, const char *mode)
{
	s->tmp[0] = '\0';
	if (!(s->f = fopen(path, mode[1] == 'b' ? "abe" : "ae")))
		return save_error(s->path, "cannot write");
	return 0;
}

/* Links and nodes under /dev and /proc are devices and descriptors
 * (/dev/stdout, /dev/fd/3, /proc/self/fd/1), never documents, whatever
 * they lead to: /dev/stdout redirected to a file leads to that file,
 * which a rename would replace.  (A regular file there, in /dev/shm say,
 * is saved as any other.)  lst: the name's own lstat. */
static int
descriptor_name(const char *path, const struct stat *lst)
{
	return (strncmp(path, "/dev/", 5) == 0 ||
	        strncmp(path, "/proc/", 6) == 0) &&
	       !S_ISREG(lst->st_mode) && !S_ISDIR(lst->st_mode);
}

int
trim_save_begin(struct trim_save *s, const char *path, const char *mode)
{
	struct stat st;
	int fd, named, exists;
	memset(s, 0, sizeof *s);
	s->path = path;
	if (!path || !*path)
		return trim_error_set(_TRIM_ERR_FWRITE, "no file name to save "
		                      "to");
	if (strlen(path) >= sizeof s->target) {
		errno = ENAMETOOLONG;
		return save_error(path, "cannot write");
	}
	strcpy(s->target, path);
	named = lstat(path, &st) == 0;
	if (named && descriptor_name(path, &st))
		return begin_in_place(s, path, mode);
	/* Saving through a symbolic link replaces the file it points to,
	 * not the link (as editors do); a dangling link is replaced. */
	if (named && S_ISLNK(st.st_mode)) {
		char real[PATH_MAX];
		if (realpath(path, real))
			strcpy(s->target, real);
	}
	/* From here st is what the save would replace. */
	exists = stat(s->target, &st) == 0;
	if (exists && S_ISDIR(st.st_mode))
		return trim_error_set_file(_TRIM_ERR_FWRITE, path, 0, 0,
		                           "is a directory, not a file");
	if (exists && !S_ISREG(st.st_mode))
		return begin_in_place(s, s->target, mode);
	fd = create_temp(s->target, s->tmp, sizeof s->tmp);
	if (fd < 0)
		return _TRIM_ERR_FWRITE;
	/* An existing file keeps its permissions. */
	if (exists)
		(void)fchmod(fd, st.st_mode & 07777);
	if (!(s->f = fdopen(fd, mode))) {
		save_error(path, "cannot write");
		close(fd);
		unlink(s->tmp);
		return _TRIM_ERR_FWRITE;
	}
	return 0;
}

int
trim_save_end(struct trim_save *s, int ok)
{
	int r = ok ? 0 : _TRIM_ERR_FWRITE, in_place = !s->tmp[0];
	if (!s->f)
		return _TRIM_ERR_FWRITE;
	if (r == 0 && (fflush(s->f) != 0 || ferror(s->f)))
		r = save_error(s->path, "cannot write the data");
	/* A device need not sync (a pipe cannot). */
	if (r == 0 && !in_place && fsync(fileno(s->f)) != 0)
		r = save_error(s->path, "cannot write the data to disk");
	if (fclose(s->f) != 0 && r == 0)
		r = save_error(s->path, in_place ? "cannot close the file"
		                                 : "cannot close the temporary "
		                                   "file");
	s->f = NULL;
	if (in_place)
		return r;
	if (r == 0 && rename(s->tmp, s->target) != 0)
		r = save_error(s->path, "cannot replace the file");
	if (r) {
		unlink(s->tmp);
		return r;
	}
	sync_dir(s->target);
	return 0;
}

int
trim_save_atomic(const char *path, trim_save_fn fn, const void *obj)
{
	struct trim_save s;
	int r = trim_save_begin(&s, path, "w"), e;
	if (r)
		return r;
	r = fn(s.f, obj);
	e = trim_save_end(&s, r == 0);
	return r ? r : e;
}

/* ------------------------------------------------------------------
 * The public stream save (trim-io.h): the same begin and end, behind a
 * handle, so that a caller's own writer (cairo's, libpng's) gets the
 * rules without knowing struct trim_save.
 * ---------------------------------------------------------------- */

struct Trim_save {
	struct trim_save s;
	char *path; /* s.path points here: the caller's string may go */
};

Trim_save_t *
Trim_save_open(const char *path, const char *mode)
{
	Trim_save_t *h;
	if (!mode || (strcmp(mode, "w") != 0 && strcmp(mode, "wb") != 0)) {
		trim_error_set(_TRIM_ERR_GENERIC, "save mode \"%s\": "
		               "\"w\" or \"wb\" was expected",
		               mode ? mode : "(null)");
		return NULL;
	}
	if (!(h = calloc(1, sizeof *h)) ||
	    !(h->path = malloc(strlen(path ? path : "") + 1))) {
		free(h);
		trim_error_set(_TRIM_ERR_GENERIC, "out of memory opening "
		               "%s", path ? path : "(no file name)");
		return NULL;
	}
	strcpy(h->path, path ? path : "");
	if (trim_save_begin(&h->s, path ? h->path : NULL, mode)) {
		free(h->path);
		free(h);
		return NULL;
	}
	return h;
}

FILE *
Trim_save_stream(const Trim_save_t *save)
{
	return save ? save->s.f : NULL;
}

int
Trim_save_close(Trim_save_t *save, int ok)
{
	int r;
	if (!save) /* a failed open: its error stays, as ok = 0 wants */
		return ok ? trim_error_set(_TRIM_ERR_FWRITE, "no file being "
		                           "saved (Trim_save_open failed)")
		          : _TRIM_ERR_FWRITE;
	r = trim_save_end(&save->s, ok);
	free(save->path);
	free(save);
	return r;
}
