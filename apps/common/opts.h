/*
 * opts.h - the one command-line convention of every fastphong tool (the
 * apps, the viewer and the bench programs), in C99 with libc only.
 *
 *   --help      usage on stdout, exit 0
 *   --version   "TOOL (fastphong VERSION)" on stdout, exit 0
 *   --name V    and --name=V both give an option its value
 *   errors      on stderr as "TOOL: message"
 *   exit status FP_EXIT_OK 0, FP_EXIT_FAILURE 1 (runtime failure, bad input
 *               file), FP_EXIT_USAGE 2 (bad command line), FP_EXIT_NOINPUT 3
 *               (an input file does not exist)
 *
 * A tool describes its options in a table of fp_opt (ended by an entry
 * whose name is NULL); fp_cli_parse() checks every value completely (whole
 * string, range, float representability) before the tool does any work.
 */
#ifndef FASTPHONG_APPS_OPTS_H
#define FASTPHONG_APPS_OPTS_H

#include <stdarg.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
    FP_EXIT_OK = 0,
    FP_EXIT_FAILURE = 1,
    FP_EXIT_USAGE = 2,
    FP_EXIT_NOINPUT = 3
};

typedef enum fp_opt_type {
    FP_OPT_FLAG,    /* int *dest = 1                                        */
    FP_OPT_STRING,  /* const char **dest, any string (may be empty)          */
    FP_OPT_PATH,    /* const char **dest, a non-empty string                 */
    FP_OPT_INT,     /* int *dest, decimal integer in [min, max]              */
    FP_OPT_NUMBER,  /* double *dest, finite, in [min, max], representable as
                     * a float (no overflow, and no non-zero value that
                     * flushes to zero)                                      */
    FP_OPT_SIZE,    /* int dest[2], "WxH", each an integer in [min, max]     */
    FP_OPT_CHOICE   /* int *dest, index of the value in choices             */
} fp_opt_type;

typedef struct fp_opt {
    const char *name;              /* "--size"; NULL ends a table          */
    fp_opt_type type;
    void *dest;
    const char *metavar;           /* "WxH" in --help (NULL for flags)     */
    const char *help;              /* one line or more ('\n' separated)    */
    double min, max;               /* INT, NUMBER, SIZE                    */
    const char *const *choices;    /* CHOICE: NULL-terminated names        */
    int *given;                    /* optional: set to 1 when given        */
} fp_opt;

typedef struct fp_cli {
    const char *tool;              /* "fastphong-render"                   */
    const char *synopsis;          /* after the tool name: "[options] A B" */
    const char *about;             /* printed before the options, or NULL  */
    const char *epilog;            /* printed after the options, or NULL   */
    const fp_opt *const *tables;   /* option tables, NULL-terminated       */
    const char **positional;       /* room for max_positional arguments    */
    int max_positional;
    int *npositional;              /* how many were given (may be NULL)    */
} fp_cli;

/* Parses argv.  Returns -1 when the tool should go on; otherwise the exit
 * status to return at once: FP_EXIT_OK after --help or --version (printed
 * on stdout), FP_EXIT_USAGE after a usage error (message on stderr).
 * Also records the tool name for fp_cli_error().                          */
int fp_cli_parse(const fp_cli *cli, int argc, char **argv);

/* Prints the usage text of cli to `to`. */
void fp_cli_usage(const fp_cli *cli, FILE *to);

/* "TOOL: message\n" on stderr (TOOL as given to the last fp_cli_parse(),
 * or set with fp_cli_set_tool()). */
void fp_cli_set_tool(const char *tool);
const char *fp_cli_tool(void);
void fp_cli_error(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;
void fp_cli_verror(const char *fmt, va_list ap);

/* Value checks used by the parser, for tools with values of their own.
 * Each returns 0 when the whole string is a valid value, -1 otherwise.    */
int fp_cli_parse_int(const char *s, long min, long max, int *out);
int fp_cli_parse_number(const char *s, double min, double max, double *out);
int fp_cli_parse_size(const char *s, int min, int max, int *w, int *h);
/* Comma-separated integers in [min, max], at most maxn of them. */
int fp_cli_parse_int_list(const char *s, long min, long max, int *out,
                          int maxn, int *n);

/* The project's version string ("0.1.0"). */
const char *fp_cli_version(void);

#ifdef __cplusplus
}
#endif
#endif
