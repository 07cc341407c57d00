/* hotspot study collapse | convergence | stability | subgrid: the studies
 * (study_collapse.c, study_convergence.c, study_stability.c, study_subgrid.c). */
#include <stdio.h>
#include <string.h>

#include "cli.h"

int hs_cmd_study(int argc, char **argv)
{
    if (argc >= 2 && strcmp(argv[1], "stability") == 0)
        return hs_study_stability_cmd(argc - 1, argv + 1);
    if (argc >= 2 && strcmp(argv[1], "collapse") == 0)
        return hs_study_collapse_cmd(argc - 1, argv + 1);
    if (argc >= 2 && strcmp(argv[1], "subgrid") == 0)
        return hs_study_subgrid_cmd(argc - 1, argv + 1);
    if (argc >= 2 && strcmp(argv[1], "map") == 0)
        return hs_study_map_cmd(argc - 1, argv + 1);
    if (argc >= 2 && strcmp(argv[1], "convergence") == 0)
        return hs_study_convergence_cmd(argc - 1, argv + 1);
    if (argc >= 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
        printf("usage: hotspot study collapse | convergence | stability | subgrid | map [CONFIG.ini] [-o DIR] ...\n"
               "  collapse     one pore at several piston velocities and strength models\n"
               "  convergence  a ladder of cell sizes x method variants: error against cost\n"
               "  stability    CFL x velocity x model (and cell, pore size): where it fails\n"
               "  subgrid      resolved single pores: the table of sub-grid hot spots\n"
               "  map          SGL's collapse rate over pore size x shock pressure (Fig. 4)\n"
               "  (hotspot study NAME --help for each)\n");
        return 0;
    }
    fprintf(stderr, "hotspot study: expected collapse, convergence, stability, subgrid or map\n");
    return 2;
}
