/* bench-occt.cc - libtrim's trimmed tessellation against OpenCASCADE's
 * BRepMesh_IncrementalMesh, at matched achieved deviation (`make bench`).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The only C++ of the project, and OCCT is a benchmark dependency only.
 * Each example .tree is read with libtrim's reader and rebuilt as OCCT
 * faces: the NURBS as a Geom_BSplineSurface (poles, weights, knots with
 * multiplicities), each trim loop as a wire of edges with 2D pcurves on
 * the surface (Geom2d_BSplineCurve for NURBS trims, segments for
 * polylines; the domain square mapped onto the knot range), oriented
 * from the trimming tree (active regions counter-clockwise, holes
 * clockwise).  OCCT faces have one outer wire, so every active loop of
 * the tree is a face with its direct holes (islands in holes are faces
 * of their own; a root hole level has the domain square as outer wire).
 * The faces are checked with BRepCheck_Analyzer and meshed together at a
 * deflection; the mesh's UV nodes (mapped back to the unit square) and
 * triangles are measured with the same code as libtrim's (deviation.h),
 * and the search for the cheapest run that meets each target is the one
 * of bench-tess (bench-common.h), in two tables: matched on
 * max(interior, boundary), then on max(closest, boundary).  The second
 * is the fair one for OCCT: it bounds the geometric deflection, not the
 * uv interpolation, so where an edge is straight in space but not
 * uniformly parametrized (the domain square's sides on baseline.tree) it
 * keeps long slivers whose interior deviation stays near 5e-2 at any
 * deflection.  OCCT's time is BRepMesh alone, on faces cleaned of any
 * earlier mesh (building the faces is set-up, like reading the file is
 * for libtrim).
 */
#include "config.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GCE2d_MakeSegment.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Poly_Triangulation.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Face.hxx>

#include <trim/trim-core.h>
#include <trim/trim-eval.h>

#include "bench-common.h"

namespace {

/* The knot range of the surface: domain (s, t) <-> (u, v). */
struct range {
	double u0, u1, v0, v1;
	gp_Pnt2d uv(double s, double t) const
	{
		return gp_Pnt2d(u0 + s * (u1 - u0), v0 + t * (v1 - v0));
	}
};

/* Distinct knots and multiplicities of k[1..n] (1-based, as libtrim). */
void
knot_vector(const REAL *k, int n, std::vector<double> &val,
            std::vector<int> &mult)
{
	for (int i = 1; i <= n; i++) {
		if (!val.empty() && k[i] == val.back()) {
			mult.back()++;
		} else {
			val.push_back(k[i]);
			mult.push_back(1);
		}
	}
}

void
to_occt(const std::vector<double> &val, const std::vector<int> &mult,
        TColStd_Array1OfReal &kv, TColStd_Array1OfInteger &km)
{
	kv.Resize(1, (int)val.size(), false);
	km.Resize(1, (int)val.size(), false);
	for (size_t i = 0; i < val.size(); i++) {
		kv.SetValue((int)i + 1, val[i]);
		km.SetValue((int)i + 1, mult[i]);
	}
}

Handle(Geom_BSplineSurface)
make_surface(const nurbs_surface *s, range &r)
{
	TColgp_Array2OfPnt poles(1, s->ncpu, 1, s->ncpv);
	TColStd_Array2OfReal w(1, s->ncpu, 1, s->ncpv);
	for (int i = 1; i <= s->ncpu; i++)
		for (int j = 1; j <= s->ncpv; j++) {
			const point_r4 &p = s->cp[(i - 1) * s->ncpv + j];
			poles.SetValue(i, j, gp_Pnt(p.x, p.y, p.z));
			w.SetValue(i, j, p.w);
		}
	std::vector<double> uk, vk;
	std::vector<int> um, vm;
	knot_vector(s->ku, s->nku, uk, um);
	knot_vector(s->kv, s->nkv, vk, vm);
	TColStd_Array1OfReal ukv(1, 1), vkv(1, 1);
	TColStd_Array1OfInteger umv(1, 1), vmv(1, 1);
	to_occt(uk, um, ukv, umv);
	to_occt(vk, vm, vkv, vmv);
	r.u0 = s->ku[s->degu + 1], r.u1 = s->ku[s->ncpu + 1];
	r.v0 = s->kv[s->degv + 1], r.v1 = s->kv[s->ncpv + 1];
	return new Geom_BSplineSurface(poles, w, ukv, vkv, umv, vmv, s->degu,
	                               s->degv);
}

/* Twice the signed area of a loop in the domain (NURBS trims sampled). */
double
loop_area2(const Trimming_curve_t *c)
{
	std::vector<point_r2> p;
	if (c->nurbs) {
		for (int i = 0; i < 512; i++) {
			point_r2 q;
			Trim_curve_eval(c->nurbs, i / 512.0, &q, NULL);
			p.push_back(q);
		}
	} else {
		for (int i = 1; i <= c->num_vertices; i++)
			p.push_back(c->vertices[i]);
	}
	double a = 0.0;
	for (size_t i = 0; i < p.size(); i++) {
		const point_r2 &u = p[i], &v = p[(i + 1) % p.size()];
		a += u.x * v.y - v.x * u.y;
	}
	return a;
}

/* The wire of a polyline given by its points (closed). */
TopoDS_Wire
polyline_wire(const std::vector<gp_Pnt2d> &pt,
              const Handle(Geom_Surface) &surf)
{
	BRepBuilderAPI_MakeWire mw;
	size_t n = pt.size();
	for (size_t i = 0; i < n; i++) {
		const gp_Pnt2d &a = pt[i], &b = pt[(i + 1) % n];
		if (a.Distance(b) <= 1e-12)
			continue; /* a repeated point */
		Handle(Geom2d_TrimmedCurve) seg = GCE2d_MakeSegment(a, b);
		mw.Add(BRepBuilderAPI_MakeEdge(seg, surf).Edge());
	}
	return mw.Wire();
}

TopoDS_Wire
nurbs_wire(const nurbs_curve *c, const range &r,
           const Handle(Geom_Surface) &surf)
{
	TColgp_Array1OfPnt2d poles(1, c->ncp);
	TColStd_Array1OfReal w(1, c->ncp);
	for (int i = 1; i <= c->ncp; i++) {
		poles.SetValue(i, r.uv(c->cp[i].x, c->cp[i].y));
		w.SetValue(i, c->cp[i].z);
	}
	std::vector<double> kv;
	std::vector<int> km;
	knot_vector(c->knot, c->nk, kv, km);
	TColStd_Array1OfReal k(1, 1);
	TColStd_Array1OfInteger m(1, 1);
	to_occt(kv, km, k, m);
	Handle(Geom2d_BSplineCurve) pc =
	        new Geom2d_BSplineCurve(poles, w, k, m, c->deg);
	BRepBuilderAPI_MakeWire mw(BRepBuilderAPI_MakeEdge(pc, surf).Edge());
	return mw.Wire();
}

/* The wire of one loop, oriented counter-clockwise (ccw) or not. */
TopoDS_Wire
loop_wire(const Trimming_curve_t *c, bool ccw, const range &r,
          const Handle(Geom_Surface) &surf)
{
	TopoDS_Wire w;
	if (c->nurbs) {
		w = nurbs_wire(c->nurbs, r, surf);
	} else {
		std::vector<gp_Pnt2d> pt;
		for (int i = 1; i <= c->num_vertices; i++)
			pt.push_back(r.uv(c->vertices[i].x, c->vertices[i].y));
		w = polyline_wire(pt, surf);
	}
	if ((loop_area2(c) > 0.0) != ccw)
		w = TopoDS::Wire(w.Reversed());
	return w;
}

struct builder {
	Handle(Geom_BSplineSurface) surf;
	range r;
	BRep_Builder bb;
	TopoDS_Compound all;
	int nfaces;
	bool valid;
};

void add_active_level(builder &b, const Trimming_tree_t *t);

/* A face: outer wire, the holes of level holes (a holes level), and
 * then the islands inside those holes as faces of their own. */
void
add_face(builder &b, const TopoDS_Wire &outer, const Trimming_tree_t *holes)
{
	BRepBuilderAPI_MakeFace mf(b.surf, outer, true);
	for (int i = 1; i <= holes->ncurves; i++)
		mf.Add(loop_wire(&holes->curves[i], false, b.r, b.surf));
	TopoDS_Face f = mf.Face();
	BRepLib::BuildCurves3d(f);
	if (!BRepCheck_Analyzer(f).IsValid())
		b.valid = false;
	b.bb.Add(b.all, f);
	b.nfaces++;
	for (int i = 1; i <= holes->ncurves; i++)
		add_active_level(b, &holes->curves[i].sub);
}

void
add_active_level(builder &b, const Trimming_tree_t *t)
{
	for (int i = 1; i <= t->ncurves; i++)
		add_face(b, loop_wire(&t->curves[i], true, b.r, b.surf),
		         &t->curves[i].sub);
}

bool
build_shape(const Trimmed_nurbs_t *tn, builder &b)
{
	b.surf = make_surface(tn->nurbs, b.r);
	b.bb.MakeCompound(b.all);
	b.nfaces = 0;
	b.valid = true;
	if (tn->tree.holes || tn->tree.ncurves == 0) {
		std::vector<gp_Pnt2d> sq = { b.r.uv(0, 0), b.r.uv(1, 0),
			                     b.r.uv(1, 1), b.r.uv(0, 1) };
		add_face(b, polyline_wire(sq, b.surf), &tn->tree);
	} else {
		add_active_level(b, &tn->tree);
	}
	return b.valid;
}

/* ------------------------------------------------------------------
 * Meshing and measuring.
 * ---------------------------------------------------------------- */

/* One BRepMesh run at deflection defl on the cleaned faces. */
double
mesh_once(builder &b, double defl)
{
	BRepTools::Clean(b.all);
	double t0 = bench_now_ms();
	BRepMesh_IncrementalMesh mesh(b.all, defl, false, 0.5, false);
	return bench_now_ms() - t0;
}

/* All faces' triangulations as one bench_mesh (UV mapped back to the
 * unit square); the largest distance between an OCCT node and S(its UV)
 * goes to *node_err, a check of the face building. */
int
collect(builder &b, const nurbs_surface *s, bench_mesh *m, double *node_err)
{
	bench_mesh_clear(m);
	int nt = 0;
	for (TopExp_Explorer ex(b.all, TopAbs_FACE); ex.More(); ex.Next()) {
		TopLoc_Location loc;
		const TopoDS_Face &f = TopoDS::Face(ex.Current());
		Handle(Poly_Triangulation) tri =
		        BRep_Tool::Triangulation(f, loc);
		if (tri.IsNull() || !tri->HasUVNodes())
			continue;
		int base = m->nv;
		for (int i = 1; i <= tri->NbNodes(); i++) {
			gp_Pnt2d uv = tri->UVNode(i);
			double su = (uv.X() - b.r.u0) / (b.r.u1 - b.r.u0);
			double sv = (uv.Y() - b.r.v0) / (b.r.v1 - b.r.v0);
			bench_mesh_add_vertex(m, su, sv);
			gp_Pnt p = tri->Node(i).Transformed(
			        loc.Transformation());
			point_r3 q;
			Trim_nurbs_eval(s, su, sv, &q, NULL, NULL);
			double d = p.Distance(gp_Pnt(q.x, q.y, q.z));
			*node_err = d > *node_err ? d : *node_err;
		}
		for (int i = 1; i <= tri->NbTriangles(); i++) {
			int n1, n2, n3;
			tri->Triangle(i).Get(n1, n2, n3);
			bench_mesh_add_tri(m, base + n1 - 1, base + n2 - 1,
			                   base + n3 - 1);
		}
		nt += tri->NbTriangles();
	}
	return nt;
}

struct occt_ctx {
	builder *b;
	const nurbs_surface *s;
	double node_err;
};

double
occt_run(void *ctx, REAL defl, bench_mesh *m, int *ntri)
{
	occt_ctx *c = static_cast<occt_ctx *>(ctx);
	/* No exception may cross the C ladder: a failure ends it. */
	try {
		double ms = mesh_once(*c->b, defl);
		if (m)
			*ntri = collect(*c->b, c->s, m, &c->node_err);
		return ms;
	} catch (const Standard_Failure &e) {
		std::fprintf(stderr, "bench-occt: BRepMesh failed at "
		             "deflection %g: %s\n", defl, e.GetMessageString());
		return -1.0;
	}
}

void
bench_file(const char *name, REAL rel, bench_match how, bench_mesh *m,
           bench_tally *tally)
{
	Trimmed_nurbs_t *tn = NULL;
	if (bench_read(name, &tn)) {
		tally->cases++; /* a case with no run */
		return;
	}
	builder b;
	bool ok;
	try {
		ok = build_shape(tn, b);
	} catch (const Standard_Failure &e) {
		std::printf("%-16s OCCT cannot build the faces: %s\n", name,
		            e.GetMessageString());
		Trim_free_trimmed_nurbs(tn);
		tally->cases++;
		return;
	}
	REAL diag = bench_diagonal(tn->nurbs), target = rel * diag;
	bench_run lib, occt;
	occt_ctx c = { &b, tn->nurbs, 0.0 };
	bench_trim_match(tn, target, how, m, &lib);
	/* OCCT's ladder: deflection 16 target, then halved, while under 2M
	 * triangles and 30 s a run. */
	bench_ladder(occt_run, &c, tn, 16.0 * target, 14, target, how,
	             2000000, 30000.0, BENCH_RUNS, m, &occt);
	bench_trim_pair(tn, &lib, occt_run, &c, &occt);
	bench_print_row(name, rel, diag, "libtrim", "crt", &lib, NULL);
	bench_print_row(NULL, rel, diag, "occt", "defl", &occt, &lib);
	bench_tally_add(tally, name, rel, &lib, &occt);
	if (!ok)
		std::printf("  (%s: BRepCheck_Analyzer finds the faces "
		            "invalid)\n", name);
	/* Edge nodes come from the 3D curves BuildCurves3d approximated
	 * (tolerance 1e-5); more than that means a wrong face. */
	if (c.node_err > 2e-5)
		std::printf("  (%s: OCCT nodes are up to %.2e from S(their "
		            "UV))\n", name, c.node_err);
	std::fflush(stdout);
	Trim_free_trimmed_nurbs(tn);
}

} // namespace

int
main()
{
	static const char *files[] = { "baseline.tree", "wave-holes.tree",
		                        "islands.tree", "nurbs-trim.tree" };
	static const REAL rels[] = { 1e-2, 1e-3, 1e-4 };
	bench_mesh m;
	/* the goal: 50x faster than BRepMesh */
	bench_tally tally{};
	tally.goal = 0.02;
	bench_mesh_init(&m);
	for (bench_match h : { BENCH_MATCH_UV, BENCH_MATCH_GEOM }) {
		bench_print_header("OpenCASCADE BRepMesh_IncrementalMesh "
		                   "(angular deflection 0.5, one thread)", h);
		for (const char *f : files)
			for (REAL rel : rels)
				bench_file(f, rel, h, &m, &tally);
		bench_tally_print(&tally, "OCCT");
	}
	bench_print_legend("OCCT", "deflection = target x 16, 8, 4, ...");
	std::printf("the issue's goal is libtrim 50x faster than BRepMesh: "
	            "ratio <= 0.02\n");
	bench_mesh_free(&m);
	return 0;
}
