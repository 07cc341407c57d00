/* Table-driven INI keys: see include/hotspot/keys.h.
 * inih does the parsing; a line-counting reader gives each handler call its
 * line number (Debian's inih is built without INI_HANDLER_LINENO). */
#include "hotspot/keys.h"

#include <ctype.h>
#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/textfile.h"

static const char *section_of(const hs_keyset *ks, int k)
{
    return ks->section_name ? ks->section_name : ks->keys[k].section;
}

static const char *where_text(const hs_keyset *ks, int k, char *buf, size_t size)
{
    const int line = ks->line[k];
    if (line > 0)
        snprintf(buf, size, "%s:%d", ks->file, line);
    else if (line < 0)
        snprintf(buf, size, "command line");
    else
        snprintf(buf, size, "%s (default)", ks->file[0] ? ks->file : "built-in");
    return buf;
}

static void range_text(const hs_key *key, char *buf, size_t size)
{
    const char *unit = key->type == HS_KEY_REAL ? hs_dim_si(key->dim) : "";
    const char *lo = (key->flags & HS_KEY_MIN_OPEN) ? "<" : "<=";
    const char *hi = (key->flags & HS_KEY_MAX_OPEN) ? "<" : "<=";
    const bool has_lo = isfinite(key->min), has_hi = isfinite(key->max);
    if (has_lo && has_hi)
        snprintf(buf, size, "%g %s %s %s %g%s%s", key->min, lo, key->name, hi, key->max,
                 unit[0] ? " " : "", unit);
    else if (has_lo)
        snprintf(buf, size, "%s %s %g%s%s", key->name, lo[1] ? ">=" : ">", key->min,
                 unit[0] ? " " : "", unit);
    else if (has_hi)
        snprintf(buf, size, "%s %s %g%s%s", key->name, hi, key->max, unit[0] ? " " : "", unit);
    else
        snprintf(buf, size, "any %s", key->type == HS_KEY_REAL ? hs_dim_name(key->dim) : "value");
}

static void choices_text(const hs_key *key, char *buf, size_t size)
{
    size_t used = 0;
    buf[0] = '\0';
    for (const hs_choice *c = key->choices; c->name && used < size; ++c)
        used += (size_t)snprintf(buf + used, size - used, "%s%s", used ? "|" : "", c->name);
}

static bool in_range(const hs_key *key, double v)
{
    const bool lo_ok =
        !isfinite(key->min) || ((key->flags & HS_KEY_MIN_OPEN) ? v > key->min : v >= key->min);
    const bool hi_ok =
        !isfinite(key->max) || ((key->flags & HS_KEY_MAX_OPEN) ? v < key->max : v <= key->max);
    return lo_ok && hi_ok;
}

hs_status hs_keyset_fail(const hs_keyset *ks, int k, hs_error *err, const char *fmt, ...)
{
    char where[HS_PATH_MAX + 32], what[HS_ERROR_MSG];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return hs_fail(err, HS_EINPUT, "%s: [%s] %s: %s", where_text(ks, k, where, sizeof where),
                   section_of(ks, k), ks->keys[k].name, what);
}

void hs_dirname(const char *path, char *dir, size_t size)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(dir, size, ".");
    else if (slash == path)
        snprintf(dir, size, "/");
    else
        snprintf(dir, size, "%.*s", (int)(slash - path), path);
}

void hs_resolve_path(const char *base, const char *path, char *out, size_t size)
{
    if (path[0] == '/' || path[0] == '\0' || !base || !base[0] || strcmp(base, ".") == 0)
        snprintf(out, size, "%s", path);
    else
        snprintf(out, size, "%s/%s", base, path);
}

/* Parse text into key k of the target; base resolves relative paths. */
hs_status hs_keyset_set(hs_keyset *ks, int k, const char *text, const char *base, int line,
                        hs_error *err)
{
    const hs_key *key = &ks->keys[k];
    char *slot = (char *)ks->target + key->offset;
    const int old_line = ks->line[k];
    ks->line[k] = line;
    hs_status st = HS_OK;
    char range[256];
    /* An empty value in a file or on the command line is a mistake, never
     * "unset": unset means leaving the key out (only defaults are empty) */
    if (line != 0 && text[strspn(text, " \t\r\f\v")] == '\0') {
        if (key->type == HS_KEY_CHOICE)
            choices_text(key, range, sizeof range);
        else if (key->type == HS_KEY_REAL || key->type == HS_KEY_INT)
            range_text(key, range, sizeof range);
        else
            snprintf(range, sizeof range, "a %s", key->type == HS_KEY_PATH ? "file name" : "text");
        const bool has_default = key->def && key->def[0];
        st = hs_keyset_fail(ks, k, err, "empty value; give one (%s)%s%s%s", range,
                            !key->def ? "" : " or leave the key out ",
                            has_default ? "for its default, " : (key->def ? "to keep it unset" : ""),
                            has_default ? key->def : "");
        ks->line[k] = old_line;
        return st;
    }
    switch (key->type) {
    case HS_KEY_REAL: {
        double v = NAN;
        if (text[0] != '\0') {
            hs_error why;
            if (hs_parse_quantity(text, key->dim, &v, &why) != HS_OK) {
                st = hs_keyset_fail(ks, k, err, "%s", why.msg);
                break;
            }
            if (!in_range(key, v)) {
                range_text(key, range, sizeof range);
                st = hs_keyset_fail(ks, k, err, "%s is out of range; accepted %s", text, range);
                break;
            }
        }
        memcpy(slot, &v, sizeof v);
        break;
    }
    case HS_KEY_INT: {
        char *end;
        errno = 0;
        const long v = strtol(text, &end, 10);
        while (isspace((unsigned char)*end))
            ++end;
        if (end == text || *end != '\0' || errno == ERANGE) {
            st = hs_keyset_fail(ks, k, err, "'%s' is not an integer", text);
            break;
        }
        if (!in_range(key, (double)v)) {
            range_text(key, range, sizeof range);
            st = hs_keyset_fail(ks, k, err, "%s is out of range; accepted %s", text, range);
            break;
        }
        memcpy(slot, &v, sizeof v);
        break;
    }
    case HS_KEY_CHOICE: {
        const hs_choice *c = key->choices;
        while (c->name && strcmp(c->name, text) != 0)
            ++c;
        if (!c->name) {
            choices_text(key, range, sizeof range);
            st = hs_keyset_fail(ks, k, err, "'%s' is not one of %s", text, range);
            break;
        }
        memcpy(slot, &c->value, sizeof c->value);
        break;
    }
    case HS_KEY_PATH:
        if (strlen(text) >= HS_PATH_MAX) {
            st = hs_keyset_fail(ks, k, err, "path longer than %d characters", HS_PATH_MAX - 1);
            break;
        }
        hs_resolve_path(base, text, slot, HS_PATH_MAX);
        break;
    case HS_KEY_TEXT:
        if (strlen(text) >= HS_TEXT_MAX) {
            st = hs_keyset_fail(ks, k, err, "text longer than %d characters", HS_TEXT_MAX - 1);
            break;
        }
        snprintf(slot, HS_TEXT_MAX, "%s", text);
        break;
    }
    if (st != HS_OK)
        ks->line[k] = old_line;
    return st;
}

int hs_keyset_find(const hs_keyset *ks, const char *section, const char *name)
{
    for (size_t k = 0; k < ks->n; ++k)
        if (strcmp(ks->keys[k].section, section) == 0 && strcmp(ks->keys[k].name, name) == 0)
            return (int)k;
    return -1;
}

bool hs_keyset_given(const hs_keyset *ks, int k)
{
    return k >= 0 && ks->line[k] != 0;
}

hs_status hs_keyset_init(hs_keyset *ks, const hs_key *keys, size_t n, void *target,
                         const char *default_dir, hs_error *err)
{
    if (n > HS_MAX_KEYS)
        return hs_fail(err, HS_ERUN, "key table has %zu keys, more than %d", n, HS_MAX_KEYS);
    ks->keys = keys;
    ks->n = n;
    ks->target = target;
    ks->file[0] = '\0';
    ks->section_name = NULL;
    ks->hook = NULL;
    ks->hook_data = NULL;
    for (size_t k = 0; k < n; ++k) {
        ks->line[k] = 0;
        if (keys[k].def) {
            hs_status st = hs_keyset_set(ks, (int)k, keys[k].def, default_dir, 0, err);
            if (st != HS_OK)
                return hs_wrap(err, "built-in default");
        }
    }
    return HS_OK;
}

/* inih glue. Debian's inih splits a line longer than its 200-byte buffer
 * into pieces and parses each (a long comment's tail could set a key), and
 * counts the pieces as lines. So the reader hands inih whole lines only:
 * comments are taken out first (a line starting with ';' or '#', and a ';'
 * after white space, as inih does), and a line still too long for inih's
 * buffer is refused. One handler call per physical line keeps the line
 * count exact. */
typedef struct {
    hs_lines *file;     /* from a file, or */
    const char *cursor; /* from text */
    int line;
    char text[HS_LINE_MAX];
    const char *name; /* for messages */
    hs_error *err;
    bool failed;
} ini_source;

/* The next physical line into src->text: 1, 0 at the end, -1 on an error. */
static int source_next(ini_source *src)
{
    if (src->file) {
        const int got = hs_lines_next(src->file, src->err);
        if (got > 0) {
            snprintf(src->text, sizeof src->text, "%s", src->file->text);
            src->line = src->file->line;
        }
        return got;
    }
    if (!src->cursor || !*src->cursor)
        return 0;
    const size_t n = strcspn(src->cursor, "\n");
    ++src->line;
    if (n >= sizeof src->text) {
        hs_fail(src->err, HS_EINPUT, "%s:%d: line longer than %d characters", src->name,
                src->line, (int)sizeof src->text - 1);
        return -1;
    }
    memcpy(src->text, src->cursor, n);
    src->text[n] = '\0';
    src->cursor += n + (src->cursor[n] == '\n');
    return 1;
}

static char *whole_line_reader(char *str, int num, void *stream)
{
    ini_source *src = stream;
    const int got = source_next(src);
    if (got <= 0) {
        src->failed |= got < 0;
        return NULL;
    }
    char *t = src->text;
    const char *first = t + strspn(t, " \t\r\f\v");
    if (*first == ';' || *first == '#')
        t[0] = '\0';
    for (char *q = t; *q; ++q)
        if (*q == ';' && q > t && isspace((unsigned char)q[-1])) {
            *q = '\0';
            break;
        }
    const size_t len = strlen(t);
    if (len + 2 > (size_t)num) {
        hs_fail(src->err, HS_EINPUT,
                "%s:%d: line longer than %d characters (comments aside), the INI reader's limit",
                src->name, src->line, num - 2);
        src->failed = true;
        return NULL;
    }
    memcpy(str, t, len);
    str[len] = '\n';
    str[len + 1] = '\0';
    return str;
}

int hs_ini_parse_text(const char *text, ini_handler handler, void *user)
{
    hs_error err;
    ini_source src = {.cursor = text, .name = "text", .err = &err};
    ini_allow_multiline = false;
    const int rc = ini_parse_stream(whole_line_reader, &src, handler, user);
    return src.failed ? src.line : rc;
}

typedef struct {
    ini_source src;
    hs_keyset *ks;
    char dir[HS_PATH_MAX];
    hs_error *err;
    bool failed;
    bool seen[HS_MAX_KEYS];
} ini_state;

static bool known_section(const hs_keyset *ks, const char *section)
{
    for (size_t k = 0; k < ks->n; ++k)
        if (strcmp(ks->keys[k].section, section) == 0)
            return true;
    return false;
}

static void list_sections(const hs_keyset *ks, char *buf, size_t size)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t k = 0; k < ks->n && used < size; ++k) {
        bool first = true;
        for (size_t q = 0; q < k; ++q)
            if (strcmp(ks->keys[q].section, ks->keys[k].section) == 0)
                first = false;
        if (first)
            used += (size_t)snprintf(buf + used, size - used, "%s[%s]", used ? ", " : "",
                                     ks->keys[k].section);
    }
}

void hs_keyset_list_keys(const hs_keyset *ks, const char *section, char *buf, size_t size)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t k = 0; k < ks->n && used < size; ++k)
        if (strcmp(ks->keys[k].section, section) == 0)
            used += (size_t)snprintf(buf + used, size - used, "%s%s", used ? ", " : "",
                                     ks->keys[k].name);
}

static int ini_handler_fn(void *user, const char *section, const char *name, const char *value)
{
    ini_state *s = user;
    if (s->failed)
        return 1;
    hs_keyset *ks = s->ks;
    const int line = s->src.line;
    char list[512];
    if (!known_section(ks, section)) {
        if (ks->hook) {
            if (ks->hook(ks, section, name, value, line, s->dir, s->err) == HS_OK)
                return 1;
            s->failed = true;
            return 0;
        }
        list_sections(ks, list, sizeof list);
        hs_fail(s->err, HS_EINPUT, "%s:%d: [%s]: unknown section; known: %s", ks->file, line,
                section, list);
        s->failed = true;
        return 0;
    }
    const int k = hs_keyset_find(ks, section, name);
    if (k < 0) {
        hs_keyset_list_keys(ks, section, list, sizeof list);
        hs_fail(s->err, HS_EINPUT, "%s:%d: [%s] %s: unknown key; [%s] takes %s", ks->file, line,
                section, name, section, list);
        s->failed = true;
        return 0;
    }
    if (s->seen[k]) {
        hs_fail(s->err, HS_EINPUT, "%s:%d: [%s] %s: set twice (first on line %d)", ks->file,
                line, section, name, ks->line[k]);
        s->failed = true;
        return 0;
    }
    s->seen[k] = true;
    if (hs_keyset_set(ks, k, value, s->dir, line, s->err) != HS_OK) {
        s->failed = true;
        return 0;
    }
    return 1;
}

hs_status hs_keyset_load(hs_keyset *ks, const char *path, hs_error *err)
{
    ini_state s = {.ks = ks, .err = err, .failed = false};
    snprintf(ks->file, sizeof ks->file, "%s", path);
    hs_dirname(path, s.dir, sizeof s.dir);
    hs_lines lines;
    hs_status st = hs_lines_open(&lines, path, err);
    if (st != HS_OK)
        return st;
    s.src = (ini_source){.file = &lines, .name = path, .err = err};
    ini_allow_multiline = false;
    const int rc = ini_parse_stream(whole_line_reader, &s.src, ini_handler_fn, &s);
    hs_lines_close(&lines);
    if (s.failed || s.src.failed)
        return HS_EINPUT;
    if (rc > 0)
        return hs_fail(err, HS_EINPUT,
                       "%s:%d: malformed line: expected 'key = value' or '[section]'", path, rc);
    if (rc < 0)
        return hs_fail(err, HS_EINPUT, "%s: cannot read", path);
    for (size_t k = 0; k < ks->n; ++k)
        if (!ks->keys[k].def && ks->line[k] == 0)
            return hs_fail(err, HS_EINPUT, "%s: [%s] %s: required key missing", path,
                           ks->keys[k].section, ks->keys[k].name);
    return HS_OK;
}

hs_status hs_keyset_override(hs_keyset *ks, const char *assignment, hs_error *err)
{
    const char *eq = strchr(assignment, '=');
    const char *dot = NULL;
    for (const char *c = assignment; eq && c < eq; ++c)
        if (*c == '.')
            dot = c;
    if (!eq || !dot)
        return hs_fail(err, HS_EINPUT, "command line: '%s': expected section.key=value",
                       assignment);
    char section[128], name[64];
    snprintf(section, sizeof section, "%.*s", (int)(dot - assignment), assignment);
    snprintf(name, sizeof name, "%.*s", (int)(eq - dot - 1), dot + 1);
    const char *value = eq + 1;
    while (isspace((unsigned char)*value))
        ++value;
    const int k = hs_keyset_find(ks, section, name);
    if (k < 0 && !known_section(ks, section) && ks->hook)
        return ks->hook(ks, section, name, value, -1, ".", err);
    if (k < 0) {
        char list[512];
        if (!known_section(ks, section)) {
            list_sections(ks, list, sizeof list);
            return hs_fail(err, HS_EINPUT, "command line: [%s]: unknown section; known: %s",
                           section, list);
        }
        hs_keyset_list_keys(ks, section, list, sizeof list);
        return hs_fail(err, HS_EINPUT, "command line: [%s] %s: unknown key; [%s] takes %s", section,
                       name, section, list);
    }
    return hs_keyset_set(ks, k, value, ".", -1, err);
}

static size_t format_value(const hs_key *key, const void *target, char *buf, size_t size)
{
    const char *slot = (const char *)target + key->offset;
    switch (key->type) {
    case HS_KEY_REAL: {
        double v;
        memcpy(&v, slot, sizeof v);
        if (isnan(v)) {
            buf[0] = '\0';
            return 0;
        }
        return (size_t)snprintf(buf, size, "%.17g", v);
    }
    case HS_KEY_INT: {
        long v;
        memcpy(&v, slot, sizeof v);
        return (size_t)snprintf(buf, size, "%ld", v);
    }
    case HS_KEY_CHOICE: {
        int v;
        memcpy(&v, slot, sizeof v);
        for (const hs_choice *c = key->choices; c->name; ++c)
            if (c->value == v)
                return (size_t)snprintf(buf, size, "%s", c->name);
        return (size_t)snprintf(buf, size, "?");
    }
    case HS_KEY_PATH:
    case HS_KEY_TEXT:
        return (size_t)snprintf(buf, size, "%s", slot);
    }
    return 0;
}

char *hs_keyset_echo(const hs_keyset *ks)
{
    size_t cap = 4096, used = 0;
    char *out = malloc(cap);
    if (!out)
        return NULL;
    out[0] = '\0';
    const char *section = "";
    for (size_t k = 0; k < ks->n; ++k) {
        const hs_key *key = &ks->keys[k];
        char value[HS_PATH_MAX + 64], line[HS_PATH_MAX + 256];
        format_value(key, ks->target, value, sizeof value);
        int len = 0;
        if (strcmp(section, section_of(ks, (int)k)) != 0) {
            section = section_of(ks, (int)k);
            len += snprintf(line, sizeof line, "%s[%s]\n", k ? "\n" : "", section);
        }
        const char *unit = key->type == HS_KEY_REAL ? hs_dim_si(key->dim) : "";
        if (value[0])
            len += snprintf(line + len, sizeof line - (size_t)len, "%s = %s%s%s\n", key->name,
                            value, unit[0] ? " " : "", unit);
        else /* unset: a comment, since an empty value does not parse */
            len += snprintf(line + len, sizeof line - (size_t)len, "; %s (unset)\n", key->name);
        if (used + (size_t)len + 1 > cap) {
            cap = 2 * cap + (size_t)len;
            char *grown = realloc(out, cap);
            if (!grown) {
                free(out);
                return NULL;
            }
            out = grown;
        }
        memcpy(out + used, line, (size_t)len + 1);
        used += (size_t)len;
    }
    return out;
}

void hs_keyset_describe(const hs_key *keys, size_t n, FILE *out)
{
    for (size_t k = 0; k < n; ++k) {
        const hs_key *key = &keys[k];
        char range[256] = "";
        if (key->type == HS_KEY_REAL || key->type == HS_KEY_INT)
            range_text(key, range, sizeof range);
        else if (key->type == HS_KEY_CHOICE)
            choices_text(key, range, sizeof range);
        fprintf(out, "  %s.%-16s %-28s default: %s%s%s\n", key->section, key->name, range,
                key->def ? (key->def[0] ? key->def : "(unset)") : "(required)",
                key->help ? "  - " : "", key->help ? key->help : "");
    }
}
