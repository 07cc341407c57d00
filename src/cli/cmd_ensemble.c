/* hotspot ensemble PLAN.ini -o DIR [--member I | --slurm] and
 * hotspot ensemble DIR --gather (issue 16, DESIGN §14).
 *
 * Under `mpirun -np K` the members are handed out dynamically: rank 0
 * schedules and also runs members. Members are child processes (member.c),
 * so rank 0 starts its own member and, while it runs, answers the other
 * ranks' requests; a rank asks for the next member when its last one has
 * ended. Members differ in cost by 100x, so a static split would leave
 * ranks idle; a dedicated scheduler rank would leave one core idle on a
 * 2-core machine. Without mpirun the same command runs as one rank, and
 * MPI is not started at all. Each member runs with [ensemble] threads, or
 * the cores its rank may use (its CPU binding, or the node's cores shared
 * among the node's ranks). */
#define _GNU_SOURCE
#include <cjson/cJSON.h>
#include <errno.h>
#include <fcntl.h>
#include <mpi.h>
#include <sched.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "hotspot/clock.h"
#include "hotspot/ensemble.h"
#include "hotspot/reduce.h"

enum { TAG_REPORT = 1, TAG_ASSIGN = 2 };

static void usage(FILE *out)
{
    fprintf(out, "usage: hotspot ensemble PLAN.ini -o DIR [--member I | --slurm]\n"
                 "       hotspot ensemble DIR --gather\n"
                 "  Run every member of a plan ([ensemble] base, job = slab|run|collapse, seeds,\n"
                 "  sample; [vary] KEY = V1, V2 [unit]; [range] KEY = LO..HI [unit]), each in\n"
                 "  DIR/members/NNNNN/, then aggregate: DIR/ensemble.csv (one row per member)\n"
                 "  and DIR/ensemble.json (per point, each metric's mean, sd and 95%% CI over\n"
                 "  seeds). Members that finished with the same configuration are skipped, so\n"
                 "  the same command resumes an interrupted ensemble. Under mpirun -np K the\n"
                 "  members are shared out dynamically among the ranks.\n"
                 "  --member I   run member I only (a Slurm array task)\n"
                 "  --slurm      write DIR/ensemble.sbatch, a job array of the members to run\n"
                 "  --gather     aggregate the members of DIR that have finished\n"
                 "  Plan keys:\n");
}

static const char *outcome_name(int o)
{
    return o == HS_MEMBER_OK            ? "ok"
           : o == HS_MEMBER_FAILED      ? "failed"
           : o == HS_MEMBER_INTERRUPTED ? "interrupted (resumable)"
                                        : "not run";
}

/* Threads for each member of this rank. */
static long member_threads(const hs_plan *p, int local_ranks)
{
    if (p->threads > 0)
        return p->threads;
    cpu_set_t set;
    const long online = sysconf(_SC_NPROCESSORS_ONLN);
    long allowed = online;
    if (sched_getaffinity(0, sizeof set, &set) == 0)
        allowed = CPU_COUNT(&set);
    if (allowed < online) /* bound by the launcher: its cores are ours */
        return allowed > 0 ? allowed : 1;
    const long share = online / (local_ranks > 0 ? local_ranks : 1);
    return share > 0 ? share : 1;
}

typedef struct {
    size_t done, failed, interrupted, errors, total;
    double t0;
} tally;

static void report(tally *t, size_t m, int outcome, int rank, double wall, const char *error)
{
    t->done += outcome == HS_MEMBER_OK;
    t->failed += outcome == HS_MEMBER_FAILED;
    t->interrupted += outcome == HS_MEMBER_INTERRUPTED;
    t->errors += outcome < 0;
    const size_t ended = t->done + t->failed + t->interrupted + t->errors;
    printf("member %05zu %s on rank %d (%.1f s) [%zu/%zu, %.0f s]%s%s\n", m, outcome_name(outcome),
           rank, wall, ended, t->total, hs_now() - t->t0, error[0] ? ": " : "", error);
    fflush(stdout);
}

/* The member's error as its record (member.json) says, for the progress line. */
static void member_error(const hs_ensemble *e, size_t m, char *out, size_t size)
{
    char path[HS_PATH_MAX + 32];
    snprintf(path, sizeof path, "%s/members/%05zu/member.json", e->dir, m);
    cJSON *rec = hs_read_json(path);
    const char *why = cJSON_GetStringValue(cJSON_GetObjectItem(rec, "error"));
    snprintf(out, size, "%s", why ? why : "");
    cJSON_Delete(rec);
}

/* Run one member on this rank, start to end: its outcome, or -1 when it
 * could not be run (the reason printed). */
static int run_here(const hs_ensemble *e, const hs_plan *p, size_t m, long threads, double *wall)
{
    hs_error err = {HS_OK, ""};
    hs_member_outcome o;
    const double t0 = hs_now();
    const hs_status st = hs_member_run(e, p, m, threads, &o, &err);
    *wall = hs_now() - t0;
    if (st != HS_OK) {
        fprintf(stderr, "hotspot ensemble: member %05zu: %s\n", m, err.msg);
        return -1;
    }
    return (int)o;
}

/* Rank 0: hand out todo[] and run members itself between requests. */
static void schedule(const hs_ensemble *e, const hs_plan *p, const size_t *todo, size_t n, int size,
                     long threads, tally *t)
{
    size_t next = 0;
    int workers = size - 1;
    hs_member_proc own;
    bool running = false;
    while (running || next < n || workers > 0) {
        bool busy = false;
        if (!running && next < n) {
            hs_error err = {HS_OK, ""};
            const size_t m = todo[next++];
            if (hs_member_start(e, p, m, threads, &own, &err) == HS_OK)
                running = true;
            else {
                fprintf(stderr, "hotspot ensemble: member %05zu: %s\n", m, err.msg);
                report(t, m, -1, 0, 0.0, "");
            }
            busy = true;
        }
        int flag = 0;
        MPI_Status status;
        double msg[3]; /* the member it ran (-1: none yet), its outcome, its wall time */
        if (size > 1 &&
            MPI_Iprobe(MPI_ANY_SOURCE, TAG_REPORT, MPI_COMM_WORLD, &flag, &status) == MPI_SUCCESS &&
            flag)
            MPI_Recv(msg, 3, MPI_DOUBLE, status.MPI_SOURCE, TAG_REPORT, MPI_COMM_WORLD,
                     MPI_STATUS_IGNORE);
        if (flag) {
            if (msg[0] >= 0) {
                char why[HS_ERROR_MSG];
                member_error(e, (size_t)msg[0], why, sizeof why);
                report(t, (size_t)msg[0], (int)msg[1], status.MPI_SOURCE, msg[2],
                       (int)msg[1] == HS_MEMBER_FAILED ? why : "");
            }
            long assign = next < n ? (long)todo[next++] : -1;
            MPI_Send(&assign, 1, MPI_LONG, status.MPI_SOURCE, TAG_ASSIGN, MPI_COMM_WORLD);
            workers -= assign < 0;
            busy = true;
        }
        if (running) {
            int ws;
            const pid_t r = waitpid(own.pid, &ws, WNOHANG);
            if (r == own.pid) {
                hs_error err = {HS_OK, ""};
                hs_member_outcome o;
                int outcome = -1;
                if (hs_member_finish(e, p, &own, ws, &o, &err) == HS_OK)
                    outcome = (int)o;
                else
                    fprintf(stderr, "hotspot ensemble: member %05zu: %s\n", own.index, err.msg);
                char why[HS_ERROR_MSG];
                member_error(e, own.index, why, sizeof why);
                report(t, own.index, outcome, 0, hs_now() - own.t0,
                       outcome == HS_MEMBER_FAILED ? why : "");
                running = false;
                busy = true;
            } else if (r < 0 && errno != EINTR) {
                fprintf(stderr, "hotspot ensemble: member %05zu: lost its process: %s\n", own.index,
                        strerror(errno));
                report(t, own.index, -1, 0, 0.0, "");
                running = false;
            }
        }
        if (!busy)
            nanosleep(&(struct timespec){0, 2000000}, NULL);
    }
}

/* Ranks above 0: ask, run, report, until told there is no more. */
static void work(const hs_ensemble *e, const hs_plan *p, long threads)
{
    double msg[3] = {-1.0, 0.0, 0.0};
    for (;;) {
        long m;
        MPI_Send(msg, 3, MPI_DOUBLE, 0, TAG_REPORT, MPI_COMM_WORLD);
        MPI_Recv(&m, 1, MPI_LONG, 0, TAG_ASSIGN, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (m < 0)
            return;
        double wall;
        const int o = run_here(e, p, (size_t)m, threads, &wall);
        msg[0] = (double)m;
        msg[1] = (double)o;
        msg[2] = wall;
    }
}

static int gather(const char *dir)
{
    hs_error err = {HS_OK, ""};
    size_t done, failed, missing;
    if (hs_ensemble_gather(dir, &done, &failed, &missing, &err) != HS_OK)
        return hs_cli_fail("ensemble", &err);
    printf("aggregate: %s/ensemble.csv, %s/ensemble.json: %zu done, %zu failed, %zu not "
           "finished\n",
           dir, dir, done, failed, missing);
    size_t figures;
    if (hs_ensemble_figures(dir, &figures, &err) != HS_OK)
        return hs_cli_fail("ensemble", &err);
    if (figures)
        printf("figures: %zu (%s/histograms-ci.png or %s/figures/)\n", figures, dir, dir);
    hs_map_summary *sum = malloc(sizeof *sum);
    hs_map_result res;
    bool drawn = false;
    char why[256];
    if (!sum || hs_ensemble_map(dir, &drawn, why, sizeof why, &res, sum, &err) != HS_OK) {
        free(sum);
        return hs_cli_fail("ensemble", sum ? &err : &(hs_error){HS_ERUN, "out of memory"});
    }
    if (drawn) {
        printf("map: %s/map.png, map.csv, convergence.csv, map.json (%zu diameters x %zu "
               "velocities, %.0f cells across)\n",
               dir, sum->map.n_d, sum->map.n_up, sum->map.cells);
        hs_map_print(stdout, &sum->map, &res);
    }
    else if (why[0])
        printf("map: not drawn: %s\n", why);
    free(sum);
    return 0;
}

void hs_cli_mpi_version(char *out, size_t size)
{
    char v[MPI_MAX_LIBRARY_VERSION_STRING];
    int n = 0;
    /* callable before MPI_Init; the first line is the library's name and version */
    if (MPI_Get_library_version(v, &n) != MPI_SUCCESS)
        snprintf(v, sizeof v, "unknown");
    v[strcspn(v, ",\n")] = '\0';
    snprintf(out, size, "%s (MPI %d.%d)", v, MPI_VERSION, MPI_SUBVERSION);
}

static void finish_mpi(bool mpi)
{
    if (mpi) {
        MPI_Finalize();
    }
}

/* Was this process started by mpirun (OpenMPI's or any PMIx launcher)? */
static bool under_mpirun(void)
{
    return getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMIX_RANK") || getenv("PMI_RANK");
}

int hs_cmd_ensemble(int argc, char **argv)
{
    const char *plan_path = NULL, *dir = NULL;
    long member = -1;
    bool slurm = false, do_gather = false;
    for (int k = 1; k < argc; ++k) {
        const char *a = argv[k];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            hs_plan_describe(stdout);
            return 0;
        }
        if (strcmp(a, "-o") == 0 && k + 1 < argc)
            dir = argv[++k];
        else if (strcmp(a, "--member") == 0 && k + 1 < argc) {
            char *end;
            member = strtol(argv[++k], &end, 10);
            if (*end || end == argv[k] || member < 0) {
                fprintf(stderr, "hotspot ensemble: --member %s: expected a member number >= 0\n",
                        argv[k]);
                return 2;
            }
        } else if (strcmp(a, "--slurm") == 0)
            slurm = true;
        else if (strcmp(a, "--gather") == 0)
            do_gather = true;
        else if (a[0] != '-' && !plan_path)
            plan_path = a;
        else {
            fprintf(stderr,
                    "hotspot ensemble: unexpected argument %s (see hotspot ensemble "
                    "--help)\n",
                    a);
            return 2;
        }
    }
    if (do_gather) {
        if (!plan_path || dir || member >= 0 || slurm) {
            fprintf(stderr, "hotspot ensemble: --gather takes the ensemble's folder only: "
                            "hotspot ensemble DIR --gather\n");
            return 2;
        }
        return gather(plan_path);
    }
    if (!plan_path || !dir || !dir[0] || (slurm && member >= 0)) {
        fprintf(stderr, "hotspot ensemble: expected PLAN.ini -o DIR [--member I | --slurm] "
                        "(see hotspot ensemble --help)\n");
        return 2;
    }

    const bool mpi = under_mpirun() && !slurm && member < 0;
    int rank = 0, size = 1, local = 1;
    if (mpi) {
        /* a rank goes when its launcher goes (SIGKILL of mpirun would
         * otherwise leave it running members into the folder) */
        prctl(PR_SET_PDEATHSIG, SIGTERM);
        MPI_Init(&argc, &argv);
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        MPI_Comm_size(MPI_COMM_WORLD, &size);
        MPI_Comm node;
        MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node);
        MPI_Comm_size(node, &local);
        MPI_Comm_free(&node);
    }
    /* every rank reads the plan (the same file, the same members); rank 0
     * speaks for all */
    hs_error err = {HS_OK, ""};
    hs_plan p;
    hs_ensemble e;
    memset(&e, 0, sizeof e);
    snprintf(e.dir, sizeof e.dir, "%s", dir);
    const ssize_t n_exe = readlink("/proc/self/exe", e.exe, sizeof e.exe - 1);
    int code = 0;
    if (n_exe <= 0)
        code = hs_cli_fail("ensemble", &(hs_error){HS_ERUN, "cannot find this program "
                                                            "(/proc/self/exe)"});
    else
        e.exe[n_exe] = '\0';
    if (code == 0 && hs_plan_read(plan_path, &p, &err) != HS_OK)
        code = rank == 0 ? hs_cli_fail("ensemble", &err) : 2;
    if (code != 0) {
        finish_mpi(mpi);
        return code;
    }
    const long threads = member_threads(&p, local);

    if (slurm) {
        char script[HS_PATH_MAX + 32];
        if (hs_ensemble_write_slurm(&e, &p, plan_path, script, sizeof script, &err) != HS_OK)
            code = hs_cli_fail("ensemble", &err);
        else
            printf("wrote %s; submit it with a gather after its tasks:\n"
                   "  jid=$(sbatch --parsable %s) && sbatch --dependency=afterany:$jid "
                   "--wrap '%s ensemble %s --gather'\n",
                   script, script, e.exe, dir);
        hs_plan_free(&p);
        return code;
    }
    if (member >= 0) {
        if ((size_t)member >= p.n_members) {
            fprintf(stderr, "hotspot ensemble: --member %ld: the plan has members 0..%zu\n", member,
                    p.n_members - 1);
            hs_plan_free(&p);
            return 2;
        }
        char final[HS_PATH_MAX + 16];
        snprintf(final, sizeof final, "%s/members/%05ld", dir, member);
        struct stat sb;
        if (stat(final, &sb) == 0) {
            printf("member %05ld: already finished (%s)\n", member, final);
            hs_plan_free(&p);
            return 0;
        }
        char members[HS_PATH_MAX + 16];
        snprintf(members, sizeof members, "%s/members", dir);
        mkdir(dir, 0777);
        mkdir(members, 0777);
        double wall;
        const int o = run_here(&e, &p, (size_t)member, threads, &wall);
        char why[HS_ERROR_MSG];
        member_error(&e, (size_t)member, why, sizeof why);
        printf("member %05ld %s (%.1f s, %ld thread%s)%s%s\n", member, outcome_name(o), wall,
               threads, threads == 1 ? "" : "s", o == HS_MEMBER_FAILED && why[0] ? ": " : "",
               o == HS_MEMBER_FAILED ? why : "");
        hs_plan_free(&p);
        return o < 0 ? 1 : o == HS_MEMBER_INTERRUPTED ? 3 : 0;
    }

    /* rank 0 prepares (plan.json, the hash check, what is left to run) */
    size_t *todo = NULL, n_todo = 0;
    int ok = 1;
    int lock = -1;
    if (rank == 0) {
        /* one ensemble at a time in a folder */
        char lock_path[HS_PATH_MAX + 16];
        snprintf(lock_path, sizeof lock_path, "%s/.lock", dir);
        mkdir(dir, 0777);
        lock = open(lock_path, O_RDWR | O_CREAT, 0666);
        if (lock < 0 || flock(lock, LOCK_EX | LOCK_NB) != 0) {
            hs_fail(&err, HS_EINPUT, "%s: %s", dir,
                    lock < 0 ? strerror(errno)
                             : "another ensemble is running in this folder (it holds .lock)");
            code = hs_cli_fail("ensemble", &err);
            ok = 0;
        }
    }
    if (rank == 0 && ok) {
        if (hs_ensemble_prepare(&e, &p, &todo, &n_todo, &err) != HS_OK) {
            code = hs_cli_fail("ensemble", &err);
            ok = 0;
        } else {
            printf("hotspot ensemble: %s, job %s, %zu members (%zu point%s x %zu seed%s), %zu "
                   "to run, %d rank%s x %ld thread%s\n",
                   plan_path, hs_job_name(p.job), p.n_members, p.n_points,
                   p.n_points == 1 ? "" : "s", p.n_seeds ? p.n_seeds : 1, p.n_seeds > 1 ? "s" : "",
                   n_todo, size, size > 1 ? "s" : "", threads, threads > 1 ? "s" : "");
            fflush(stdout);
        }
    }
    if (mpi) {
        MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
    }
    if (!ok) {
        if (lock >= 0)
            close(lock);
        hs_plan_free(&p);
        finish_mpi(mpi);
        return rank == 0 ? code : 2;
    }
    tally t = {0, 0, 0, 0, n_todo, hs_now()};
    if (rank == 0)
        schedule(&e, &p, todo, n_todo, size, threads, &t);
    else
        work(&e, &p, threads);
    free(todo);
    hs_plan_free(&p);
    if (rank == 0) {
        code = gather(dir);
        if (code == 0 && (t.interrupted || t.errors)) {
            fprintf(stderr,
                    "hotspot ensemble: %zu member%s interrupted, %zu not run: the same command "
                    "resumes them\n",
                    t.interrupted, t.interrupted == 1 ? "" : "s", t.errors);
            code = t.errors ? 1 : 3;
        }
    }
    if (lock >= 0)
        close(lock);
    finish_mpi(mpi);
    return code;
}
