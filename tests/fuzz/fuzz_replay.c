/*
 * fuzz_replay.c - runs the libFuzzer harness (fuzz_api.c) over files, so
 * the seed corpus and saved reproducers run as a plain test with any C
 * compiler and no libFuzzer.
 *
 *   fuzz_replay [-n] PATH...  each PATH a file or a directory (its regular
 *                             files, in name order, not recursing)
 *
 * Each input runs in a child process, so one failing input (a check or a
 * sanitizer aborts) does not hide the others; all failures are listed at
 * the end.  -n runs everything in this process instead (for a debugger).
 * Exit 0 when every input passed, 1 on failures, I/O errors or when no
 * input was found.
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int no_fork;
static int failures;

static int run_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    uint8_t *buf = NULL;
    size_t n = 0, cap = 0;
    if (!f) { perror(path); return -1; }
    for (;;) {
        size_t got;
        if (n == cap) {
            uint8_t *nb;
            cap = cap ? 2 * cap : 4096;
            nb = (uint8_t *)realloc(buf, cap);
            if (!nb) { fclose(f); free(buf); return -1; }
            buf = nb;
        }
        got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0) break;
    }
    if (ferror(f)) { perror(path); fclose(f); free(buf); return -1; }
    fclose(f);
    fprintf(stderr, "running %s (%zu bytes)\n", path, n);
    if (no_fork) {
        LLVMFuzzerTestOneInput(buf, n);
    } else {
        pid_t pid;
        int st = 0;
        fflush(NULL);
        pid = fork();
        if (pid < 0) { perror("fork"); free(buf); return -1; }
        if (pid == 0) {
            LLVMFuzzerTestOneInput(buf, n);
            fflush(NULL);
            _exit(0);
        }
        if (waitpid(pid, &st, 0) < 0) { perror("waitpid"); free(buf); return -1; }
        if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
            if (WIFSIGNALED(st))
                fprintf(stderr, "FAILED %s (signal %d)\n", path, WTERMSIG(st));
            else
                fprintf(stderr, "FAILED %s (exit status %d)\n", path, WEXITSTATUS(st));
            failures++;
        }
    }
    free(buf);
    return 1;
}

static int cmp(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static int run_dir(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char **names = NULL;
    size_t n = 0, cap = 0, i;
    int ran = 0;
    if (!d) { perror(dir); return -1; }
    while ((e = readdir(d)) != NULL) {
        char *p;
        struct stat sb;
        if (e->d_name[0] == '.') continue;
        p = (char *)malloc(strlen(dir) + strlen(e->d_name) + 2);
        if (!p) { closedir(d); return -1; }
        sprintf(p, "%s/%s", dir, e->d_name);
        if (stat(p, &sb) != 0 || !S_ISREG(sb.st_mode)) { free(p); continue; }
        if (n == cap) {
            char **nn;
            cap = cap ? 2 * cap : 64;
            nn = (char **)realloc(names, cap * sizeof *names);
            if (!nn) { free(p); closedir(d); return -1; }
            names = nn;
        }
        names[n++] = p;
    }
    closedir(d);
    qsort(names, n, sizeof *names, cmp);
    for (i = 0; i < n; i++) {
        int r = run_file(names[i]);
        if (r < 0) ran = -1;
        else if (ran >= 0) ran += r;
        free(names[i]);
    }
    free(names);
    return ran;
}

int main(int argc, char **argv)
{
    int i, total = 0, bad = 0;
    int first = 1;
    if (argc > 1 && strcmp(argv[1], "-n") == 0) { no_fork = 1; first = 2; }
    if (argc <= first) {
        fprintf(stderr, "usage: %s [-n] FILE-OR-DIR...\n", argv[0]);
        return 1;
    }
    for (i = first; i < argc; i++) {
        struct stat sb;
        int r;
        if (stat(argv[i], &sb) != 0) { perror(argv[i]); bad = 1; continue; }
        r = S_ISDIR(sb.st_mode) ? run_dir(argv[i]) : run_file(argv[i]);
        if (r < 0) bad = 1; else total += r;
    }
    fprintf(stderr, "fuzz_replay: %d input(s) ran, %d failed\n", total, failures);
    return bad || failures || total == 0 ? 1 : 0;
}
