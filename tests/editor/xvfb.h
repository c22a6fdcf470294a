/* xvfb.h - start a private Xvfb for one GUI test (header only).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Each GUI test runs its own server, found with -displayfd, so tests
 * running in parallel never share or guess a display number.
 */
#ifndef TESTS_EDITOR_XVFB_H
#define TESTS_EDITOR_XVFB_H

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

static pid_t xvfb_pid;

static void
xvfb_stop(void)
{
	if (xvfb_pid > 0) {
		kill(xvfb_pid, SIGTERM);
		waitpid(xvfb_pid, NULL, 0);
		xvfb_pid = 0;
	}
}

/* Start Xvfb with screen "WxHxD" and set DISPLAY; 0 on success. */
static int
xvfb_start(const char *xvfb, const char *screen)
{
	int fds[2];
	char buf[32], fdarg[40];
	ssize_t n, got = 0;

	if (pipe(fds) != 0)
		return -1;
	xvfb_pid = fork();
	if (xvfb_pid < 0)
		return -1;
	if (xvfb_pid == 0) {
		close(fds[0]);
		/* A test that aborts never runs its atexit handler: the
		 * server goes with it, and never holds the test's stdout. */
		prctl(PR_SET_PDEATHSIG, SIGTERM);
		snprintf(fdarg, sizeof(fdarg), "%d", fds[1]);
		if (!freopen("/dev/null", "w", stderr)
		    || !freopen("/dev/null", "w", stdout))
			_exit(126);
		execlp(xvfb, xvfb, "-displayfd", fdarg, "-screen", "0", screen,
		    "-nolisten", "tcp", "-noreset", (char *)NULL);
		_exit(127);
	}
	close(fds[1]);
	while (got < (ssize_t)sizeof(buf) - 1
	    && (n = read(fds[0], buf + got, sizeof(buf) - 1 - (size_t)got))
	        > 0) {
		got += n;
		if (memchr(buf, '\n', (size_t)got))
			break;
	}
	close(fds[0]);
	if (got <= 0)
		return -1;
	buf[got] = '\0';
	buf[strcspn(buf, "\n")] = '\0';
	snprintf(fdarg, sizeof(fdarg), ":%s", buf);
	setenv("DISPLAY", fdarg, 1);
	atexit(xvfb_stop);
	return 0;
}

#endif /* TESTS_EDITOR_XVFB_H */
