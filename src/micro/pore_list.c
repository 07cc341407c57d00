/* A user's pore list ([pores] list): CSV x,y,d with a length unit in each
 * header (x_um,y_um,d_um); replaces sampling and packing, still checked. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/microstructure.h"
#include "hotspot/textfile.h"

static double column_unit(const char *name, char axis)
{
    while (isspace((unsigned char)*name))
        ++name;
    if (name[0] != axis || name[1] != '_')
        return 0.0;
    char unit[32];
    snprintf(unit, sizeof unit, "%s", name + 2);
    unit[strcspn(unit, " \r\n")] = '\0';
    return hs_unit_factor(unit, HS_DIM_LENGTH);
}

hs_status hs_read_pore_list(const char *path, hs_pore **pores, size_t *n, hs_error *err)
{
    *pores = NULL;
    *n = 0;
    hs_lines in;
    hs_status st = hs_lines_open(&in, path, err);
    if (st != HS_OK)
        return st;
    double unit[3] = {0, 0, 0};
    int got_line = hs_lines_next(&in, err);
    if (got_line < 0) {
        hs_lines_close(&in);
        return HS_EINPUT;
    }
    if (got_line > 0) {
        char *save = NULL, *tok = strtok_r(in.text, ",", &save);
        const char axes[3] = {'x', 'y', 'd'};
        for (int c = 0; c < 3 && tok; ++c, tok = strtok_r(NULL, ",", &save))
            unit[c] = column_unit(tok, axes[c]);
    }
    if (!(unit[0] > 0 && unit[1] > 0 && unit[2] > 0)) {
        hs_lines_close(&in);
        return hs_fail(err, HS_EINPUT,
                       "%s:1: header must be x_<unit>,y_<unit>,d_<unit> (e.g. x_um,y_um,d_um)",
                       path);
    }
    size_t cap = 256, count = 0;
    hs_pore *p = malloc(cap * sizeof *p);
    if (!p) {
        hs_lines_close(&in);
        return hs_fail(err, HS_ERUN, "out of memory");
    }
    while ((got_line = hs_lines_next(&in, err)) > 0) {
        char *s = in.text;
        while (isspace((unsigned char)*s))
            ++s;
        if (*s == '\0' || *s == '#')
            continue;
        double v[3];
        int got = 0;
        char *q = s;
        for (; got < 3; ++got) {
            char *end;
            v[got] = strtod(q, &end);
            if (end == q || !isfinite(v[got] * unit[got]))
                break;
            q = end;
            while (isspace((unsigned char)*q))
                ++q;
            if (got < 2) {
                if (*q != ',')
                    break;
                ++q;
            }
        }
        if (got < 3 || !(v[2] > 0.0) || *q != '\0') {
            st = hs_fail(err, HS_EINPUT, "%s:%d: expected x,y,d (finite, d > 0) and nothing after",
                         path, in.line);
            break;
        }
        if (count == cap) {
            cap *= 2;
            hs_pore *grown = realloc(p, cap * sizeof *p);
            if (!grown) {
                st = hs_fail(err, HS_ERUN, "%s: out of memory at %zu pores", path, count);
                break;
            }
            p = grown;
        }
        p[count++] = (hs_pore){v[0] * unit[0], v[1] * unit[1], 0.5 * v[2] * unit[2]};
    }
    if (got_line < 0)
        st = HS_EINPUT;
    hs_lines_close(&in);
    if (st == HS_OK && count == 0)
        st = hs_fail(err, HS_EINPUT, "%s: no pores listed", path);
    if (st != HS_OK) {
        free(p);
        return st;
    }
    *pores = p;
    *n = count;
    return HS_OK;
}
