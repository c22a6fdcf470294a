/* dedit-settings.h - the GSettings schema id and key names, in one place.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef DEDIT_SETTINGS_H
#define DEDIT_SETTINGS_H

#define DEDIT_SCHEMA_ID DEDIT_APP_ID

#define DEDIT_KEY_MODE "mode"
#define DEDIT_KEY_LIGHT_TETA "light-teta"
#define DEDIT_KEY_LIGHT_FI "light-fi"
#define DEDIT_KEY_LIGHT_VIEWER "light-viewer"
#define DEDIT_KEY_COLOUR "surface-colour"
#define DEDIT_KEY_SUBDIVISION "subdivision"
#define DEDIT_KEY_NU "nu"
#define DEDIT_KEY_NV "nv"
#define DEDIT_KEY_SRT_LOG "srt-log"
#define DEDIT_KEY_CRT_LOG "crt-log"
#define DEDIT_KEY_SHOW_TIMING "show-timing"
#define DEDIT_KEY_SNAP_GRID "snap-grid"
#define DEDIT_KEY_SNAP_KNOTS "snap-knots"
#define DEDIT_KEY_SNAP_BORDER "snap-border"

#endif /* DEDIT_SETTINGS_H */
