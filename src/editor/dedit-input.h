/* dedit-input.h - input handling the editor's two panes share.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef DEDIT_INPUT_H
#define DEDIT_INPUT_H

#include <gtk/gtk.h>

/* Wheel steps of a scroll event, positive away from the user (down):
 * +-1 for a notched wheel, the vertical delta for smooth scrolling, 0 for
 * horizontal scrolling. */
static inline double
dedit_scroll_steps(const GdkEventScroll *ev)
{
	double dx = 0, dy = 0;

	if (ev->direction == GDK_SCROLL_UP)
		return -1;
	if (ev->direction == GDK_SCROLL_DOWN)
		return 1;
	if (ev->direction == GDK_SCROLL_SMOOTH)
		gdk_event_get_scroll_deltas((const GdkEvent *)ev, &dx, &dy);
	return dy;
}

#endif /* DEDIT_INPUT_H */
