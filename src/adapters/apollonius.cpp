/* Nearest-surface gaps of disks from CGAL's Apollonius graph (the dual of the
 * additively weighted Voronoi diagram, weight = radius), behind the C
 * interface of hotspot/adapters/apollonius.h.
 *
 * Why the graph is enough: if disk j is disk i's nearest by surface gap g, the
 * circle of radius g/2 centred on the midpoint of the shortest segment between
 * their surfaces touches both and meets no other disk, so its centre lies on
 * the Voronoi edge of i and j and they are neighbours in the graph. Checking
 * every edge once gives every disk's nearest gap in O(n log n); the predicates
 * are exact, so no neighbour is missed, and only the final hypot rounds. The
 * same holds for overlapping disks as long as neither contains the other.
 *
 * Conventions beyond the header: n_hidden counts original disks that have no
 * vertex (a hidden image is not counted again); a hidden disk's gap is taken to
 * its nearest visible disk, and that gap also enters min_gap, so any hidden
 * disk makes min_gap <= 0; pairs of a disk with its own image are dropped;
 * bad input (NaN, r < 0, periodic width <= 0) returns HS_EINPUT.
 *
 * References: M. I. Karavelas and M. Yvinec, "Dynamic additively weighted
 * Voronoi diagrams in 2D", ESA 2002, LNCS 2461, pp. 586-598; CGAL manual,
 * "2D Apollonius Graphs (Delaunay Graphs of Disks)". */

#include "hotspot/adapters/apollonius.h"

#include <CGAL/Apollonius_graph_2.h>
#include <CGAL/Apollonius_graph_filtered_traits_2.h>
#include <CGAL/Apollonius_graph_vertex_base_2.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_2.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/version_macros.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <numeric>
#include <vector>

namespace
{

/* Apollonius_graph_traits_2 evaluates its predicates in the kernel's own
 * number type, so over a double kernel (even Epick, whose filters cover only
 * the kernel's predicates) they would be inexact and could miss or invent
 * edges. The filtered traits evaluate them in interval arithmetic and fall
 * back to exact rationals when the interval cannot decide. Gmpq rather than
 * the default MP_Float: it holds every double exactly too, is over twice as
 * fast on degenerate input (a lattice), and is clean under UBSan. */
typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Simple_cartesian<CGAL::Gmpq> EK;
typedef CGAL::Apollonius_graph_filtered_traits_2<K, CGAL::Integral_domain_without_division_tag, EK>
    Gt;
typedef Gt::Point_2 Point_2;
typedef Gt::Site_2 Site_2;

/* A vertex that remembers which disk copy it holds. Hidden sites are not
 * stored: they are found afterwards as the disks that have no vertex. */
template <class Gt_, class Vb = CGAL::Triangulation_ds_vertex_base_2<>>
class Indexed_vertex : public CGAL::Apollonius_graph_vertex_base_2<Gt_, false, Vb>
{
    typedef CGAL::Apollonius_graph_vertex_base_2<Gt_, false, Vb> Base;

  public:
    typedef typename Base::Site_2 Site_2;
    typedef typename Base::Face_handle Face_handle;

    template <typename Tds2> struct Rebind_TDS {
        typedef typename Vb::template Rebind_TDS<Tds2>::Other Vb2;
        typedef Indexed_vertex<Gt_, Vb2> Other;
    };

    /* The base's default site copies an uninitialised Point_2(); start from a
     * defined one so that sanitizer builds stay free of -Wmaybe-uninitialized. */
    Indexed_vertex() : Base(Site_2(typename Gt_::Point_2(0.0, 0.0), 0.0)) {}
    explicit Indexed_vertex(const Site_2 &p) : Base(p) {}
    Indexed_vertex(const Site_2 &p, Face_handle f) : Base(p, f) {}

    std::size_t copy = 0;
};

/* No Apollonius_graph_hierarchy_2: point location starts from a hint that
 * Hilbert order keeps next to the new site, which is about a quarter faster. */
typedef CGAL::Triangulation_data_structure_2<Indexed_vertex<Gt>,
                                             CGAL::Triangulation_face_base_2<Gt>>
    Agds;
typedef CGAL::Apollonius_graph_2<Gt, Agds> Graph;

/* One disk as inserted: an original (shift 0) or a periodic image of one,
 * shifted by shift * width in x. */
struct Copy {
    double x, y, r;
    std::size_t orig;
    int shift;
};

/* Hilbert-sort copy indices by their centres, so that consecutive insertions
 * are close and each walk from the previous vertex is short. */
struct Index_sort_traits {
    const std::vector<Copy> *c;
    typedef std::size_t Point_2;
    struct Less_x_2 {
        const std::vector<Copy> *c;
        bool operator()(std::size_t a, std::size_t b) const { return (*c)[a].x < (*c)[b].x; }
    };
    struct Less_y_2 {
        const std::vector<Copy> *c;
        bool operator()(std::size_t a, std::size_t b) const { return (*c)[a].y < (*c)[b].y; }
    };
    Less_x_2 less_x_2_object() const { return Less_x_2{c}; }
    Less_y_2 less_y_2_object() const { return Less_y_2{c}; }
};

struct Pair {
    std::size_t a, b; /* a < b, original indices */
    double gap;
};

struct Result {
    std::vector<double> gap;
    std::vector<std::size_t> nearest;
    std::vector<Pair> pairs; /* one entry per graph edge, duplicates included */
    double hidden_min = HUGE_VAL;
    std::size_t hidden_pair[2] = {SIZE_MAX, SIZE_MAX};
    std::size_t n_hidden = 0;
};

/* Keep the smaller gap; on a tie the lower index, as a brute-force scan would. */
void offer(Result &res, std::size_t i, std::size_t j, double g)
{
    if (g < res.gap[i] || (g == res.gap[i] && j < res.nearest[i])) {
        res.gap[i] = g;
        res.nearest[i] = j;
    }
}

bool pair_less(double g, std::size_t a, std::size_t b, double g0, std::size_t a0, std::size_t b0)
{
    if (g != g0)
        return g < g0;
    return a != a0 ? a < a0 : b < b0;
}

class Gaps
{
  public:
    Gaps(const std::vector<double> &x, const double *xyr, std::size_t n, double width)
        : x_(x), xyr_(xyr), n_(n), width_(width)
    {
    }

    /* The surface gap between two copies, from the original coordinates and
     * the integer shift, so that a periodic gap is as accurate as a direct one
     * (x_i - x_j is formed before the period is added). */
    double gap(const Copy &a, const Copy &b) const
    {
        double dx = x_[a.orig] - x_[b.orig];
        int ds = a.shift - b.shift;
        if (ds != 0)
            dx += ds * width_;
        double dy = xyr_[3 * a.orig + 1] - xyr_[3 * b.orig + 1];
        return std::hypot(dx, dy) - (a.r + b.r);
    }

    Result pass(const std::vector<Copy> &copies) const
    {
        Result res;
        res.gap.assign(n_, HUGE_VAL);
        res.nearest.assign(n_, SIZE_MAX);

        std::vector<std::size_t> order(copies.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        CGAL::hilbert_sort(order.begin(), order.end(), Index_sort_traits{&copies},
                           CGAL::Hilbert_sort_median_policy());

        Graph ag;
        Graph::Vertex_handle hint;
        for (std::size_t k : order) {
            const Copy &c = copies[k];
            Graph::Vertex_handle v = ag.insert(Site_2(Point_2(c.x, c.y), c.r), hint);
            /* Null means the disk is hidden and nothing changed, so the hint
             * is still alive. A non-null handle may be a recycled vertex that
             * held another site, so always relabel. */
            if (v != Graph::Vertex_handle()) {
                v->copy = k;
                hint = v;
            }
        }

        std::vector<Graph::Vertex_handle> vertex_of(copies.size());
        for (auto v = ag.finite_vertices_begin(); v != ag.finite_vertices_end(); ++v)
            vertex_of[v->copy] = v;

        res.pairs.reserve(3 * copies.size());
        for (auto e = ag.finite_edges_begin(); e != ag.finite_edges_end(); ++e) {
            std::size_t ka = e->first->vertex(CGAL::Triangulation_cw_ccw_2::cw(e->second))->copy;
            std::size_t kb = e->first->vertex(CGAL::Triangulation_cw_ccw_2::ccw(e->second))->copy;
            /* Edges between two images lie at the outer rim of the image band,
             * where missing copies can make them spurious: skip them. */
            if (ka >= n_ && kb >= n_)
                continue;
            const Copy &a = copies[ka], &b = copies[kb];
            if (a.orig == b.orig)
                continue;
            double g = gap(a, b);
            offer(res, a.orig, b.orig, g);
            offer(res, b.orig, a.orig, g);
            res.pairs.push_back(Pair{std::min(a.orig, b.orig), std::max(a.orig, b.orig), g});
        }

        /* A hidden disk has no edges. Its nearest visible disk by gap is the
         * additively weighted nearest neighbour of its centre (min over j of
         * |c - cj| - rj), usually the disk that contains it; the gap is <= 0,
         * so it also lowers the container's gap and the minimum. */
        Graph::Vertex_handle near;
        for (std::size_t i : order) {
            if (vertex_of[i] != Graph::Vertex_handle()) {
                near = vertex_of[i];
                continue;
            }
            if (i >= n_)
                continue;
            ++res.n_hidden;
            Graph::Vertex_handle v = ag.nearest_neighbor(Point_2(copies[i].x, copies[i].y), near);
            if (v == Graph::Vertex_handle())
                continue;
            const Copy &b = copies[v->copy];
            if (b.orig == i)
                continue;
            double g = gap(copies[i], b);
            offer(res, i, b.orig, g);
            offer(res, b.orig, i, g);
            std::size_t lo = std::min(i, b.orig), hi = std::max(i, b.orig);
            if (pair_less(g, lo, hi, res.hidden_min, res.hidden_pair[0], res.hidden_pair[1])) {
                res.hidden_min = g;
                res.hidden_pair[0] = lo;
                res.hidden_pair[1] = hi;
            }
        }
        return res;
    }

  private:
    const std::vector<double> &x_;
    const double *xyr_;
    std::size_t n_;
    double width_;
};

/* Originals, then images of those within band of an edge (all of them when
 * full): at x + width for x < band and at x - width for x > width - band. */
std::vector<Copy> make_copies(const std::vector<double> &x, const double *xyr, std::size_t n,
                              double width, double band, bool full)
{
    std::vector<Copy> c;
    c.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        c.push_back(Copy{x[i], xyr[3 * i + 1], xyr[3 * i + 2], i, 0});
    if (width <= 0.0)
        return c;
    for (std::size_t i = 0; i < n; ++i) {
        if (full || x[i] < band)
            c.push_back(Copy{x[i] + width, xyr[3 * i + 1], xyr[3 * i + 2], i, +1});
        if (full || x[i] > width - band)
            c.push_back(Copy{x[i] - width, xyr[3 * i + 1], xyr[3 * i + 2], i, -1});
    }
    return c;
}

/* Every copy that could beat disk i's gap has its centre within
 * r_i + gap_i + r_max of c_i; the pass saw every copy with x in
 * (-band, width + band), so if each reach stays inside, nothing was missed. */
bool reach_covered(const Result &res, const std::vector<double> &x, const double *xyr,
                   std::size_t n, double width, double band, double r_max)
{
    const double slack = 1e-9 * width;
    for (std::size_t i = 0; i < n; ++i) {
        if (!(res.gap[i] < HUGE_VAL))
            return false;
        double reach = xyr[3 * i + 2] + res.gap[i] + r_max + slack;
        if (x[i] - reach < -band || x[i] + reach > width + band)
            return false;
    }
    return true;
}

hs_status run(const double *xyr, std::size_t n, double width, int periodic_x, double *gap,
              std::size_t *nearest, hs_apollonius_stats *stats, hs_error *err)
{
    hs_apollonius_stats st;
    st.n_pores = n;
    st.n_images = 0;
    st.n_hidden = 0;
    st.n_pairs = 0;
    st.mean_degree = 0.0;
    st.min_gap = HUGE_VAL;
    st.min_pair[0] = st.min_pair[1] = SIZE_MAX;

    if (n > 0 && !xyr)
        return hs_fail(err, HS_EINPUT, "apollonius: %zu disks but no coordinates", n);
    if (periodic_x && !(std::isfinite(width) && width > 0.0))
        return hs_fail(err, HS_EINPUT, "apollonius: periodic width %g must be finite and > 0",
                       width);

    std::vector<double> x(n);
    double r_max = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        double xi = xyr[3 * i], yi = xyr[3 * i + 1], ri = xyr[3 * i + 2];
        if (!std::isfinite(xi) || !std::isfinite(yi) || !std::isfinite(ri) || ri < 0.0)
            return hs_fail(err, HS_EINPUT,
                           "apollonius: disk %zu (%g, %g, r %g) must be finite with r >= 0", i, xi,
                           yi, ri);
        if (periodic_x) {
            xi -= width * std::floor(xi / width);
            if (xi >= width)
                xi -= width;
            if (xi < 0.0)
                xi = 0.0;
        }
        x[i] = xi;
        r_max = std::max(r_max, ri);
    }

    Result res;
    if (n > 0) {
        Gaps gaps(x, xyr, n, periodic_x ? width : 0.0);
        if (!periodic_x) {
            res = gaps.pass(make_copies(x, xyr, n, 0.0, 0.0, false));
        } else {
            /* A band of a few radii is enough for a dense packing; a sparse one
             * widens it until every reach is covered. With full copies on both
             * sides every pair's minimum image is present, which is exact. */
            double band = 4.0 * r_max;
            if (!(band > 0.0))
                band = width / 16.0;
            for (;;) {
                bool full = band >= width;
                std::vector<Copy> copies = make_copies(x, xyr, n, width, band, full);
                res = gaps.pass(copies);
                st.n_images = copies.size() - n;
                if (full || reach_covered(res, x, xyr, n, width, band, r_max))
                    break;
                band *= 2.0;
            }
        }
    }

    /* Distinct pairs, each with its smallest gap over the edges that join
     * copies of the two disks. */
    std::vector<Pair> &p = res.pairs;
    std::sort(p.begin(), p.end(), [](const Pair &u, const Pair &v) {
        return u.a != v.a ? u.a < v.a : (u.b != v.b ? u.b < v.b : u.gap < v.gap);
    });
    std::size_t distinct = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        if (k > 0 && p[k].a == p[k - 1].a && p[k].b == p[k - 1].b)
            continue;
        ++distinct;
        if (pair_less(p[k].gap, p[k].a, p[k].b, st.min_gap, st.min_pair[0], st.min_pair[1])) {
            st.min_gap = p[k].gap;
            st.min_pair[0] = p[k].a;
            st.min_pair[1] = p[k].b;
        }
    }
    if (pair_less(res.hidden_min, res.hidden_pair[0], res.hidden_pair[1], st.min_gap,
                  st.min_pair[0], st.min_pair[1]) &&
        res.hidden_min < HUGE_VAL) {
        st.min_gap = res.hidden_min;
        st.min_pair[0] = res.hidden_pair[0];
        st.min_pair[1] = res.hidden_pair[1];
    }
    st.n_pairs = distinct;
    st.n_hidden = res.n_hidden;
    st.mean_degree = n > 0 ? 2.0 * (double)distinct / (double)n : 0.0;

    if (gap)
        std::copy(res.gap.begin(), res.gap.end(), gap);
    if (nearest)
        std::copy(res.nearest.begin(), res.nearest.end(), nearest);
    if (stats)
        *stats = st;
    return HS_OK;
}

} /* namespace */

extern "C" hs_status hs_apollonius_gaps(const double *xyr, size_t n, double width, int periodic_x,
                                        double *gap, size_t *nearest, hs_apollonius_stats *stats,
                                        hs_error *err)
{
    try {
        return run(xyr, n, width, periodic_x, gap, nearest, stats, err);
    } catch (const std::exception &e) {
        return hs_fail(err, HS_ERUN, "apollonius: CGAL failed: %s", e.what());
    } catch (...) {
        return hs_fail(err, HS_ERUN, "apollonius: CGAL failed: %s", "unknown exception");
    }
}

extern "C" const char *hs_cgal_version(void)
{
    return CGAL_VERSION_STR;
}
