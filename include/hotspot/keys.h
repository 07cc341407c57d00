/* Table-driven INI keys (DESIGN §4): one table per file kind names every
 * section and key with its type, unit dimension, default and accepted range.
 * The same table parses the INI file (inih), applies `section.key=value`
 * overrides, checks ranges, rejects unknown keys and echoes the resolved
 * configuration, so parsing and echo can never disagree. */
#ifndef HOTSPOT_KEYS_H
#define HOTSPOT_KEYS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "hotspot/error.h"
#include "hotspot/units.h"

enum { HS_PATH_MAX = 1024, HS_TEXT_MAX = 256, HS_MAX_KEYS = 96 };

typedef enum {
    HS_KEY_REAL,   /* double, with a unit dimension; "" default means unset (NaN) */
    HS_KEY_INT,    /* long */
    HS_KEY_CHOICE, /* int, the value of the chosen hs_choice */
    HS_KEY_PATH,   /* char[HS_PATH_MAX], resolved against the file's folder */
    HS_KEY_TEXT,   /* char[HS_TEXT_MAX] */
} hs_key_type;

enum { HS_KEY_MIN_OPEN = 1u, HS_KEY_MAX_OPEN = 2u };

typedef struct {
    const char *name;
    int value;
} hs_choice;

typedef struct {
    const char *section;
    const char *name;
    hs_key_type type;
    hs_dim dim;
    const char *def;          /* default text; NULL: the key is required */
    double min, max;          /* accepted range, REAL and INT */
    unsigned flags;           /* HS_KEY_MIN_OPEN, HS_KEY_MAX_OPEN */
    const hs_choice *choices; /* CHOICE: terminated by a {NULL, 0} entry */
    size_t offset;            /* of the value in the target struct */
    const char *help;
} hs_key;

typedef struct hs_keyset hs_keyset;

/* Called for a section the table does not name (e.g. [region.NAME]): set
 * name = value there (line > 0 in ks->file, -1 for the command line, paths
 * relative to dir), or fail with "unknown section". */
typedef hs_status (*hs_section_hook)(hs_keyset *ks, const char *section, const char *name,
                                     const char *value, int line, const char *dir,
                                     hs_error *err);

struct hs_keyset {
    const hs_key *keys;
    size_t n;
    void *target;
    char file[HS_PATH_MAX]; /* the INI file read, "" if none */
    int line[HS_MAX_KEYS];  /* per key: > 0 line in file, 0 default, -1 command line */
    const char *section_name; /* for a repeated section's instance: its real name */
    hs_section_hook hook;     /* sections outside the table, or NULL */
    void *hook_data;
};

/* Bind a table to a target struct and apply every default; relative path
 * defaults resolve against default_dir. */
hs_status hs_keyset_init(hs_keyset *ks, const hs_key *keys, size_t n, void *target,
                         const char *default_dir, hs_error *err);

/* Read an INI file over the defaults. */
hs_status hs_keyset_load(hs_keyset *ks, const char *path, hs_error *err);

/* Apply one "section.key=value" override (paths relative to the cwd). */
hs_status hs_keyset_override(hs_keyset *ks, const char *assignment, hs_error *err);

/* Set key k from text as if read at line of ks->file (the hook's tool). */
hs_status hs_keyset_set(hs_keyset *ks, int k, const char *text, const char *base, int line,
                        hs_error *err);

/* Index of a key, or -1. */
int hs_keyset_find(const hs_keyset *ks, const char *section, const char *name);

/* Fail with "file:line: [section] name: <message>" for key index k, so that
 * checks across keys can name where the offending value came from. */
hs_status hs_keyset_fail(const hs_keyset *ks, int k, hs_error *err, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* Was the key given (file or command line) rather than defaulted? */
bool hs_keyset_given(const hs_keyset *ks, int k);

/* The resolved configuration, every key in SI, as INI text (malloc'd). */
char *hs_keyset_echo(const hs_keyset *ks);

/* inih's ini_parse_string over text (such as an echo), with the comments
 * taken out and whole lines only, as for files; returns inih's code (0, or
 * the first bad line). */
int hs_ini_parse_text(const char *text,
                      int (*handler)(void *user, const char *section, const char *name,
                                     const char *value),
                      void *user);

/* The list of a section's keys, for messages. */
void hs_keyset_list_keys(const hs_keyset *ks, const char *section, char *buf, size_t size);

/* Print a table of the keys (for --help). */
void hs_keyset_describe(const hs_key *keys, size_t n, FILE *out);

/* Directory part of a path into dir ("." if none). */
void hs_dirname(const char *path, char *dir, size_t size);

/* Resolve a path against a base folder (absolute paths unchanged). */
void hs_resolve_path(const char *base, const char *path, char *out, size_t size);

#endif
