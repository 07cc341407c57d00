/* The Slurm way onto a cluster (DESIGN §14): a job-array script, one
 * array task per member still to run, each task this program's
 * `ensemble PLAN -o DIR --member $SLURM_ARRAY_TASK_ID` (which records the
 * member exactly as an MPI ensemble would), and a last step that
 * aggregates what finished (`ensemble DIR --gather`, also by hand). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "hotspot/ensemble.h"
#include "hotspot/io/outputs.h"

/* The members still to run as Slurm's array list: "0-3,7,9-12". */
static char *array_list(const size_t *todo, size_t n)
{
    const size_t size = n * 14 + 2;
    char *s = malloc(size);
    if (!s)
        return NULL;
    size_t used = 0;
    s[0] = '\0';
    for (size_t k = 0; k < n;) {
        size_t j = k;
        while (j + 1 < n && todo[j + 1] == todo[j] + 1)
            ++j;
        used += (size_t)snprintf(s + used, size - used, "%s%zu", used ? "," : "", todo[k]);
        if (j > k)
            used += (size_t)snprintf(s + used, size - used, "-%zu", todo[j]);
        k = j + 1;
    }
    return s;
}

/* A shell word, single-quoted. */
static void shell_word(FILE *f, const char *s)
{
    fputc('\'', f);
    for (; *s; ++s)
        if (*s == '\'')
            fputs("'\\''", f);
        else
            fputc(*s, f);
    fputc('\'', f);
}

hs_status hs_ensemble_write_slurm(const hs_ensemble *e, const hs_plan *p, const char *plan_path,
                                  char *script, size_t size, hs_error *err)
{
    size_t *todo, n_todo;
    hs_status st = hs_ensemble_prepare(e, p, &todo, &n_todo, err);
    if (st != HS_OK)
        return st;
    snprintf(script, size, "%s/ensemble.sbatch", e->dir);
    if (n_todo == 0) {
        free(todo);
        return hs_fail(err, HS_EINPUT,
                       "%s: every member has finished: nothing to submit (hotspot "
                       "ensemble %s --gather aggregates them)",
                       e->dir, e->dir);
    }
    char *list = array_list(todo, n_todo);
    free(todo);
    char plan_abs[HS_PATH_MAX], dir_abs[HS_PATH_MAX];
    char *r1 = realpath(plan_path, NULL), *r2 = realpath(e->dir, NULL);
    snprintf(plan_abs, sizeof plan_abs, "%s", r1 ? r1 : plan_path);
    snprintf(dir_abs, sizeof dir_abs, "%s", r2 ? r2 : e->dir);
    free(r1);
    free(r2);
    char logs[HS_PATH_MAX + 16];
    snprintf(logs, sizeof logs, "%s/slurm", e->dir);
    if (!list)
        return hs_fail(err, HS_ERUN, "out of memory");
    if (mkdir(logs, 0777) != 0 && errno != EEXIST) {
        free(list);
        return hs_fail(err, HS_ERUN, "%s: cannot create folder: %s", logs, strerror(errno));
    }
    hs_outputs o;
    hs_outputs_init(&o);
    FILE *f = fopen(hs_outputs_add(&o, script), "w");
    if (!f) {
        free(list);
        hs_outputs_abort(&o);
        return hs_fail(err, HS_ERUN, "%s: cannot write", script);
    }
    fprintf(f,
            "#!/bin/bash\n"
            "# hotspot ensemble as a Slurm job array: one task per member still to run\n"
            "# (%zu of %zu when written). Submit with `sbatch %s`; when the tasks\n"
            "# have ended, `hotspot ensemble %s --gather` aggregates what finished\n"
            "# (a job with --dependency=afterany on this one; the task of the highest\n"
            "# index also gathers what has finished by then). A task reruns nothing\n"
            "# that finished: submit again after a failure and only the rest run.\n"
            "#SBATCH --job-name=hotspot-ensemble\n"
            "#SBATCH --array=%s\n"
            "#SBATCH --cpus-per-task=%ld\n"
            "#SBATCH --output=%s/slurm/%%A_%%a.out\n"
            "set -euo pipefail\n"
            ": \"${SLURM_ARRAY_TASK_ID:?set by Slurm: the member to run}\"\n"
            "export OMP_NUM_THREADS=\"${SLURM_CPUS_PER_TASK:-%ld}\"\n",
            n_todo, p->n_members, script, e->dir, list, p->threads > 0 ? p->threads : 1L, dir_abs,
            p->threads > 0 ? p->threads : 1L);
    fputs("exe=", f);
    shell_word(f, e->exe);
    fputs("\nplan=", f);
    shell_word(f, plan_abs);
    fputs("\ndir=", f);
    shell_word(f, dir_abs);
    fputs("\n\"$exe\" ensemble \"$plan\" -o \"$dir\" --member \"$SLURM_ARRAY_TASK_ID\"\n"
          "if [ \"${SLURM_ARRAY_TASK_ID}\" = \"${SLURM_ARRAY_TASK_MAX:-}\" ]; then\n"
          "  \"$exe\" ensemble \"$dir\" --gather || true\n"
          "fi\n",
          f);
    free(list);
    if (fclose(f) != 0) {
        hs_outputs_abort(&o);
        return hs_fail(err, HS_ERUN, "%s: cannot write", script);
    }
    return hs_outputs_commit(&o, err);
}
