/* trim-io.h - libtrim extensions beyond the 2.0 guide: file writers,
 * path-based readers, copies, checks and .m meshes (owner: core io).
 *
 * Part of libtrim; see COPYING for the licence.
 * Included by <trim/trim-ext.h>; needs no X11.
 *
 * FILE FORMATS (the full reference is doc/formats.md)
 *
 * .db    a NURBS surface, the xcmodel layout: a "FILENAME : name" line
 *        (also "FILENAME:name"), then remark lines, each skipped as a
 *        whole line without looking at its text, before the degrees, the
 *        control point counts, the knot counts, the ncpu*ncpv control
 *        points "x y z w" (u outer, v inner) and the two knot vectors.
 *        Numbers may be separated by any white space.  A remark line that
 *        starts with a number is refused: it means a block held more
 *        values than its counts say.  Whatever follows the last knot is
 *        not read.
 *
 * .tree  a .db block, then this grammar (keywords are whole words,
 *        case-insensitive; '#' starts a comment to the end of the line
 *        anywhere after the .db block):
 *
 *          file     := db-block "TRIMMING_TREE" tree
 *          tree     := "HOLES" flag "CURVES" count curve*count
 *          curve    := polyline | nurbs
 *          polyline := "POLYLINE" n (s t)*n tree
 *          nurbs    := "NURBS" deg ncp nk (s t w)*ncp knot*nk tree
 *
 *        flag is 0 or 1.  The tree after a curve holds the loops directly
 *        inside it; its flag must be the negation of its parent level's.
 *        A file where it is not is REJECTED (not repaired), with an error
 *        at the offending flag: a silently "repaired" tree would turn a
 *        hole into material.  A polyline has n >= 3 pairwise distinct
 *        points; it is closed whether or not its last point repeats its
 *        first.  A NURBS trim has nk = ncp + deg + 1 non-decreasing knots,
 *        weights w > 0, control points in the unit square and must be
 *        closed (its two end points agree within 1e-9).  All points lie in
 *        [0,1] x [0,1].  Nothing may follow the tree but white space and
 *        comments.
 *
 * .m     Hugues Hoppe's mesh format, one record a line: "Vertex id x y z
 *        {attrs}", "Face id v1 v2 v3 [v4 ...] {attrs}", "Corner vid fid
 *        {attrs}", "Edge v1 v2 {attrs}"; '#' in the first column starts a
 *        comment line; blank lines are ignored.  Ids are positive and may
 *        be sparse; vertices must be defined before a face uses them.
 *
 * LIMITS, checked before anything is allocated: degrees <= 64, at most
 * 2^24 control points in a surface or curve, 2^24 points in a polyline
 * or mesh, 2^20 curves on one tree level, 256 tree levels, and never more
 * items than the rest of the file could hold (when its size is known).
 *
 * ERRORS.  Every reader returns 0, or _TRIM_ERR_FREAD with the error set
 * to "file:line:column: what was expected, what was found" (also in
 * _trim_error.file/.line/.column).  With a FILE * the file name is found
 * from /proc/self/fd when possible, else it is "<stream>".  Writers return
 * _TRIM_ERR_FWRITE when the file cannot be written, and _TRIM_ERR_GENERIC
 * when the object itself is invalid (the library never writes a file it
 * would refuse to read).  On failure the out-pointer is set to NULL.
 */
#ifndef TRIM_TRIM_IO_H
#define TRIM_TRIM_IO_H

#include <stdio.h>

#include <trim/trim-types.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------
 * Readers by path (the name in the messages is path as given)
 * ------------------------------------------------------------------- */

/* Read a .db / .tree file.  Free the result with Trim_free_nurbs() /
 * Trim_free_trimmed_nurbs().  _TRIM_ERR_FREAD also when the file cannot
 * be opened. */
TRIM_API int Trim_read_nurbs_file(const char *path, nurbs_surface **nurbs);
TRIM_API int Trim_read_trimmed_nurbs_file(const char *path,
                                          Trimmed_nurbs_t **tnurbs);

/* ---------------------------------------------------------------------
 * Writers
 * ------------------------------------------------------------------- */

/* Write a surface as .db / a trimmed surface as .tree to f.  Numbers are
 * written with the fewest digits (at most 17) that read back to exactly
 * the same double, so a write/read round trip is exact.  The stream is
 * not closed; errors of f itself are reported. */
TRIM_API int Trim_write_nurbs(FILE *f, const nurbs_surface *nurbs);
TRIM_API int Trim_write_trimmed_nurbs(FILE *f, const Trimmed_nurbs_t *tnurbs);

/* Save to the file path, atomically: the data goes to a temporary file in
 * the same directory, which is flushed, fsync()ed and renamed over path.
 * On any failure the temporary file is removed and a previous file at
 * path is left untouched.  A new file gets mode 0666 & ~umask; an
 * existing file keeps its mode.  When path is a symbolic link, the file
 * it points to is replaced and the link kept. */
TRIM_API int Trim_save_nurbs_file(const char *path,
                                  const nurbs_surface *nurbs);
TRIM_API int Trim_save_trimmed_nurbs_file(const char *path,
                                          const Trimmed_nurbs_t *tnurbs);

/* Any other file saved by the same rules (an application's figures, a
 * tool's image): Trim_save_open() gives a stream to write the data into,
 * Trim_save_stream() that stream, and Trim_save_close() puts the file in
 * place when ok is nonzero (0, or _TRIM_ERR_FWRITE with the error set)
 * and drops the temporary file when ok is zero (returning
 * _TRIM_ERR_FWRITE and leaving the caller's error as it was; a file
 * written in place keeps what was written).  Trim_save_close() closes
 * the stream (never fclose() it) and frees the handle, whatever happens.
 *
 * The rules, as for the saves above: a regular file, or a name that does
 * not exist yet, is written under a temporary name beside it, fsync()ed
 * and renamed over it; through a symbolic link the file it points to is
 * replaced.  What exists and is neither a regular file nor a directory
 * (a FIFO, a device such as /dev/null), and any link under /dev or
 * /proc (/dev/stdout, whatever it was redirected to), is appended to in
 * place, since a rename would replace the node or the file behind the
 * descriptor.  mode is "w" or "wb".  Trim_save_open() returns NULL with
 * the error set: _TRIM_ERR_FWRITE naming the file when it cannot be
 * written, _TRIM_ERR_GENERIC for another mode or when out of memory.
 * Trim_save_close(NULL, ok) returns _TRIM_ERR_FWRITE (and sets the error
 * only when ok is nonzero), so that a failed open needs no test before
 * the close. */
typedef struct Trim_save Trim_save_t;
TRIM_API Trim_save_t *Trim_save_open(const char *path, const char *mode);
TRIM_API FILE *Trim_save_stream(const Trim_save_t *save);
TRIM_API int Trim_save_close(Trim_save_t *save, int ok);

/* ---------------------------------------------------------------------
 * Checks, copies, construction
 * ------------------------------------------------------------------- */

/* Check an object against the rules the readers enforce (above): 0, or
 * _TRIM_ERR_GENERIC with a message naming the offending item (trees name
 * curves by path, "1.2" = curve 2 inside root curve 1). */
TRIM_API int Trim_check_nurbs(const nurbs_surface *nurbs);
TRIM_API int Trim_check_trimmed_nurbs(const Trimmed_nurbs_t *tnurbs);

/* A deep copy, freed with Trim_free_trimmed_nurbs(); NULL (error set) on
 * failure. */
TRIM_API Trimmed_nurbs_t *Trim_copy_trimmed_nurbs(const Trimmed_nurbs_t *src);

/* A trimmed surface made of a copy of nurbs and an empty tree with
 * holes = TRUE: the whole unit square is active.  Freed with
 * Trim_free_trimmed_nurbs(); NULL (error set) on failure. */
TRIM_API Trimmed_nurbs_t *
Trim_new_trimmed_nurbs_from(const nurbs_surface *nurbs);

/* ---------------------------------------------------------------------
 * .m meshes
 * ------------------------------------------------------------------- */

/* Read a .m mesh into a new library-made Trimmed_surface_t (free it with
 * Trim_delete_surface()).  It holds surface.pt[1..npt] (vertices in file
 * order; sparse ids are renumbered 1..npt), surface.pol[1..npol] and the
 * unique edges surface.seg[1..nseg] (each {lo, hi}, lo < hi, in order of
 * first use).  Triangles have pol[i][3] == 0; QUADS ARE KEPT AS QUADS;
 * faces of 5 or more vertices are split into a fan of triangles from
 * their first vertex (the fan's diagonals become edges too).  Vertex
 * normals from {normal=(x y z)} are kept inside the library (used for
 * shading) only when every vertex has one.  domain.* and grid are NULL.
 * Corner and Edge records are checked and otherwise ignored, as are
 * attributes the library does not use. */
TRIM_API int Trim_read_mesh(FILE *f, Trimmed_surface_t **tsurf);
TRIM_API int Trim_read_mesh_file(const char *path, Trimmed_surface_t **tsurf);

/* ---------------------------------------------------------------------
 * What a file holds
 * ------------------------------------------------------------------- */

/* The format of the file path, from its content where the content
 * names it, whatever the file's name: a mesh when its first line that is
 * not a '#' comment starts with Vertex, Face, Corner or Edge; a trimmed
 * surface when the word TRIMMING_TREE follows its first line.  Else (a
 * .db names no kind, and neither does a .tree whose keyword is
 * misspelt) the extension decides: .tree, .m, or a .db for any other;
 * the extension alone, too, for what is not a regular file (a pipe,
 * /dev/stdin), which is not read here, so that its reader still can.
 * Only the kind is decided: the reader of that kind then checks the
 * file.  TRIM_FILE_UNREADABLE, with the error set as the readers set it,
 * when the file cannot be opened (or is a directory). */
typedef enum {
	TRIM_FILE_UNREADABLE = -1,
	TRIM_FILE_DB,
	TRIM_FILE_TREE,
	TRIM_FILE_MESH
} Trim_file_kind_t;
TRIM_API Trim_file_kind_t Trim_file_kind(const char *path);

#ifdef __cplusplus
}
#endif

#endif /* TRIM_TRIM_IO_H */
