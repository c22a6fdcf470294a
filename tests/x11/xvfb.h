/* xvfb.h - start a private Xvfb for one test (tests only).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Each server is started with -displayfd, so it picks a free display
 * number itself and parallel tests never collide.
 */
#ifndef TRIM_TESTS_X11_XVFB_H
#define TRIM_TESTS_X11_XVFB_H

#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

struct xvfb {
	pid_t pid;
	char display[32]; /* ":N" */
};

/* The Xvfb binary on PATH, or NULL. */
static inline const char *
xvfb_path(void)
{
	static char buf[4096];
	const char *path = getenv("PATH");
	const char *p = path ? path : "/usr/bin:/bin";

	while (*p) {
		size_t n = strcspn(p, ":");
		snprintf(buf, sizeof buf, "%.*s/Xvfb", (int)n, p);
		if (access(buf, X_OK) == 0)
			return buf;
		p += n;
		if (*p == ':')
			p++;
	}
	return NULL;
}

/* Start Xvfb with screen 0 as screen ("WxHxD") and the extra arguments
 * (NULL-terminated, may be NULL).  0 on success. */
static inline int
xvfb_start(struct xvfb *x, const char *screen, const char *const *extra)
{
	const char *bin = xvfb_path();
	int fd[2], n = 0, got = 0;
	char fdarg[16];
	const char *argv[32];
	struct pollfd pfd;

	if (!bin || pipe(fd) != 0)
		return -1;
	snprintf(fdarg, sizeof fdarg, "%d", fd[1]);
	argv[n++] = "Xvfb";
	argv[n++] = "-displayfd";
	argv[n++] = fdarg;
	argv[n++] = "-screen";
	argv[n++] = "0";
	argv[n++] = screen;
	argv[n++] = "-nolisten";
	argv[n++] = "tcp";
	while (extra && *extra && n < 30)
		argv[n++] = *extra++;
	argv[n] = NULL;
	x->pid = fork();
	if (x->pid == 0) {
		close(fd[0]);
		/* Quiet: its keyboard warnings are not ours. */
		if (!freopen("/dev/null", "w", stderr))
			_exit(127);
		execv(bin, (char *const *)(void *)argv);
		_exit(127);
	}
	close(fd[1]);
	pfd.fd = fd[0];
	pfd.events = POLLIN;
	strcpy(x->display, ":");
	while (x->pid > 0 && got < 20 && poll(&pfd, 1, 20000) > 0) {
		char c;
		if (read(fd[0], &c, 1) != 1 || c == '\n')
			break;
		x->display[1 + got++] = c;
		x->display[1 + got] = '\0';
	}
	close(fd[0]);
	if (got == 0) {
		if (x->pid > 0) {
			kill(x->pid, SIGTERM);
			waitpid(x->pid, NULL, 0);
		}
		return -1;
	}
	return 0;
}

static inline void
xvfb_stop(struct xvfb *x)
{
	if (x->pid > 0) {
		kill(x->pid, SIGTERM);
		waitpid(x->pid, NULL, 0);
	}
	x->pid = 0;
}

#endif /* TRIM_TESTS_X11_XVFB_H */
