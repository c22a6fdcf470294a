/* test-alloc-fail.c - every allocation of the readers and constructors
 * may fail: the call must then fail cleanly (error set, NULL result, no
 * leak, no crash).  Walks N = 1, 2, ... making the Nth allocation fail
 * until the operation succeeds.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "core/nurbs-alloc.h"
#include "io-util.h"
#include "testlib.h"

typedef int (*op_fn)(void);

static int
op_read_tree(void)
{
	Trimmed_nurbs_t *t = (Trimmed_nurbs_t *)1;
	int r = Trim_read_trimmed_nurbs_file(tl_srcpath("data/baseline.tree"),
	                                     &t);
	if (r) {
		CHECK(t == NULL);
		return r;
	}
	Trim_free_trimmed_nurbs(t);
	return 0;
}

static int
op_read_mesh(void)
{
	Trimmed_surface_t *m = (Trimmed_surface_t *)1;
	int r = Trim_read_mesh_file(tl_srcpath("data/cube-quads.m"), &m);
	if (r) {
		CHECK(m == NULL);
		return r;
	}
	Trim_delete_surface(m);
	return 0;
}

static Trimmed_nurbs_t *islands;

static int
op_copy(void)
{
	Trimmed_nurbs_t *c = Trim_copy_trimmed_nurbs(islands);
	if (!c)
		return Trim_error_number() ? Trim_error_number() : -1;
	CHECK(io_tnurbs_equal(c, islands));
	Trim_free_trimmed_nurbs(c);
	return 0;
}

/* Run op with the nth allocation failing, for n = 1.. until it works. */
static void
walk(op_fn op, const char *name)
{
	long n;
	for (n = 1; n < 100000; n++) {
		int r;
		Trim_error_clear();
		trim_mem_fail_at(n);
		r = op();
		trim_mem_fail_at(0);
		if (r == 0)
			break;
		CHECK_MSG(r == _TRIM_ERR_GENERIC, "%s, allocation %ld: code "
		          "%d (%s)", name, n, r, Trim_error_msg());
		CHECK_CONTAINS(Trim_error_msg(), "out of memory");
	}
	CHECK_MSG(n > 3, "%s: only %ld allocations", name, n);
	printf("# %s: %ld allocation failures survived\n", name, n - 1);
}

static void
read_tree_survives_every_allocation_failure(void)
{
	walk(op_read_tree, "baseline.tree");
}

static void
read_mesh_survives_every_allocation_failure(void)
{
	walk(op_read_mesh, "cube-quads.m");
}

static void
copy_survives_every_allocation_failure(void)
{
	CHECK_INT(Trim_read_trimmed_nurbs_file(tl_srcpath("data/islands.tree"),
	                                       &islands), 0);
	if (islands)
		walk(op_copy, "copy of islands.tree");
	Trim_free_trimmed_nurbs(islands);
}

int
main(void)
{
	TL_RUN(read_tree_survives_every_allocation_failure);
	TL_RUN(read_mesh_survives_every_allocation_failure);
	TL_RUN(copy_survives_every_allocation_failure);
	return tl_done();
}
