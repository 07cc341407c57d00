/* Test support: build a configuration from override lines and run the
 * solver on it to a time, without pores. */
#ifndef HOTSPOT_TESTS_SOLVER_SCENE_H
#define HOTSPOT_TESTS_SOLVER_SCENE_H

#include <math.h>
#include <stdio.h>

#include "check.h"
#include "hotspot/config.h"
#include "hotspot/solver.h"

/* Apply overrides (NULL-terminated) to the defaults, with no pores. */
static inline int scene_config(hs_config *cfg, const char *const *overrides)
{
    hs_error err = {HS_OK, ""};
    hs_status st = hs_config_init(cfg, &err);
    if (st == HS_OK)
        st = hs_config_override(cfg, "pores.distribution=none", &err);
    for (size_t k = 0; st == HS_OK && overrides[k]; ++k)
        st = hs_config_override(cfg, overrides[k], &err);
    if (st == HS_OK)
        st = hs_config_validate(cfg, &err);
    CHECK_OK(st, err);
    return st == HS_OK ? 0 : -1;
}

/* Run to t_end (or until a step fails); returns the status. */
static inline hs_status scene_run(hs_solver *s, double t_end, hs_error *err)
{
    while (s->t < t_end * (1.0 - 1e-12)) {
        hs_status st = hs_hydro_step(s, t_end - s->t, err);
        if (st != HS_OK)
            return st;
    }
    return HS_OK;
}

#endif
