/* bench-validate.c - how long one drag update of the editor's model
 * takes on a document of a few thousand points: the move, the
 * validation and the export for tessellation, against the baseline of
 * testing every pair of segments.  `make bench` runs it.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>

#include <glib.h>

#include "fixtures.h"
#include "editor/model/dedit-geom.h"
#include "editor/model/dedit-validate.h"

#define LOOPS_SIDE 8 /* 8 x 8 loops ... */
#define LOOP_POINTS 64 /* ... of 64 points: 4096 points */

/* Every pair of segments of the document: the baseline. */
static int
all_pairs(const DeditModel *m)
{
	int n = dedit_model_n_loops(m), hits = 0;

	for (int i = 0; i < n; i++) {
		const DeditLoop *a = dedit_model_loop_nth(m, i);
		for (int j = i; j < n; j++) {
			const DeditLoop *b = dedit_model_loop_nth(m, j);
			for (int s = 0; s < a->nsamp; s++)
				for (int t = i == j ? s + 2 : 0; t < b->nsamp;
				     t++) {
					if (i == j && s == 0
					    && t == a->nsamp - 1)
						continue;
					hits += dedit_geom_segments_meet(
					    a->samp[s],
					    a->samp[(s + 1) % a->nsamp],
					    b->samp[t],
					    b->samp[(t + 1) % b->nsamp]);
				}
		}
	}
	return hits;
}

int
main(void)
{
	DeditModel *m = fx_model();
	point_r2 p[LOOP_POINTS];

	for (int i = 0; i < LOOPS_SIDE; i++)
		for (int j = 0; j < LOOPS_SIDE; j++) {
			double cx = (i + 0.5) / LOOPS_SIDE,
			       cy = (j + 0.5) / LOOPS_SIDE;
			for (int k = 0; k < LOOP_POINTS; k++) {
				double a = 2 * G_PI * k / LOOP_POINTS;
				double r
				    = 0.4 / LOOPS_SIDE * (1 + 0.1 * sin(5 * a));
				p[k] = (point_r2) { cx + r * cos(a),
					cy + r * sin(a) };
			}
			dedit_model_add_polyline(m, p, LOOP_POINTS, NULL, NULL);
		}
	guint id = dedit_model_loop_nth(m, 0)->id;
	const int rounds = 50;

	gint64 t0 = g_get_monotonic_time();
	int base_hits = 0;
	for (int r = 0; r < 3; r++)
		base_hits += all_pairs(m);
	double base_ms = (g_get_monotonic_time() - t0) / 1000.0 / 3;

	dedit_model_begin_drag(m, "Move point");
	int problems = 0;
	t0 = g_get_monotonic_time();
	for (int r = 0; r < rounds; r++) {
		point_r2 q = dedit_model_loop_nth(m, 0)->pts[0];
		q.x += 0.0001;
		dedit_model_move_point(m, id, 0, q, NULL);
		GPtrArray *probs = dedit_model_validate(m);
		problems += (int)probs->len;
		g_ptr_array_unref(probs);
		Trimmed_nurbs_t *t = dedit_model_to_trimmed_nurbs(m);
		dedit_model_free_trimmed_nurbs(t);
	}
	double drag_ms = (g_get_monotonic_time() - t0) / 1000.0 / rounds;
	dedit_model_end_drag(m);

	printf("document: %d loops, %d points\n", LOOPS_SIDE * LOOPS_SIDE,
	    LOOPS_SIDE * LOOPS_SIDE * LOOP_POINTS);
	printf(
	    "baseline, all pairs of segments:        %8.3f ms (%d meetings)\n",
	    base_ms, base_hits);
	printf(
	    "drag update (move+validate+export):     %8.3f ms (%d problems)\n",
	    drag_ms, problems);
	printf("ratio baseline / drag update:           %8.1f x\n",
	    drag_ms > 0 ? base_ms / drag_ms : 0.0);
	dedit_model_free(m);
	return 0;
}
