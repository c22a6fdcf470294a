/* bench-render.c - the renderer's frames per second in each mode, side
 * by side with Mesa's llvmpipe through OSMesa on the same meshes, view and
 * image size (800x600; 10k, 100k and 1M triangles).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Both sides draw a wave grid seen as the guide's examples see a surface.
 * llvmpipe draws it as an OpenGL program would for the same picture:
 * lines (wireframe), lines with linear fog (depth cueing), a polygon-offset
 * fill and depth-tested lines (hidden line), fixed-function flat and
 * smooth two-sided lighting (flat, Gouraud) and a per-pixel GLSL shader
 * (Phong), from vertex buffers.  Each frame clears colour and depth and
 * ends with glFinish().  The ratio is ours / llvmpipe, measured in this
 * run.
 */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <trim/trim-core.h>

#include "render/persp.h"
#include "render/render.h"
#include "render/meshes.h"

#ifdef HAVE_OSMESA_BENCH
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#endif

#define W 800
#define H 600
#define MIN_SECONDS 0.2
#define MIN_FRAMES 2
/* Each side is timed in ROUNDS alternating rounds and keeps its best:
 * a load spike on a shared machine then hurts neither side's figure. */
#define ROUNDS 3

static const char *mode_names[] = { "wireframe", "depthcueing", "hiddenline",
	                            "flat", "gouraud", "phong" };

static double
now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

struct ours {
	trim_scene *sc;
};

static void
ours_prepare(struct ours *o, Trimmed_surface_t *ts, int mode)
{
	Visual_par_t vis;
	Obj_attrib_t attr;
	Trim_default_visual(&vis);
	Trim_default_attrib(&attr);
	vis.mode = (Drawing_mode_t)mode;
	vis.pos.teta = 0.0;
	if (trim_scene_new(&vis, &attr, &ts, 1, &o->sc) != 0) {
		fprintf(stderr, "bench-render: %s\n", Trim_error_msg());
		exit(1);
	}
}

/* Frames per second of one round. */
static double
ours_fps(const struct ours *o, const View_par_t *view0, trim_pixbuf *pb)
{
	double t0 = now(), t;
	int frames = 0;
	do {
		View_par_t view = *view0;
		trim_pixbuf_clear(pb, 0);
		if (trim_scene_render(o->sc, &view, pb, 0, 0, W, H) != 0) {
			fprintf(stderr, "bench-render: %s\n", Trim_error_msg());
			exit(1);
		}
		frames++;
		t = now() - t0;
	} while (t < MIN_SECONDS || frames < MIN_FRAMES);
	return frames / t;
}

#ifdef HAVE_OSMESA_BENCH
/* ------------------------------------------------------------------ */
/* The llvmpipe side */

struct gl_mesh {
	GLuint vbo[4]; /* positions, normals, triangles, edges */
	int ntri, nseg;
	GLuint phong;
};

static const char *phong_vs =
	"varying vec3 N;\n"
	"void main() { N = gl_Normal; gl_Position = ftransform(); }\n";
static const char *phong_fs =
	"uniform vec3 L, V, col; uniform float ka, kd, ks, gloss;\n"
	"varying vec3 N;\n"
	"void main() {\n"
	"  vec3 n = normalize(N); if (!gl_FrontFacing) n = -n;\n"
	"  float nl = dot(n, L), s = 0.0;\n"
	"  if (nl > 0.0) s = pow(max(dot(2.0 * nl * n - L, V), 0.0), gloss);\n"
	"  gl_FragColor = vec4(col * (ka + kd * max(nl, 0.0)) + ks * s, 1.0);\n"
	"}\n";

static GLuint
shader(GLenum type, const char *src)
{
	GLuint s = glCreateShader(type);
	GLint ok = 0;
	glShaderSource(s, 1, &src, NULL);
	glCompileShader(s);
	glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
	if (!ok) {
		fprintf(stderr, "bench-render: GLSL compile failed\n");
		exit(1);
	}
	return s;
}

static void
gl_upload(const Trimmed_surface_t *ts, struct gl_mesh *m)
{
	size_t n = (size_t)ts->npt;
	float *pos = malloc(n * 3 * sizeof *pos), *nrm = calloc(n * 3, sizeof *nrm);
	GLuint *tri = malloc((size_t)ts->npol * 3 * sizeof *tri);
	GLuint *seg = malloc(((size_t)ts->nseg + 1) * 2 * sizeof *seg);
	int i, k;
	GLuint prog;
	if (!pos || !nrm || !tri || !seg)
		exit(1);
	for (i = 0; i < ts->npt; i++) {
		pos[3 * i] = (float)ts->surface.pt[i + 1].x;
		pos[3 * i + 1] = (float)ts->surface.pt[i + 1].y;
		pos[3 * i + 2] = (float)ts->surface.pt[i + 1].z;
	}
	for (i = 0; i < ts->npol; i++) {
		const int *p = ts->surface.pol[i + 1];
		const float *a = pos + 3 * (p[0] - 1), *b = pos + 3 * (p[1] - 1),
		            *c = pos + 3 * (p[2] - 1);
		float u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
		float v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
		float fn[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
			        u[0] * v[1] - u[1] * v[0] };
		for (k = 0; k < 3; k++) {
			tri[3 * i + k] = (GLuint)(p[k] - 1);
			nrm[3 * (p[k] - 1)] += fn[0];
			nrm[3 * (p[k] - 1) + 1] += fn[1];
			nrm[3 * (p[k] - 1) + 2] += fn[2];
		}
	}
	for (i = 0; i < ts->nseg; i++) {
		seg[2 * i] = (GLuint)(ts->surface.seg[i + 1][0] - 1);
		seg[2 * i + 1] = (GLuint)(ts->surface.seg[i + 1][1] - 1);
	}
	glGenBuffers(4, m->vbo);
	glBindBuffer(GL_ARRAY_BUFFER, m->vbo[0]);
	glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(n * 3 * sizeof *pos), pos,
	             GL_STATIC_DRAW);
	glBindBuffer(GL_ARRAY_BUFFER, m->vbo[1]);
	glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(n * 3 * sizeof *nrm), nrm,
	             GL_STATIC_DRAW);
	glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m->vbo[2]);
	glBufferData(GL_ELEMENT_ARRAY_BUFFER,
	             (GLsizeiptr)((size_t)ts->npol * 3 * sizeof *tri), tri,
	             GL_STATIC_DRAW);
	glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m->vbo[3]);
	glBufferData(GL_ELEMENT_ARRAY_BUFFER,
	             (GLsizeiptr)((size_t)ts->nseg * 2 * sizeof *seg), seg,
	             GL_STATIC_DRAW);
	m->ntri = ts->npol;
	m->nseg = ts->nseg;
	prog = glCreateProgram();
	glAttachShader(prog, shader(GL_VERTEX_SHADER, phong_vs));
	glAttachShader(prog, shader(GL_FRAGMENT_SHADER, phong_fs));
	glLinkProgram(prog);
	m->phong = prog;
	free(pos);
	free(nrm);
	free(tri);
	free(seg);
}

/* The same perspective as Trim_persp3 for view: modelview from the
 * viewer frame, a frustum through the same window. */
static void
gl_view(View_par_t *view)
{
	const struct trim_persp *st;
	double m[16] = { 0 }, n, f, hw, hh;
	int k;
	Trim_persp3_par(view, 0, 0, W, H);
	st = trim_persp_current();
	for (k = 0; k < 3; k++) {
		m[4 * k] = st->f.right[k];
		m[4 * k + 1] = st->f.up[k];
		m[4 * k + 2] = -st->f.fwd[k];
	}
	for (k = 0; k < 3; k++)
		m[12 + k] = -(m[k] * st->f.cop[0] + m[4 + k] * st->f.cop[1] +
		              m[8 + k] * st->f.cop[2]);
	m[15] = 1.0;
	n = (st->f.dist - view->r) * 0.5;
	f = st->f.dist + view->r * 1.5;
	hw = W / (2.0 * st->scale);
	hh = H / (2.0 * st->scale);
	glMatrixMode(GL_PROJECTION);
	glLoadIdentity();
	glFrustum((st->ox - hw) * n / st->di, (st->ox + hw) * n / st->di,
	          (st->oy - hh) * n / st->di, (st->oy + hh) * n / st->di, n, f);
	glMatrixMode(GL_MODELVIEW);
	glLoadMatrixd(m);
	glFogf(GL_FOG_START, (float)(st->f.dist - view->r));
	glFogf(GL_FOG_END, (float)(st->f.dist + view->r));
}

static void
gl_lighting(const struct gl_mesh *m, int smooth)
{
	/* teta 0, fi -15: from +x, 15 degrees up, in world coordinates. */
	GLfloat L[4] = { 0.9659f, 0.0f, 0.2588f, 0.0f };
	GLfloat amb[4] = { 0.3f * 239 / 255, 0.3f * 239 / 255, 0.3f * 239 / 255, 1 };
	GLfloat dif[4] = { 0.5f * 239 / 255, 0.5f * 239 / 255, 0.5f * 239 / 255, 1 };
	GLfloat one[4] = { 1, 1, 1, 1 }, zero[4] = { 0, 0, 0, 1 };
	(void)m;
	glEnable(GL_LIGHTING);
	glEnable(GL_LIGHT0);
	glLightfv(GL_LIGHT0, GL_POSITION, L);
	glLightfv(GL_LIGHT0, GL_AMBIENT, one);
	glLightfv(GL_LIGHT0, GL_DIFFUSE, one);
	glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
	glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
	glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
	glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
	glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, zero);
	glShadeModel(smooth ? GL_SMOOTH : GL_FLAT);
}

static void
gl_draw(const struct gl_mesh *m, int lines)
{
	glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m->vbo[lines ? 3 : 2]);
	glDrawElements(lines ? GL_LINES : GL_TRIANGLES,
	               lines ? 2 * m->nseg : 3 * m->ntri, GL_UNSIGNED_INT, NULL);
}

static void
gl_frame(const struct gl_mesh *m, int mode)
{
	glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
	glDisable(GL_LIGHTING);
	glDisable(GL_FOG);
	glDisable(GL_POLYGON_OFFSET_FILL);
	glUseProgram(0);
	glColor3ub(239, 239, 239);
	switch (mode) {
	case _TRIM_WIREFRAME:
		glDisable(GL_DEPTH_TEST);
		gl_draw(m, 1);
		break;
	case _TRIM_DEPTHCUEING:
		glEnable(GL_DEPTH_TEST);
		glEnable(GL_FOG);
		gl_draw(m, 1);
		break;
	case _TRIM_HIDDENLINE:
		glEnable(GL_DEPTH_TEST);
		glEnable(GL_POLYGON_OFFSET_FILL);
		glPolygonOffset(1.0f, 1.0f);
		glColor3ub(0, 0, 0);
		gl_draw(m, 0);
		glDisable(GL_POLYGON_OFFSET_FILL);
		glColor3ub(239, 239, 239);
		gl_draw(m, 1);
		break;
	case _TRIM_FLAT:
	case _TRIM_GOURAUD:
		glEnable(GL_DEPTH_TEST);
		gl_lighting(m, mode == _TRIM_GOURAUD);
		gl_draw(m, 0);
		break;
	case _TRIM_PHONG:
		glEnable(GL_DEPTH_TEST);
		glUseProgram(m->phong);
		gl_draw(m, 0);
		break;
	}
	glFinish();
}

static void
gl_phong_uniforms(const struct gl_mesh *m, const View_par_t *view)
{
	const struct trim_persp *st = trim_persp_current();
	GLuint p = m->phong;
	(void)view;
	glUseProgram(p);
	glUniform3f(glGetUniformLocation(p, "L"), 0.9659f, 0.0f, 0.2588f);
	glUniform3f(glGetUniformLocation(p, "V"), (float)-st->f.fwd[0],
	            (float)-st->f.fwd[1], (float)-st->f.fwd[2]);
	glUniform3f(glGetUniformLocation(p, "col"), 239 / 255.f, 239 / 255.f,
	            239 / 255.f);
	glUniform1f(glGetUniformLocation(p, "ka"), 0.3f);
	glUniform1f(glGetUniformLocation(p, "kd"), 0.5f);
	glUniform1f(glGetUniformLocation(p, "ks"), 0.2f);
	glUniform1f(glGetUniformLocation(p, "gloss"), 10.0f);
	glUseProgram(0);
}

static double
gl_fps(const struct gl_mesh *m, int mode)
{
	double t0, t;
	int frames = 0;
	t0 = now();
	do {
		gl_frame(m, mode);
		frames++;
		t = now() - t0;
	} while (t < MIN_SECONDS || frames < MIN_FRAMES);
	return frames / t;
}
#endif /* HAVE_OSMESA_BENCH */

int
main(void)
{
	static const int sizes[] = { 71, 224, 707 }; /* 2 n^2 triangles */
	trim_pixbuf *pb = trim_pixbuf_new(W, H);
	int s, mode, pass = 1;
	double phong100k = 0.0;
#ifdef HAVE_OSMESA_BENCH
	void *buf = malloc((size_t)W * H * 4);
	OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
	if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
		fprintf(stderr, "bench-render: no OSMesa context\n");
		return 1;
	}
	glEnableClientState(GL_VERTEX_ARRAY);
	glEnableClientState(GL_NORMAL_ARRAY);
	printf("renderer at %dx%d, fps (higher is better); llvmpipe via "
	       "OSMesa: %s\n", W, H, (const char *)glGetString(GL_RENDERER));
#else
	printf("renderer at %dx%d, fps; OSMesa not found: no baseline\n", W, H);
#endif
	printf("%-9s %-12s %10s %10s %8s\n", "triangles", "mode", "trim", "llvmpipe",
	       "ratio");
	const char *only = getenv("BENCH_RENDER_ONLY"); /* e.g. "1" */
	for (s = 0; s < 3; s++) {
		Trimmed_surface_t *ts;
		if (only && strchr(only, '0' + s) == NULL)
			continue;
		ts = mesh_wave(sizes[s], 0.15, 1.0, 0);
		View_par_t view;
#ifdef HAVE_OSMESA_BENCH
		struct gl_mesh m;
		gl_upload(ts, &m);
		glBindBuffer(GL_ARRAY_BUFFER, m.vbo[0]);
		glVertexPointer(3, GL_FLOAT, 0, NULL);
		glBindBuffer(GL_ARRAY_BUFFER, m.vbo[1]);
		glNormalPointer(GL_FLOAT, 0, NULL);
#endif
		mesh_guide_view(&ts, 1, &view);
		for (mode = 0; mode < 6; mode++) {
			double ours = 0.0, base = 0.0, f;
			struct ours o;
			int r;
#ifdef HAVE_OSMESA_BENCH
			View_par_t v = view;
			gl_view(&v);
			gl_phong_uniforms(&m, &v);
			gl_frame(&m, mode); /* warm up: shaders, buffers */
#endif
			ours_prepare(&o, ts, mode);
			for (r = 0; r < ROUNDS; r++) {
				f = ours_fps(&o, &view, pb);
				ours = f > ours ? f : ours;
#ifdef HAVE_OSMESA_BENCH
				f = gl_fps(&m, mode);
				base = f > base ? f : base;
#endif
			}
			trim_scene_free(o.sc);
			printf("%-9d %-12s %10.1f %10.1f %8.2f\n", ts->npol,
			       mode_names[mode], ours, base,
			       base > 0 ? ours / base : 0.0);
			fflush(stdout);
			if (base > 0 && ours < 1.5 * base)
				pass = 0;
			if (s == 1 && mode == _TRIM_PHONG)
				phong100k = ours;
		}
#ifdef HAVE_OSMESA_BENCH
		glDeleteBuffers(4, m.vbo);
		glDeleteProgram(m.phong);
#endif
		mesh_free(ts);
	}
	printf("goal (>= 1.5x llvmpipe in every row): %s\n",
	       pass ? "met" : "NOT met");
	if (phong100k > 0)
		printf("goal (100k-triangle Phong >= 60 fps): %s (%.1f fps, %d "
		       "threads)\n", phong100k >= 60 ? "met" : "NOT met",
		       phong100k, (int)sysconf(_SC_NPROCESSORS_ONLN));
#ifdef HAVE_OSMESA_BENCH
	OSMesaDestroyContext(ctx);
	free(buf);
#endif
	trim_pixbuf_free(pb);
	return 0;
}
