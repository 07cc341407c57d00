/* One ensemble member: its folder, its process, its record (DESIGN §14).
 *
 * A member runs as a child process of this program, the job's own command
 * (`hotspot slab`, `hotspot run` then `hotspot reduce`, `hotspot study
 * collapse`) on the member's resolved configuration, so that what a member
 * leaves is exactly what that command writes, and a member that fails or
 * crashes takes nothing else with it. It works in DIR/members/NNNNN.tmp/
 * (config.ini, config.hash, log.txt with the job's stdout and stderr,
 * out/ with its outputs); when the job has ended, done or failed,
 * member.json records its outcome and metrics and the folder is renamed
 * to DIR/members/NNNNN/ in one step. A job stopped by a signal or with a
 * checkpoint (exit 3) leaves the temporary folder, which a rerun resumes
 * (`slab --restart`, `run --restart`). */
#define _XOPEN_SOURCE 700 /* nftw */
#include "hotspot/ensemble.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <inttypes.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "hotspot/clock.h"
#include "hotspot/io/outputs.h"
#include "hotspot/reduce.h"

static char *read_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *text = NULL;
    if (fseek(f, 0, SEEK_END) == 0) {
        const long n = ftell(f);
        if (n >= 0 && fseek(f, 0, SEEK_SET) == 0 && (text = malloc((size_t)n + 1))) {
            if (fread(text, 1, (size_t)n, f) != (size_t)n) {
                free(text);
                text = NULL;
            } else
                text[n] = '\0';
        }
    }
    fclose(f);
    return text;
}

static int remove_entry(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
    (void)sb;
    (void)flag;
    (void)ftw;
    return remove(path);
}

static int remove_tree(const char *path)
{
    return nftw(path, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
}

static void member_paths(const hs_ensemble *e, size_t m, char *tmp, char *final, size_t size)
{
    snprintf(final, size, "%s/members/%05zu", e->dir, m);
    snprintf(tmp, size, "%s/members/%05zu.tmp", e->dir, m);
}

/* Member m's resolved configuration text and its hash (as 16 hex digits). */
static hs_status member_text(const hs_plan *p, size_t m, char **text, char hash[20], hs_error *err)
{
    hs_config c;
    hs_status st = hs_plan_member_config(p, m, &c, err);
    if (st != HS_OK)
        return st;
    if (!(*text = hs_config_echo(&c)))
        return hs_fail(err, HS_ERUN, "out of memory");
    if (p->models[0]) { /* what the member runs besides its configuration: in its hash */
        const size_t n = strlen(*text);
        char *t = realloc(*text, n + sizeof p->models + 64);
        if (!t) {
            free(*text);
            return hs_fail(err, HS_ERUN, "out of memory");
        }
        snprintf(t + n, sizeof p->models + 64, "; [ensemble] models = %s\n", p->models);
        *text = t;
    }
    snprintf(hash, 20, "%016" PRIx64, hs_config_text_hash(*text));
    return HS_OK;
}

/* The hash a finished member folder records, "" if none can be read. */
static void recorded_hash(const char *folder, char hash[20])
{
    char path[HS_PATH_MAX + 16];
    snprintf(path, sizeof path, "%s/config.hash", folder);
    hash[0] = '\0';
    char *t = read_file(path);
    if (t) {
        sscanf(t, "%19s", hash);
        free(t);
    }
}

static hs_status write_json_atomic(const char *path, const cJSON *j, hs_error *err)
{
    char tmp[HS_PATH_MAX + 16];
    snprintf(tmp, sizeof tmp, "%s.part", path);
    hs_status st = hs_write_json(tmp, j, err);
    if (st == HS_OK && rename(tmp, path) != 0)
        st = hs_fail(err, HS_ERUN, "%s: cannot rename into place: %s", path, strerror(errno));
    if (st != HS_OK)
        remove(tmp);
    return st;
}

hs_status hs_ensemble_prepare(const hs_ensemble *e, const hs_plan *p, size_t **todo, size_t *n_todo,
                              hs_error *err)
{
    char members[HS_PATH_MAX + 16];
    snprintf(members, sizeof members, "%s/members", e->dir);
    if ((mkdir(e->dir, 0777) != 0 && errno != EEXIST) ||
        (mkdir(members, 0777) != 0 && errno != EEXIST))
        return hs_fail(err, HS_ERUN, "%s: cannot create folder: %s", members, strerror(errno));
    *todo = malloc((p->n_members ? p->n_members : 1) * sizeof **todo);
    cJSON *j = cJSON_CreateObject(), *list = j ? cJSON_AddArrayToObject(j, "members") : NULL;
    if (!*todo || !list) {
        free(*todo);
        cJSON_Delete(j);
        return hs_fail(err, HS_ERUN, "out of memory");
    }
    cJSON_AddStringToObject(j, "plan", p->path);
    cJSON_AddStringToObject(j, "job", hs_job_name(p->job));
    cJSON *keys = cJSON_AddArrayToObject(j, "varied");
    for (size_t k = 0; k < p->n_keys; ++k)
        cJSON_AddItemToArray(keys, cJSON_CreateString(p->keys[k].key));
    cJSON_AddBoolToObject(j, "seeds", p->n_seeds > 0);
    *n_todo = 0;
    hs_status st = HS_OK;
    for (size_t m = 0; st == HS_OK && m < p->n_members; ++m) {
        char *text, hash[20], tmp[HS_PATH_MAX], final[HS_PATH_MAX], had[20];
        if ((st = member_text(p, m, &text, hash, err)) != HS_OK)
            break;
        free(text);
        member_paths(e, m, tmp, final, sizeof final);
        cJSON *row = cJSON_CreateObject();
        cJSON_AddItemToArray(list, row);
        cJSON_AddStringToObject(row, "hash", hash);
        cJSON *values = cJSON_AddObjectToObject(row, "values");
        char ov[HS_ENSEMBLE_MAX_KEYS + 1][HS_TEXT_MAX];
        const size_t n_ov = hs_plan_member_overrides(p, m, ov);
        for (size_t k = 0; k < n_ov; ++k) {
            char *eq = strchr(ov[k], '=');
            *eq = '\0';
            cJSON_AddStringToObject(values, ov[k], eq + 1);
        }
        cJSON_AddNumberToObject(row, "point", (double)hs_plan_member_point(p, m));
        struct stat sb;
        if (stat(final, &sb) == 0) {
            recorded_hash(final, had);
            if (strcmp(had, hash) != 0)
                st = hs_fail(err, HS_EINPUT,
                             "%s was written by another configuration (hash %s, this plan's "
                             "member %zu: %s): use another -o folder, or remove it",
                             final, had[0] ? had : "unreadable", m, hash);
            continue;
        }
        (*todo)[(*n_todo)++] = m;
    }
    char path[HS_PATH_MAX + 16];
    snprintf(path, sizeof path, "%s/plan.json", e->dir);
    if (st == HS_OK)
        st = write_json_atomic(path, j, err);
    cJSON_Delete(j);
    if (st != HS_OK) {
        free(*todo);
        *todo = NULL;
    }
    return st;
}

hs_status hs_member_start(const hs_ensemble *e, const hs_plan *p, size_t m, long threads,
                          hs_member_proc *mp, hs_error *err)
{
    memset(mp, 0, sizeof *mp);
    mp->index = m;
    mp->pid = -1;
    mp->lock = -1;
    member_paths(e, m, mp->tmp, mp->final, sizeof mp->final);
    char *text, up[40];
    hs_status st = member_text(p, m, &text, mp->hash, err);
    if (st != HS_OK)
        return st;
    if (p->job == HS_JOB_COLLAPSE) { /* the study's one velocity: the member's */
        hs_config c;
        if ((st = hs_plan_member_config(p, m, &c, err)) != HS_OK) {
            free(text);
            return st;
        }
        snprintf(up, sizeof up, "%.17g", c.impact.up);
    }
    /* the member's lock (NNNNN.lock beside its folder), held by this
     * process and the member's until the folder has its final name: a rank
     * or task that lost its launcher may leave its member running, and
     * nobody else may work in that folder then */
    char had[20], path[HS_PATH_MAX + 32], out[HS_PATH_MAX + 8];
    snprintf(path, sizeof path, "%s/members/%05zu.lock", e->dir, m);
    if ((mp->lock = open(path, O_RDWR | O_CREAT, 0666)) < 0 ||
        flock(mp->lock, LOCK_EX | LOCK_NB) != 0) {
        st = hs_fail(err, HS_ERUN, "%s: %s", mp->tmp,
                     mp->lock < 0 ? strerror(errno)
                                  : "the member is still running in another process");
        if (mp->lock >= 0)
            close(mp->lock);
        mp->lock = -1;
        free(text);
        return st;
    }
    /* a partial folder of this configuration is resumed, any other removed */
    struct stat sb;
    bool resume = false;
    if (stat(mp->tmp, &sb) == 0) {
        recorded_hash(mp->tmp, had);
        resume = strcmp(had, mp->hash) == 0;
        if (!resume && remove_tree(mp->tmp) != 0)
            st = hs_fail(err, HS_ERUN, "%s: cannot remove: %s", mp->tmp, strerror(errno));
    }
    snprintf(out, sizeof out, "%s/out", mp->tmp);
    if (st == HS_OK && !resume && (mkdir(mp->tmp, 0777) != 0 || mkdir(out, 0777) != 0))
        st = hs_fail(err, HS_ERUN, "%s: cannot create folder: %s", mp->tmp, strerror(errno));
    if (st == HS_OK && !resume) {
        snprintf(path, sizeof path, "%s/config.ini", mp->tmp);
        st = hs_write_text(path, text, err);
        char line[24];
        snprintf(line, sizeof line, "%s\n", mp->hash);
        snprintf(path, sizeof path, "%s/config.hash", mp->tmp);
        if (st == HS_OK)
            st = hs_write_text(path, line, err); /* last: a folder with it is whole */
    }
    free(text);
    if (st != HS_OK) {
        close(mp->lock);
        return st;
    }

    /* the job's command line */
    char cfg[HS_PATH_MAX + 16], thr[32], run_h5[HS_PATH_MAX + 16], red[HS_PATH_MAX + 16],
        ckpt[HS_PATH_MAX + 32], log[HS_PATH_MAX + 16];
    snprintf(cfg, sizeof cfg, "%s/config.ini", mp->tmp);
    snprintf(thr, sizeof thr, "run.threads=%ld", threads);
    snprintf(run_h5, sizeof run_h5, "%s/run.h5", out);
    snprintf(red, sizeof red, "%s/reduce", out);
    snprintf(ckpt, sizeof ckpt, "%s.checkpoint", run_h5);
    snprintf(log, sizeof log, "%s/log.txt", mp->tmp);
    const char *argv[16];
    int n = 0;
    argv[n++] = e->exe;
    if (p->job == HS_JOB_SLAB) {
        argv[n++] = "slab";
        argv[n++] = cfg;
        argv[n++] = "-o";
        argv[n++] = out;
        if (p->subgrid[0]) {
            argv[n++] = "--subgrid";
            argv[n++] = p->subgrid;
        }
        if (resume)
            argv[n++] = "--restart";
        argv[n++] = thr;
    } else if (p->job == HS_JOB_COLLAPSE) {
        argv[n++] = "study";
        argv[n++] = "collapse";
        argv[n++] = cfg;
        argv[n++] = "--up";
        argv[n++] = up;
        if (p->models[0]) {
            argv[n++] = "--models";
            argv[n++] = p->models;
        }
        argv[n++] = "-o";
        argv[n++] = out;
        argv[n++] = thr;
    } else {
        /* run, then reduce: one shell line, its arguments passed as
         * positional parameters (never parsed by the shell) */
        argv[0] = "/bin/sh";
        argv[n++] = "-c";
        argv[n++] = "\"$0\" run \"$1\" -o \"$2\" \"$3\" $5 && \"$0\" reduce \"$2\" -o \"$4\"";
        argv[n++] = e->exe;
        argv[n++] = cfg;
        argv[n++] = run_h5;
        argv[n++] = thr;
        argv[n++] = red;
        argv[n++] = resume && access(ckpt, F_OK) == 0 ? "--restart" : "";
    }
    argv[n] = NULL;

    const pid_t parent = getpid();
    fflush(NULL);
    const pid_t pid = fork();
    if (pid < 0) {
        close(mp->lock);
        return hs_fail(err, HS_ERUN, "member %zu: cannot start a process: %s", m, strerror(errno));
    }
    if (pid == 0) {
        /* the member goes when its rank goes (SIGTERM: it stops with a
         * checkpoint, which a rerun resumes) */
        prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (getppid() != parent)
            _exit(127);
        const int fd = open(log, O_WRONLY | O_CREAT | O_APPEND, 0666);
        const int nul = open("/dev/null", O_RDONLY);
        if (fd < 0 || nul < 0 || dup2(nul, 0) < 0 || dup2(fd, 1) < 0 || dup2(fd, 2) < 0)
            _exit(127);
        execv(argv[0], (char *const *)argv);
        _exit(127);
    }
    mp->pid = (int)pid;
    mp->t0 = hs_now();
    return HS_OK;
}

/* The last line of the log that a hotspot command wrote as its error. */
static void last_error(const char *log, char *out, size_t size)
{
    char *text = read_file(log);
    out[0] = '\0';
    if (!text)
        return;
    for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n"))
        if (strncmp(line, "hotspot ", 8) == 0 && strchr(line, ':'))
            snprintf(out, size, "%s", line);
    free(text);
}

static void add_number(cJSON *out, const char *prefix, const char *name, const cJSON *v)
{
    char key[128];
    snprintf(key, sizeof key, "%s%s", prefix, name);
    if (cJSON_IsNumber(v))
        cJSON_AddNumberToObject(out, key, v->valuedouble);
    else
        cJSON_AddNullToObject(out, key);
}

static void band_name(const cJSON *band, const char *what, char *out, size_t size)
{
    const cJSON *lo = cJSON_GetObjectItem(band, "lo_K"), *hi = cJSON_GetObjectItem(band, "hi_K");
    if (cJSON_IsNumber(hi))
        snprintf(out, size, "%s_%.0f_%.0fK_m2", what, lo ? lo->valuedouble : 0.0, hi->valuedouble);
    else
        snprintf(out, size, "%s_%.0fK_up_m2", what, lo ? lo->valuedouble : 0.0);
}

/* The scalar metrics of one reduced run (metrics.json), names prefixed. */
static void run_metrics(cJSON *out, const cJSON *r, const char *prefix)
{
    static const char *const scalars[] = {
        "bulk_temperature_K",  "threshold_K",     "hot_area_m2",       "potency_K_m2",
        "excess_potency_K_m2", "shocked_area_m2", "mean_temperature_K"};
    for (size_t k = 0; k < sizeof scalars / sizeof scalars[0]; ++k)
        add_number(out, prefix, scalars[k], cJSON_GetObjectItem(r, scalars[k]));
    const cJSON *band;
    cJSON_ArrayForEach(band, cJSON_GetObjectItem(r, "bands"))
    {
        char name[96];
        band_name(band, "area", name, sizeof name);
        add_number(out, prefix, name, cJSON_GetObjectItem(band, "area_m2"));
    }
    add_number(out, prefix, "hot_spots",
               cJSON_GetObjectItem(cJSON_GetObjectItem(r, "hotspots"), "count"));
}

/* The member's metrics from its job's outputs; NULL when they cannot be
 * read (why in err). */
static cJSON *member_metrics(const hs_plan *p, const char *out, hs_error *err)
{
    char path[HS_PATH_MAX + 32];
    cJSON *m = cJSON_CreateObject();
    if (p->job == HS_JOB_SLAB) {
        snprintf(path, sizeof path, "%s/compare.json", out);
        cJSON *c = hs_read_json(path);
        const cJSON *runs = cJSON_GetObjectItem(c, "runs");
        const cJSON *a = cJSON_GetObjectItem(runs, "Hydro"), *b = cJSON_GetObjectItem(runs, "SGL");
        if (!a || !b) {
            cJSON_Delete(c);
            cJSON_Delete(m);
            hs_fail(err, HS_ERUN, "%s: unreadable, or without runs Hydro and SGL", path);
            return NULL;
        }
        run_metrics(m, a, "hydro_");
        run_metrics(m, b, "sgl_");
        static const char *const pair[] = {"potency_ratio", "excess_potency_ratio",
                                           "hot_area_ratio", "bulk_temperature_difference_K",
                                           "wasserstein1_K"};
        for (size_t k = 0; k < sizeof pair / sizeof pair[0]; ++k)
            add_number(m, "", pair[k], cJSON_GetObjectItem(c, pair[k]));
        /* the paired differences SGL - Hydro, per seed */
        static const char *const diff[] = {"potency_K_m2", "excess_potency_K_m2", "hot_area_m2"};
        for (size_t k = 0; k < sizeof diff / sizeof diff[0]; ++k) {
            const cJSON *x = cJSON_GetObjectItem(a, diff[k]), *y = cJSON_GetObjectItem(b, diff[k]);
            char name[96];
            snprintf(name, sizeof name, "sgl_minus_hydro_%s", diff[k]);
            if (cJSON_IsNumber(x) && cJSON_IsNumber(y))
                cJSON_AddNumberToObject(m, name, y->valuedouble - x->valuedouble);
            else
                cJSON_AddNullToObject(m, name);
        }
        const cJSON *band;
        cJSON_ArrayForEach(band, cJSON_GetObjectItem(c, "band_area_difference"))
        {
            char name[96];
            band_name(band, "sgl_minus_hydro_area", name, sizeof name);
            add_number(m, "", name, cJSON_GetObjectItem(band, "b_minus_a_m2"));
        }
        cJSON_Delete(c);
        return m;
    }
    if (p->job == HS_JOB_RUN) {
        snprintf(path, sizeof path, "%s/reduce/metrics.json", out);
        cJSON *r = hs_read_json(path);
        if (!cJSON_GetObjectItem(r, "potency_K_m2")) {
            cJSON_Delete(r);
            cJSON_Delete(m);
            hs_fail(err, HS_ERUN, "%s: unreadable, or without potency_K_m2", path);
            return NULL;
        }
        run_metrics(m, r, "");
        cJSON_Delete(r);
        return m;
    }
    /* collapse: slopes.csv, one row per model at the member's velocity */
    snprintf(path, sizeof path, "%s/slopes.csv", out);
    FILE *f = fopen(path, "r");
    char line[512];
    size_t rows = 0;
    if (f && fgets(line, sizeof line, f))
        while (fgets(line, sizeof line, f)) {
            char model[32];
            double slope, half; /* after the velocity, Us, tau and the diameter */
            if (sscanf(line, "%31[^,],%*f,%*f,%*f,%*f,%lf,%lf", model, &slope, &half) != 3)
                continue;
            char name[96];
            snprintf(name, sizeof name, "%s_slope", model);
            cJSON_AddNumberToObject(m, name, slope);
            snprintf(name, sizeof name, "%s_t_half_over_tau", model);
            if (isfinite(half))
                cJSON_AddNumberToObject(m, name, half);
            else
                cJSON_AddNullToObject(m, name);
            ++rows;
        }
    if (f)
        fclose(f);
    if (!rows) {
        cJSON_Delete(m);
        hs_fail(err, HS_ERUN, "%s: unreadable, or no rows", path);
        return NULL;
    }
    return m;
}

hs_status hs_member_finish(const hs_ensemble *e, const hs_plan *p, hs_member_proc *mp,
                           int wait_status, hs_member_outcome *outcome, hs_error *err)
{
    const double wall = hs_now() - mp->t0;
    const int sig = WIFSIGNALED(wait_status) ? WTERMSIG(wait_status) : 0;
    const int code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
    /* stopped from outside (with a checkpoint, or killed): resumed by a rerun */
    if (code == 3 || sig == SIGKILL || sig == SIGTERM || sig == SIGINT || sig == SIGHUP) {
        *outcome = HS_MEMBER_INTERRUPTED;
        close(mp->lock);
        return HS_OK;
    }
    char log[HS_PATH_MAX + 16], out[HS_PATH_MAX + 8], why[HS_ERROR_MSG] = "";
    snprintf(log, sizeof log, "%s/log.txt", mp->tmp);
    snprintf(out, sizeof out, "%s/out", mp->tmp);
    cJSON *metrics = NULL;
    if (code == 0) {
        hs_error merr = {HS_OK, ""};
        if (!(metrics = member_metrics(p, out, &merr)))
            snprintf(why, sizeof why, "%s", merr.msg);
    } else if (sig)
        snprintf(why, sizeof why, "killed by signal %d (%s)", sig, strsignal(sig));
    else {
        last_error(log, why, sizeof why);
        /* it names its files under the folder's final name */
        for (char *at; (at = strstr(why, ".tmp/"));)
            memmove(at, at + 4, strlen(at + 4) + 1);
        if (!why[0])
            snprintf(why, sizeof why, "exit status %d (see %s)", code, log);
    }
    *outcome = metrics ? HS_MEMBER_OK : HS_MEMBER_FAILED;
    cJSON *j = cJSON_CreateObject();
    cJSON_AddNumberToObject(j, "member", (double)mp->index);
    cJSON_AddStringToObject(j, "hash", mp->hash);
    cJSON_AddStringToObject(j, "job", hs_job_name(p->job));
    cJSON *values = cJSON_AddObjectToObject(j, "values");
    char ov[HS_ENSEMBLE_MAX_KEYS + 1][HS_TEXT_MAX];
    const size_t n_ov = hs_plan_member_overrides(p, mp->index, ov);
    for (size_t k = 0; k < n_ov; ++k) {
        char *eq = strchr(ov[k], '=');
        *eq = '\0';
        cJSON_AddStringToObject(values, ov[k], eq + 1);
    }
    cJSON_AddStringToObject(j, "status", metrics ? "ok" : "failed");
    cJSON_AddNumberToObject(j, "exit", code);
    if (!metrics)
        cJSON_AddStringToObject(j, "error", why);
    else
        cJSON_AddItemToObject(j, "metrics", metrics);
    cJSON_AddNumberToObject(j, "wall_s", wall);
    char path[HS_PATH_MAX + 16];
    snprintf(path, sizeof path, "%s/member.json", mp->tmp);
    hs_status st = write_json_atomic(path, j, err);
    cJSON_Delete(j);
    if (st == HS_OK && rename(mp->tmp, mp->final) != 0)
        st = hs_fail(err, HS_ERUN, "%s: cannot rename to %s: %s", mp->tmp, mp->final,
                     strerror(errno));
    if (st == HS_OK) { /* the folder is final: nobody runs it again */
        snprintf(path, sizeof path, "%s/members/%05zu.lock", e->dir, mp->index);
        remove(path);
    }
    close(mp->lock);
    return st;
}

hs_status hs_member_run(const hs_ensemble *e, const hs_plan *p, size_t m, long threads,
                        hs_member_outcome *outcome, hs_error *err)
{
    hs_member_proc mp;
    hs_status st = hs_member_start(e, p, m, threads, &mp, err);
    if (st != HS_OK)
        return st;
    int ws;
    while (waitpid(mp.pid, &ws, 0) < 0)
        if (errno != EINTR)
            return hs_fail(err, HS_ERUN, "member %zu: lost its process: %s", m, strerror(errno));
    return hs_member_finish(e, p, &mp, ws, outcome, err);
}
