/* A study's progress on a terminal: runs done of the total and an ETA
 * from the mean time per run so far, on stderr, as the slab shows its
 * steps. */
#include <stdio.h>
#include <unistd.h>

#include "cli.h"
#include "hotspot/clock.h"

hs_cli_progress hs_cli_progress_start(const char *label, size_t total)
{
    return (hs_cli_progress){isatty(STDERR_FILENO) != 0, label, total, hs_now()};
}

void hs_cli_progress_step(const hs_cli_progress *p, size_t done)
{
    if (!p->on || p->total == 0)
        return;
    const double wall = hs_now() - p->t0;
    const double eta = done > 0 ? wall * (double)(p->total - done) / (double)done : 0.0;
    fprintf(stderr, "\rhotspot %s: run %zu of %zu, %.0f s, ETA %.0f s\033[K", p->label, done,
            p->total, wall, eta);
    fflush(stderr);
}

void hs_cli_progress_clear(const hs_cli_progress *p)
{
    if (p->on)
        fprintf(stderr, "\r\033[K");
}

void hs_cli_progress_end(const hs_cli_progress *p)
{
    hs_cli_progress_clear(p);
}
