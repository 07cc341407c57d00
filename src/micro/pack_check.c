/* The independent non-overlap proof of a packing (DESIGN §6): containment
 * is checked directly; pair gaps come from CGAL's Apollonius graph, whose
 * edges include every disk's nearest neighbour, so checking the edges checks
 * all pairs. A violation is an error, never a warning. */
#include <math.h>
#include <stdint.h>

#include "hotspot/microstructure.h"

hs_status hs_pack_check(const hs_pore *pores, size_t n, double width, double height, int periodic_x,
                        double min_gap, double *nearest_gap, hs_apollonius_stats *graph,
                        hs_error *err)
{
    const double eps = 1e-12 * fmax(width, height);
    for (size_t k = 0; k < n; ++k) {
        const hs_pore *p = &pores[k];
        if (!(p->r > 0.0))
            return hs_fail(err, HS_ERUN, "check: pore %zu has radius %g m", k, p->r);
        if (p->y - p->r < -eps || p->y + p->r > height + eps)
            return hs_fail(err, HS_ERUN,
                           "check: pore %zu at y = %g m, r = %g m crosses the slab's ends "
                           "(0, %g m)",
                           k, p->y, p->r, height);
        if (!periodic_x && (p->x - p->r < -eps || p->x + p->r > width + eps))
            return hs_fail(err, HS_ERUN,
                           "check: pore %zu at x = %g m, r = %g m crosses a side wall", k, p->x,
                           p->r);
        if (periodic_x && (p->x < 0.0 || p->x >= width))
            return hs_fail(err, HS_ERUN, "check: pore %zu centre x = %g m outside [0, %g) m", k,
                           p->x, width);
    }
    size_t *nearest = NULL;
    hs_status st =
        hs_apollonius_gaps(&pores[0].x, n, width, periodic_x, nearest_gap, nearest, graph, err);
    if (st != HS_OK)
        return hs_wrap(err, "check");
    if (graph->n_hidden > 0)
        return hs_fail(err, HS_ERUN, "check: %zu pores lie inside other pores", graph->n_hidden);
    if (n > 1 && graph->min_gap < min_gap - eps)
        return hs_fail(err, HS_ERUN,
                       "check: pores %zu and %zu are %.6g m apart, under min_gap = %g m",
                       graph->min_pair[0], graph->min_pair[1], graph->min_gap, min_gap);
    return HS_OK;
}
