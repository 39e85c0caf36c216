/*
 * objcheck.c - validation pass over OBJ files, see objcheck.h.
 */
#include "objcheck.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define OBJ_LINE_MAX (64 * 1024)

typedef struct checker {
    const char *path;
    long line;
    char *err;
    size_t errlen;
    long nv, nt, nn;   /* v, vt, vn defined so far */
} checker;

static int fail(checker *c, const char *fmt, ...)
{
    va_list ap;
    int n;
    if (!c->err || c->errlen == 0)
        return -1;
    n = snprintf(c->err, c->errlen, "%s:%ld: ", c->path, c->line);
    if (n >= 0 && (size_t)n < c->errlen) {
        va_start(ap, fmt);
        vsnprintf(c->err + n, c->errlen - (size_t)n, fmt, ap);
        va_end(ap);
    }
    return -1;
}

static char *next_token(char **s)
{
    char *p = *s, *t;
    while (*p && isspace((unsigned char)*p))
        p++;
    if (!*p) {
        *s = p;
        return NULL;
    }
    t = p;
    while (*p && !isspace((unsigned char)*p))
        p++;
    if (*p)
        *p++ = '\0';
    *s = p;
    return t;
}

static int check_number(checker *c, const char *key, const char *tok)
{
    char *end;
    double v;
    errno = 0;
    v = strtod(tok, &end);
    if (end == tok || *end != '\0')
        return fail(c, "'%s': '%s' is not a number", key, tok);
    if (!isfinite(v))
        return fail(c, "'%s': '%s' is not finite", key, tok);
    if (fabs(v) > FLT_MAX)
        return fail(c, "'%s': '%s' is too large for a float", key, tok);
    return 0;
}

static int check_numbers(checker *c, const char *key, char **rest, int lo, int hi)
{
    int n = 0;
    char *tok;
    while ((tok = next_token(rest)) != NULL) {
        if (n == hi)
            return fail(c, "'%s' takes at most %d numbers", key, hi);
        if (check_number(c, key, tok))
            return -1;
        n++;
    }
    if (n < lo)
        return fail(c, "'%s' takes at least %d numbers, got %d", key, lo, n);
    return 0;
}

/* One index of a reference: a non-zero integer within 1..count or
 * -count..-1. */
static int check_index(checker *c, const char *what, const char *s, size_t len,
                       long count, const char *ref)
{
    char buf[32];
    char *end;
    long v;
    if (len == 0 || len >= sizeof buf)
        return fail(c, "bad %s index in '%s'", what, ref);
    memcpy(buf, s, len);
    buf[len] = '\0';
    errno = 0;
    v = strtol(buf, &end, 10);
    if (*end != '\0' || errno == ERANGE || (!isdigit((unsigned char)buf[0]) && buf[0] != '-'))
        return fail(c, "bad %s index in '%s'", what, ref);
    if (v == 0)
        return fail(c, "%s index 0 in '%s' (OBJ indices start at 1)", what, ref);
    if (v > count || v < -count)
        return fail(c, "%s index %ld in '%s' is out of range: %ld %s defined so far",
                    what, v, ref, count,
                    count == 1 ? what : what[0] == 'v' ? "vertices"
                    : what[0] == 'n' ? "normals" : "texture coordinates");
    return 0;
}

/* f/l/p: at least min references, all of one form. */
static int check_refs(checker *c, const char *key, char **rest, int min)
{
    char *tok;
    int n = 0, form = -1;
    while ((tok = next_token(rest)) != NULL) {
        const char *s1 = strchr(tok, '/');
        const char *s2 = s1 ? strchr(s1 + 1, '/') : NULL;
        int f;
        if (s2 && strchr(s2 + 1, '/'))
            return fail(c, "bad reference '%s'", tok);
        if (check_index(c, "vertex", tok, s1 ? (size_t)(s1 - tok) : strlen(tok), c->nv, tok))
            return -1;
        f = 0;
        if (s1) {
            size_t tlen = s2 ? (size_t)(s2 - s1 - 1) : strlen(s1 + 1);
            if (tlen > 0) {
                if (check_index(c, "texture coordinate", s1 + 1, tlen, c->nt, tok))
                    return -1;
                f |= 1;
            } else if (!s2) {
                return fail(c, "bad reference '%s'", tok);
            }
            if (s2) {
                if (check_index(c, "normal", s2 + 1, strlen(s2 + 1), c->nn, tok))
                    return -1;
                f |= 2;
            }
        }
        if (form >= 0 && f != form)
            return fail(c, "'%s' mixes reference forms ('%s')", key, tok);
        form = f;
        n++;
    }
    if (n < min)
        return fail(c, "'%s' needs at least %d vertices, got %d", key, min, n);
    return 0;
}

int fp_obj_check(const char *path, long *nfaces, char *err, size_t errlen)
{
    checker c;
    FILE *f;
    char *line;
    long faces = 0;
    int rc = 0;

    memset(&c, 0, sizeof c);
    c.path = path;
    c.err = err;
    c.errlen = errlen;
    if (err && errlen)
        err[0] = '\0';
    f = fopen(path, "rb");
    if (!f)
        return fail(&c, "cannot open: %s", strerror(errno));
    line = (char *)malloc(OBJ_LINE_MAX + 2);
    if (!line) {
        fclose(f);
        return fail(&c, "out of memory");
    }
    while (rc == 0 && fgets(line, OBJ_LINE_MAX + 2, f)) {
        size_t len = strlen(line);
        char *rest = line, *key, *hash;
        c.line++;
        if (len > OBJ_LINE_MAX) {
            rc = fail(&c, "line longer than %d bytes", OBJ_LINE_MAX);
            break;
        }
        hash = strchr(line, '#');
        if (hash)
            *hash = '\0';
        key = next_token(&rest);
        if (!key)
            continue;
        if (strcmp(key, "v") == 0) {
            rc = check_numbers(&c, key, &rest, 3, 7);
            if (rc == 0 && ++c.nv > INT_MAX / 4)
                rc = fail(&c, "too many vertices");
        } else if (strcmp(key, "vn") == 0) {
            rc = check_numbers(&c, key, &rest, 3, 3);
            if (rc == 0 && ++c.nn > INT_MAX / 4)
                rc = fail(&c, "too many normals");
        } else if (strcmp(key, "vt") == 0) {
            rc = check_numbers(&c, key, &rest, 1, 3);
            if (rc == 0 && ++c.nt > INT_MAX / 4)
                rc = fail(&c, "too many texture coordinates");
        } else if (strcmp(key, "f") == 0) {
            rc = check_refs(&c, key, &rest, 3);
            faces++;
        } else if (strcmp(key, "l") == 0) {
            rc = check_refs(&c, key, &rest, 2);
        } else if (strcmp(key, "p") == 0) {
            rc = check_refs(&c, key, &rest, 1);
        }
    }
    if (rc == 0 && ferror(f))
        rc = fail(&c, "read error");
    free(line);
    fclose(f);
    if (rc == 0 && nfaces)
        *nfaces = faces;
    return rc;
}
