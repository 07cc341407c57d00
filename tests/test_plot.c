/* Figures (io/plot.c): a PLplot error fails the figure with one line and
 * prints nothing (a file PLplot cannot open, an operation it refuses), and
 * the next figure is drawn as usual; histograms with map insets (the
 * paper's Fig. 7) are written whole, with a log axis over empty bins, and
 * refused with more maps than series to key them; maps side by side are
 * drawn on their one colour bar's scale, whatever each one's own range. */
#include <fcntl.h>
#include <math.h>
#include <png.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "hotspot/io/plot.h"

/* stderr into a file while a figure is drawn: what PLplot printed */
typedef struct {
    int saved;
    const char *path;
} captured;

static captured capture_stderr(const char *path)
{
    fflush(stderr);
    captured c = {dup(2), path};
    const int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 2);
    close(fd);
    return c;
}

static long release_stderr(captured c)
{
    fflush(stderr);
    dup2(c.saved, 2);
    close(c.saved);
    struct stat sb;
    return stat(c.path, &sb) == 0 ? (long)sb.st_size : -1;
}

static bool is_png(const char *path)
{
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    unsigned char head[8];
    FILE *f = fopen(path, "rb");
    const bool ok = f && fread(head, 1, 8, f) == 8 && memcmp(head, signature, 8) == 0;
    if (f)
        fclose(f);
    return ok;
}

/* A histogram-like step line falling off at high x, every third bin empty. */
enum { BINS = 60 };
static void falling(double scale, double *x, double *y)
{
    for (int k = 0; k < BINS; ++k) {
        const double a = k % 3 == 2 ? 0.0 : scale * exp(-0.2 * k);
        x[2 * k] = 300.0 + 10.0 * k, y[2 * k] = a;
        x[2 * k + 1] = 310.0 + 10.0 * k, y[2 * k + 1] = a;
    }
}

static void test_errors(void)
{
    double x[2 * BINS], y[2 * BINS];
    falling(10.0, x, y);
    const hs_plot_series s = {2 * BINS, x, y, HS_PLOT_RED, 1, "a", 0};
    const hs_plot_axes axes = {"T (K)", "area", "errors", 0, 1, 0};
    hs_error err = {HS_OK, ""};

    /* a file PLplot cannot open: PLplot would retry, print and exit */
    captured c = capture_stderr("plot_stderr_1.txt");
    hs_status st = hs_plot_lines("no-such-folder/x.png", &axes, &s, 1, &err);
    long printed = release_stderr(c);
    CHECK(st == HS_ERUN && strstr(err.msg, "no-such-folder/x.png: cannot write"), "status %d: %s",
          (int)st, err.msg);
    CHECK(printed == 0, "%ld bytes on stderr", printed);

    /* an operation PLplot refuses (contours of a 1 x 1 map): PLplot would
     * print and go on; the figure fails with its message, on one line */
    const double T = 500.0, phi = 0.0;
    const hs_plot_map map = {&T, &phi, "one cell"};
    err = (hs_error){HS_OK, ""};
    c = capture_stderr("plot_stderr_2.txt");
    st = hs_plot_maps("plot_one_cell.png", 1, 1, 40e-9, &map, 1, 300.0, 900.0, &err);
    printed = release_stderr(c);
    CHECK(st == HS_ERUN && strstr(err.msg, "plot_one_cell.png: PLplot: ") && !strchr(err.msg, '\n'),
          "status %d: %s", (int)st, err.msg);
    CHECK(printed == 0, "%ld bytes on stderr", printed);

    /* the next figure does not inherit the error */
    err = (hs_error){HS_OK, ""};
    st = hs_plot_lines("plot_after_error.png", &axes, &s, 1, &err);
    CHECK_OK(st, err);
    CHECK(is_png("plot_after_error.png"), "plot_after_error.png is a PNG");
}

static void test_insets(void)
{
    double xa[2 * BINS], ya[2 * BINS], xb[2 * BINS], yb[2 * BINS];
    falling(50.0, xa, ya);
    falling(40.0, xb, yb);
    const hs_plot_series s[2] = {{2 * BINS, xa, ya, HS_PLOT_RED, 1, "Hydro", 0},
                                 {2 * BINS, xb, yb, HS_PLOT_BLUE, 1, "SGL", 0}};
    enum { NX = 15, NY = 25 };
    double T[NX * NY], phi[NX * NY];
    for (int k = 0; k < NX * NY; ++k) {
        T[k] = 400.0 + 3.0 * (k % NX) + 2.0 * (k / NX);
        phi[k] = (k % 7 == 0) ? 1.0 : 0.0;
    }
    const hs_plot_map maps[2] = {{T, phi, "Hydro"}, {T, phi, "SGL"}};
    const hs_plot_map_set set = {NX, NY, 1e-6, maps, 2, 300.0, 600.0};
    for (int log_y = 0; log_y <= 1; ++log_y) {
        const hs_plot_axes axes = {"temperature (K)", "area per bin", "insets\nA vs B", 0, log_y,
                                   0};
        const char *path = log_y ? "plot_insets_log.png" : "plot_insets.png";
        hs_error err = {HS_OK, ""};
        const hs_status st = hs_plot_lines_with_maps(path, &axes, s, 2, &set, &err);
        CHECK_OK(st, err);
        CHECK(is_png(path), "%s is a PNG", path);
    }
    hs_error err = {HS_OK, ""};
    const hs_plot_axes axes = {"T", "A", "", 0, 0, 0};
    const hs_status st = hs_plot_lines_with_maps("plot_unkeyed.png", &axes, s, 1, &set, &err);
    CHECK(st == HS_ERUN && strstr(err.msg, "2 maps for 1 series"), "status %d: %s", (int)st,
          err.msg);
}

/* The commonest colour in columns [x0, x1) of an RGB image, white and
 * black (the page, the text and frames) left out. */
static unsigned commonest(const unsigned char *rgb, int width, int height, int x0, int x1)
{
    enum { SLOTS = 1 << 15 };
    static unsigned key[SLOTS], count[SLOTS];
    memset(count, 0, sizeof count);
    for (int y = 0; y < height; ++y)
        for (int x = x0; x < x1; ++x) {
            const unsigned char *p = rgb + 3 * ((size_t)y * (size_t)width + (size_t)x);
            const unsigned c = (unsigned)p[0] << 16 | (unsigned)p[1] << 8 | p[2];
            if (c == 0xffffffu || (p[0] < 40 && p[1] < 40 && p[2] < 40))
                continue;
            unsigned h = (c * 2654435761u) >> 17;
            while (count[h] && key[h] != c)
                h = (h + 1) % SLOTS;
            key[h] = c;
            ++count[h];
        }
    unsigned best = 0, n = 0;
    for (unsigned h = 0; h < SLOTS; ++h)
        if (count[h] > n)
            n = count[h], best = key[h];
    return best;
}

static void test_map_scale(void)
{
    /* two maps of one temperature, 500 K: the first spans the whole scale
     * (a void cell, a cell at its top), the second only 500-600 K. Each
     * must show 500 K in the colour its bar gives 500 K. */
    enum { NX = 20, NY = 30 };
    static double Ta[NX * NY], Tb[NX * NY], va[NX * NY], vb[NX * NY];
    for (int k = 0; k < NX * NY; ++k)
        Ta[k] = Tb[k] = 500.0, va[k] = vb[k] = 0.0;
    Ta[0] = 900.0, va[NX * NY - 1] = 1.0, Tb[0] = 600.0;
    const hs_plot_map maps[2] = {{Ta, va, "full range"}, {Tb, vb, "500-600 K"}};
    hs_error err = {HS_OK, ""};
    const char *path = "plot_scale.png";
    hs_status st = hs_plot_maps(path, NX, NY, 1e-6, maps, 2, 300.0, 900.0, &err);
    CHECK_OK(st, err);
    png_image im = {.version = PNG_IMAGE_VERSION};
    unsigned char *rgb = NULL;
    if (st == HS_OK && png_image_begin_read_from_file(&im, path)) {
        im.format = PNG_FORMAT_RGB;
        rgb = malloc(PNG_IMAGE_SIZE(im));
        if (rgb && !png_image_finish_read(&im, NULL, rgb, 0, NULL))
            free(rgb), rgb = NULL;
    }
    CHECK(rgb, "%s read back: %s", path, im.message);
    if (!rgb)
        return;
    /* the maps share the left 86% of the width, one half each */
    const int w = (int)im.width, h = (int)im.height, half = (int)(0.43 * w);
    const unsigned a = commonest(rgb, w, h, 0, half), b = commonest(rgb, w, h, half, 2 * half);
    CHECK(a == b, "500 K is #%06x in the full-range map, #%06x in the other", a, b);
    /* and the palette's colour at 500 K: blue (0.15, 0.25, 0.65) at the
     * scale's foot to yellow (0.95, 0.85, 0.20) at 35% of it, 500 K at
     * 33.3%; within 2 of 255 per channel for the palette's steps */
    const double lo = 300.0 - 1e-3 * 600.0, t = (500.0 - lo) / (900.0 - lo);
    const double u = (t - 0.001) / (0.35 - 0.001);
    const double want[3] = {0.15 + 0.80 * u, 0.25 + 0.60 * u, 0.65 - 0.45 * u};
    const unsigned got[3] = {a >> 16, (a >> 8) & 0xffu, a & 0xffu};
    for (int c = 0; c < 3; ++c)
        CHECK(fabs(255.0 * want[c] - got[c]) <= 2.0, "channel %d: %u, the palette's %.1f", c,
              got[c], 255.0 * want[c]);
    png_image_free(&im);
    free(rgb);
}

int main(void)
{
    if (!hs_plot_available()) {
        printf("plot: PLplot has no pngcairo driver; skipped\n");
        return 77;
    }
    test_errors();
    test_insets();
    test_map_scale();
    return check_report("plot");
}
