/* Elastic precursor (issue 4, test 1): a weak piston (Up = 150 m/s, below
 * the overdriven limit) into pore-free HNS with strength `hydro` makes two
 * waves: an elastic precursor at the longitudinal speed sqrt((K + 4G/3) /
 * rho0) carrying the Hugoniot elastic limit, and a slower plastic wave
 * behind it. Measured: the precursor speed (a line fitted to its front)
 * within 2% of that and within 0.5% of the HEL's own elastic shock speed
 * (its Rayleigh line), and the longitudinal stress p - S_yy on the precursor plateau
 * within 3% of the uniaxial-strain HEL for Y_A and G0 (EOS pressure at the
 * yield strain Y_A / (2 G0), plus 2/3 Y_A). With strength `none` the same
 * piston makes one wave (the control). */
#include <stdlib.h>
#include <string.h>

#include "solver_scene.h"

/* Highest cell (mean over the columns) whose lab velocity exceeds v. */
static double front(const hs_solver *s, const double *vy, double v)
{
    const hs_mesh *m = &s->f.mesh;
    for (size_t j = m->ny; j-- > 0;) {
        double mean = 0.0;
        for (size_t i = 0; i < m->nx; ++i)
            mean += vy[hs_cell(m, i, j)];
        if (mean / (double)m->nx > v)
            return ((double)j + 0.5) * m->dx;
    }
    return NAN;
}

static void run(const char *strength, double up)
{
    const int ny = 500;
    const double H = 10e-6, dx = H / ny;
    char cell[64], upk[64], width[64], model[64];
    snprintf(cell, sizeof cell, "mesh.cell=%.17g", dx);
    snprintf(upk, sizeof upk, "impact.up=%.17g", up);
    snprintf(width, sizeof width, "slab.width=%.17g", 4 * dx);
    snprintf(model, sizeof model, "run.strength=%s", strength);
    const char *ov[] = {"slab.height=10 um", width, cell, upk, model, NULL};
    hs_config cfg;
    if (scene_config(&cfg, ov))
        return;
    hs_mesh m;
    hs_error err;
    CHECK_OK(hs_mesh_make(&m, 4 * dx, H, dx, &err), err);
    hs_solver s;
    CHECK_OK(hs_solver_init(&s, &cfg, &m, NULL, &err), err);

    const double G = s.str.G0, Y = s.str.Y_A, rho0 = s.eos.rho0;
    const double K = rho0 * hs_eos_sound_speed2(&s.eos, rho0, 0.0);
    const double c_l = sqrt((K + 4.0 / 3.0 * G) / rho0);
    /* uniaxial-strain HEL: yield at strain Y / (2G); the energy of the
     * Rayleigh line, iterated once */
    const double rho_hel = rho0 / (1.0 - Y / (2.0 * G));
    double p_l = hs_eos_pressure(&s.eos, rho_hel, 0.0) + 2.0 / 3.0 * Y;
    p_l = hs_eos_pressure(&s.eos, rho_hel, 0.5 * p_l * (1.0 / rho0 - 1.0 / rho_hel)) + 2.0 / 3.0 * Y;
    /* the precursor is a weak elastic shock: its Rayleigh line to the HEL
     * gives U = sqrt(P_L / (rho0 eps)) (c_L + 1.8% here) and u = U eps */
    const double eps_y = 1.0 - rho0 / rho_hel, U_hel = sqrt(p_l / (rho0 * eps_y));
    const double u_hel = U_hel * eps_y;

    double *vy = malloc(hs_mesh_cells(&m) * sizeof *vy);
    double st = 0, sy = 0, stt = 0, sty = 0;
    long nt = 0;
    double y_el = NAN, y_pl = NAN;
    for (;;) {
        if (hs_hydro_step(&s, 1.0, &err) != HS_OK) {
            CHECK_OK(HS_ERUN, err);
            break;
        }
        hs_solver_output(&s, HS_OUT_VELOCITY_Y, vy);
        y_el = front(&s, vy, 0.5 * u_hel);
        y_pl = front(&s, vy, 0.5 * (u_hel + up));
        if (!(y_el < 0.8 * H))
            break;
        if (y_el > 0.2 * H) {
            st += s.t, sy += y_el, stt += s.t * s.t, sty += s.t * y_el;
            ++nt;
        }
    }
    /* the front moves on the mesh, which the material crosses at -up */
    const double speed = (nt * sty - st * sy) / (nt * stt - st * st) + up;
    /* the precursor plateau: mean over the middle half between the fronts;
     * p is not kept between steps (its storage holds the remap's scratch:
     * fields.c), so it is made from the state first */
    hs_thermo(&s, s.f.rho, s.f.vf, s.f.e);
    double sum_pl = 0.0, sum_v = 0.0;
    long n = 0;
    for (size_t j = 0; j < m.ny; ++j) {
        const double y = ((double)j + 0.5) * dx;
        if (y < y_pl + 0.25 * (y_el - y_pl) || y > y_el - 0.25 * (y_el - y_pl))
            continue;
        for (size_t i = 0; i < m.nx; ++i) {
            const size_t k = hs_c(&s.f, (long)i, (long)j);
            sum_pl += s.f.p[k] - s.f.syy[k];
            sum_v += vy[hs_cell(&m, i, j)];
            ++n;
        }
    }
    const double plateau = n ? sum_pl / n : NAN, v_plateau = n ? sum_v / n : NAN;
    printf("%s, Up = %.0f m/s, %d cells: precursor %.1f m/s (c_L %.1f, HEL shock %.1f), fronts at %.2f and "
           "%.2f um, plateau p - Syy %.4g Pa (HEL %.4g), lab v %.2f m/s (u_HEL %.2f)\n",
           strength, up, ny, speed, c_l, U_hel, 1e6 * y_el, 1e6 * y_pl, plateau, p_l, v_plateau, u_hel);
    if (strcmp(strength, "hydro") == 0) {
        CHECK(fabs(speed / c_l - 1.0) < 0.02, "precursor speed %.1f vs c_L %.1f", speed, c_l);
        CHECK(fabs(speed / U_hel - 1.0) < 0.005, "precursor speed %.1f vs the HEL's %.1f", speed,
              U_hel);
        CHECK(y_el - y_pl > 0.06 * y_el, "two waves: elastic front %.3g, plastic front %.3g", y_el,
              y_pl);
        CHECK(fabs(plateau / p_l - 1.0) < 0.03, "HEL %.4g vs %.4g", plateau, p_l);
        CHECK(fabs(v_plateau / u_hel - 1.0) < 0.05, "precursor particle velocity %.2f vs %.2f",
              v_plateau, u_hel);
    } else {
        CHECK(y_el - y_pl < 0.05 * y_el, "one wave without strength: fronts %.3g and %.3g", y_el,
              y_pl);
    }
    free(vy);
    hs_solver_free(&s);
}

int main(void)
{
    run("hydro", 150.0);
    run("none", 150.0);
    return check_report("precursor");
}
