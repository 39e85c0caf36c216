/*
 * opts.c - the tools' option parser and error convention, see opts.h.
 */
#include "opts.h"

#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef FASTPHONG_VERSION
#define FASTPHONG_VERSION "unknown"
#endif

static const char *g_tool = "fastphong";

void fp_cli_set_tool(const char *tool)
{
    if (tool && *tool)
        g_tool = tool;
}

const char *fp_cli_tool(void)
{
    return g_tool;
}

const char *fp_cli_version(void)
{
    return FASTPHONG_VERSION;
}

void fp_cli_verror(const char *fmt, va_list ap)
{
    fprintf(stderr, "%s: ", g_tool);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
}

void fp_cli_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fp_cli_verror(fmt, ap);
    va_end(ap);
}

/* ---- values ---------------------------------------------------------------- */

int fp_cli_parse_int(const char *s, long min, long max, int *out)
{
    char *end;
    long v;
    if (!s || !*s || (*s != '-' && *s != '+' && (*s < '0' || *s > '9')))
        return -1;
    errno = 0;
    v = strtol(s, &end, 10);
    if (*end != '\0' || errno == ERANGE || v < min || v > max || v < INT_MIN ||
        v > INT_MAX)
        return -1;
    *out = (int)v;
    return 0;
}

int fp_cli_parse_number(const char *s, double min, double max, double *out)
{
    char *end;
    double v;
    if (!s || !*s || *s == ' ' || *s == '\t')
        return -1;
    errno = 0;
    v = strtod(s, &end);
    if (end == s || *end != '\0' || !isfinite(v))
        return -1;
    /* a float must hold it: no overflow, no non-zero value flushed to 0 */
    if (fabs(v) > FLT_MAX || (v != 0.0 && fabs(v) < FLT_MIN))
        return -1;
    if (v < min || v > max)
        return -1;
    *out = v;
    return 0;
}

int fp_cli_parse_size(const char *s, int min, int max, int *w, int *h)
{
    const char *x;
    char buf[32];
    size_t n;
    int a, b;
    if (!s || !(x = strchr(s, 'x')))
        return -1;
    n = (size_t)(x - s);
    if (n == 0 || n >= sizeof buf)
        return -1;
    memcpy(buf, s, n);
    buf[n] = '\0';
    if (buf[0] == '+' || buf[0] == '-' || x[1] == '+' || x[1] == '-')
        return -1;
    if (fp_cli_parse_int(buf, min, max, &a) || fp_cli_parse_int(x + 1, min, max, &b))
        return -1;
    *w = a;
    *h = b;
    return 0;
}

int fp_cli_parse_int_list(const char *s, long min, long max, int *out,
                          int maxn, int *n)
{
    char buf[32];
    int count = 0;
    if (!s || !*s)
        return -1;
    for (;;) {
        const char *c = strchr(s, ',');
        size_t len = c ? (size_t)(c - s) : strlen(s);
        if (len == 0 || len >= sizeof buf || count == maxn)
            return -1;
        memcpy(buf, s, len);
        buf[len] = '\0';
        if (fp_cli_parse_int(buf, min, max, &out[count]))
            return -1;
        count++;
        if (!c)
            break;
        s = c + 1;
    }
    *n = count;
    return 0;
}

/* ---- usage ------------------------------------------------------------------- */

static void print_range(FILE *to, const fp_opt *o)
{
    if (o->type == FP_OPT_INT || o->type == FP_OPT_SIZE)
        fprintf(to, " [%.0f..%.0f]", o->min, o->max);
    else if (o->type == FP_OPT_NUMBER)
        fprintf(to, " [%g..%g]", o->min, o->max);
}

void fp_cli_usage(const fp_cli *cli, FILE *to)
{
    const fp_opt *const *t;
    fprintf(to, "usage: %s %s\n", cli->tool, cli->synopsis ? cli->synopsis : "[options]");
    if (cli->about)
        fprintf(to, "%s\n", cli->about);
    fprintf(to, "options:\n");
    for (t = cli->tables; t && *t; t++) {
        const fp_opt *o;
        for (o = *t; o->name; o++) {
            char head[64];
            const char *h = o->help ? o->help : "";
            int n = snprintf(head, sizeof head, "  %s%s%s", o->name,
                             o->metavar ? " " : "", o->metavar ? o->metavar : "");
            fprintf(to, "%s%*s", head, n < 24 ? 24 - n : 1, "");
            /* continuation lines of the help are indented */
            while (*h) {
                const char *nl = strchr(h, '\n');
                int len = nl ? (int)(nl - h) : (int)strlen(h);
                fprintf(to, "%.*s", len, h);
                h += len;
                if (*h == '\n') {
                    h++;
                    fprintf(to, "\n%24s", "");
                }
            }
            if (o->type == FP_OPT_CHOICE && o->choices) {
                const char *const *c;
                fprintf(to, " (");
                for (c = o->choices; *c; c++)
                    fprintf(to, "%s%s", c == o->choices ? "" : " | ", *c);
                fprintf(to, ")");
            } else {
                print_range(to, o);
            }
            fputc('\n', to);
        }
    }
    fprintf(to, "  --help                this text\n"
                "  --version             the version\n");
    if (cli->epilog)
        fprintf(to, "%s\n", cli->epilog);
    fprintf(to, "Exit status: 0 success, 1 failure (bad input file, error while\n"
                "running), 2 usage error, 3 an input file does not exist.\n");
}

/* ---- parsing ------------------------------------------------------------------ */

static const fp_opt *find_opt(const fp_cli *cli, const char *name, size_t len)
{
    const fp_opt *const *t;
    for (t = cli->tables; t && *t; t++) {
        const fp_opt *o;
        for (o = *t; o->name; o++)
            if (strlen(o->name) == len && strncmp(o->name, name, len) == 0)
                return o;
    }
    return NULL;
}

static int set_value(const fp_opt *o, const char *v)
{
    switch (o->type) {
    case FP_OPT_FLAG:
        *(int *)o->dest = 1;
        return 0;
    case FP_OPT_STRING:
        *(const char **)o->dest = v;
        return 0;
    case FP_OPT_PATH:
        if (!*v)
            return -1;
        *(const char **)o->dest = v;
        return 0;
    case FP_OPT_INT:
        return fp_cli_parse_int(v, (long)o->min, (long)o->max, (int *)o->dest);
    case FP_OPT_NUMBER:
        return fp_cli_parse_number(v, o->min, o->max, (double *)o->dest);
    case FP_OPT_SIZE: {
        int *wh = (int *)o->dest;
        return fp_cli_parse_size(v, (int)o->min, (int)o->max, &wh[0], &wh[1]);
    }
    case FP_OPT_CHOICE: {
        int i;
        for (i = 0; o->choices && o->choices[i]; i++)
            if (strcmp(o->choices[i], v) == 0) {
                *(int *)o->dest = i;
                return 0;
            }
        return -1;
    }
    }
    return -1;
}

static void bad_value(const fp_opt *o, const char *v)
{
    const char *what = "";
    switch (o->type) {
    case FP_OPT_PATH: what = "a non-empty path"; break;
    case FP_OPT_INT: what = "an integer"; break;
    case FP_OPT_NUMBER: what = "a finite number a float can hold"; break;
    case FP_OPT_SIZE: what = "WxH, integers"; break;
    case FP_OPT_CHOICE: what = "one of"; break;
    default: break;
    }
    fprintf(stderr, "%s: bad value '%s' for %s: want %s", g_tool, v, o->name, what);
    if (o->type == FP_OPT_CHOICE && o->choices) {
        const char *const *c;
        for (c = o->choices; *c; c++)
            fprintf(stderr, " %s", *c);
    } else if (o->type == FP_OPT_INT || o->type == FP_OPT_SIZE) {
        fprintf(stderr, " in %.0f..%.0f", o->min, o->max);
    } else if (o->type == FP_OPT_NUMBER) {
        fprintf(stderr, " in [%g, %g]", o->min, o->max);
    }
    fputc('\n', stderr);
}

int fp_cli_parse(const fp_cli *cli, int argc, char **argv)
{
    int i, npos = 0, only_pos = 0;
    fp_cli_set_tool(cli->tool);
    if (cli->npositional)
        *cli->npositional = 0;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *eq, *v;
        const fp_opt *o;
        size_t len;
        if (!only_pos && strcmp(a, "--") == 0) {
            only_pos = 1;
            continue;
        }
        if (only_pos || a[0] != '-' || a[1] == '\0') {
            if (npos >= cli->max_positional) {
                fp_cli_error("unexpected argument '%s' (see --help)", a);
                return FP_EXIT_USAGE;
            }
            cli->positional[npos++] = a;
            if (cli->npositional)
                *cli->npositional = npos;
            continue;
        }
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            fp_cli_usage(cli, stdout);
            return FP_EXIT_OK;
        }
        if (strcmp(a, "--version") == 0) {
            printf("%s (fastphong %s)\n", cli->tool, FASTPHONG_VERSION);
            return FP_EXIT_OK;
        }
        eq = strchr(a, '=');
        len = eq ? (size_t)(eq - a) : strlen(a);
        o = find_opt(cli, a, len);
        if (!o) {
            fp_cli_error("unknown option '%.*s' (see --help)", (int)len, a);
            return FP_EXIT_USAGE;
        }
        if (o->type == FP_OPT_FLAG) {
            if (eq) {
                fp_cli_error("%s takes no value", o->name);
                return FP_EXIT_USAGE;
            }
            v = "";
        } else if (eq) {
            v = eq + 1;
        } else if (i + 1 < argc) {
            v = argv[++i];
        } else {
            fp_cli_error("%s needs a value (%s)", o->name,
                         o->metavar ? o->metavar : "VALUE");
            return FP_EXIT_USAGE;
        }
        if (set_value(o, v) != 0) {
            bad_value(o, v);
            return FP_EXIT_USAGE;
        }
        if (o->given)
            *o->given = 1;
    }
    return -1;
}
