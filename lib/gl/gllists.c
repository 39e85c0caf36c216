/*
 * gllists.c - display lists (GL 1.1 sec. 5.4).
 *
 * A list is a chain of recorded commands: the generated entry point of
 * each compilable command copies its arguments (and the arrays they point
 * to) into an fpgl_cmd and, under GL_COMPILE_AND_EXECUTE, also runs it.
 * glCallList replays a chain through the same execution path; nesting is
 * limited to FPGL_MAX_LIST_NESTING (GL's minimum, 64).
 */
#include "glcontext.h"
#include <stdlib.h>
#include <string.h>

static fpgl_list *find(fpgl_ctx *c, GLuint name)
{
    int i;
    for (i = 0; i < c->nlists; i++)
        if (c->lists[i].name == name) return &c->lists[i];
    return NULL;
}

static void free_cmds(fpgl_cmd *h)
{
    while (h) {
        fpgl_cmd *n = h->next;
        free(h);
        h = n;
    }
}

static fpgl_list *make(fpgl_ctx *c, GLuint name)
{
    fpgl_list *l = find(c, name);
    if (l) return l;
    if (c->nlists == c->cap_lists) {
        int cap = c->cap_lists ? 2 * c->cap_lists : 16;
        fpgl_list *n = (fpgl_list *)realloc(c->lists, (size_t)cap * sizeof *n);
        if (!n) return NULL;
        c->lists = n;
        c->cap_lists = cap;
    }
    l = &c->lists[c->nlists++];
    memset(l, 0, sizeof *l);
    l->name = name;
    return l;
}

void fpgl_lists_free(fpgl_ctx *c)
{
    int i;
    for (i = 0; i < c->nlists; i++) free_cmds(c->lists[i].head);
    free(c->lists);
    c->lists = NULL;
    c->nlists = c->cap_lists = 0;
    free_cmds(c->compile_head);
    c->compile_head = c->compile_tail = NULL;
}

fpgl_slot *fpgl_list_add(fpgl_replay_fn fn, int n, size_t extra, unsigned char **data)
{
    fpgl_ctx *c = fpgl_cur;
    size_t head = offsetof(fpgl_cmd, a) + (size_t)(n > 0 ? n : 1) * sizeof(fpgl_slot);
    fpgl_cmd *cmd = (fpgl_cmd *)malloc(head + extra);
    if (!cmd) {
        fpgl_error(GL_OUT_OF_MEMORY, "display list: out of memory");
        *data = NULL;
        return NULL;
    }
    cmd->next = NULL;
    cmd->fn = fn;
    *data = (unsigned char *)cmd + head;
    if (c->compile_tail) c->compile_tail->next = cmd;
    else c->compile_head = cmd;
    c->compile_tail = cmd;
    return cmd->a;
}

GLuint fpgl_glGenLists(GLsizei range)
{
    fpgl_ctx *c = fpgl_cur;
    GLuint base = 1, k;
    if (!c) return 0;
    if (range < 0) { fpgl_error(GL_INVALID_VALUE, "glGenLists: negative range"); return 0; }
    if (range == 0) return 0;
    /* the first run of range unused names */
    for (;;) {
        for (k = 0; k < (GLuint)range; k++)
            if (find(c, base + k)) break;
        if (k == (GLuint)range) break;
        base += k + 1;
    }
    for (k = 0; k < (GLuint)range; k++) {
        fpgl_list *l = make(c, base + k);
        if (!l) { fpgl_error(GL_OUT_OF_MEMORY, "glGenLists"); return 0; }
        l->defined = 1;   /* an empty list */
    }
    return base;
}

GLboolean fpgl_glIsList(GLuint list)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c) return GL_FALSE;
    return find(c, list) ? GL_TRUE : GL_FALSE;
}

void fpgl_glDeleteLists(GLuint list, GLsizei range)
{
    fpgl_ctx *c = fpgl_cur;
    GLsizei k;
    if (!c) return;
    if (range < 0) { fpgl_error(GL_INVALID_VALUE, "glDeleteLists: negative range"); return; }
    for (k = 0; k < range; k++) {
        fpgl_list *l = find(c, list + (GLuint)k);
        if (!l) continue;
        free_cmds(l->head);
        *l = c->lists[--c->nlists];
    }
}

void fpgl_glNewList(GLuint list, GLenum mode)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c) return;
    if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) {
        fpgl_error(GL_INVALID_ENUM, "glNewList: bad mode %s", fpgl_enum_str(mode));
        return;
    }
    if (list == 0) { fpgl_error(GL_INVALID_VALUE, "glNewList: list 0"); return; }
    if (c->compiling) { fpgl_error(GL_INVALID_OPERATION, "glNewList inside glNewList"); return; }
    c->compiling = 1;
    c->compile_execute = mode == GL_COMPILE_AND_EXECUTE;
    c->compile_name = list;
    c->compile_head = c->compile_tail = NULL;
}

void fpgl_glEndList(void)
{
    fpgl_ctx *c = fpgl_cur;
    fpgl_list *l;
    if (!c) return;
    if (!c->compiling) { fpgl_error(GL_INVALID_OPERATION, "glEndList without glNewList"); return; }
    c->compiling = 0;
    l = make(c, c->compile_name);
    if (!l) {
        free_cmds(c->compile_head);
        c->compile_head = c->compile_tail = NULL;
        fpgl_error(GL_OUT_OF_MEMORY, "glEndList");
        return;
    }
    free_cmds(l->head);
    l->head = c->compile_head;
    l->defined = 1;
    c->compile_head = c->compile_tail = NULL;
}

void fpgl_glCallList(GLuint list)
{
    fpgl_ctx *c = fpgl_cur;
    fpgl_list *l;
    const fpgl_cmd *k;
    int compiling;
    if (!c) return;
    l = find(c, list);
    if (!l) return;                     /* GL: undefined lists do nothing */
    if (c->call_depth >= FPGL_MAX_LIST_NESTING) return;
    c->call_depth++;
    /* executing a list never records (also under COMPILE_AND_EXECUTE) */
    compiling = c->compiling;
    c->compiling = 0;
    for (k = l->head; k; k = k->next) k->fn(k->a);
    c->compiling = compiling;
    c->call_depth--;
}

void fpgl_glListBase(GLuint base)
{
    if (fpgl_cur) fpgl_cur->list_base = base;
}

void fpgl_glCallLists(GLsizei n, GLenum type, const void *lists)
{
    fpgl_ctx *c = fpgl_cur;
    GLsizei i;
    if (!c) return;
    if (n < 0) { fpgl_error(GL_INVALID_VALUE, "glCallLists: negative count"); return; }
    for (i = 0; i < n && lists; i++) {
        const unsigned char *b = (const unsigned char *)lists;
        GLuint id;
        switch (type) {
        case GL_BYTE: id = (GLuint)(int)(signed char)b[i]; break;
        case GL_UNSIGNED_BYTE: id = b[i]; break;
        case GL_SHORT: { short v; memcpy(&v, b + 2 * i, 2); id = (GLuint)(int)v; break; }
        case GL_UNSIGNED_SHORT: { unsigned short v; memcpy(&v, b + 2 * i, 2); id = v; break; }
        case GL_INT: { int v; memcpy(&v, b + 4 * i, 4); id = (GLuint)v; break; }
        case GL_UNSIGNED_INT: { unsigned v; memcpy(&v, b + 4 * i, 4); id = v; break; }
        case GL_FLOAT: { float v; memcpy(&v, b + 4 * i, 4); id = (GLuint)v; break; }
        case GL_2_BYTES: id = (GLuint)b[2 * i] * 256u + b[2 * i + 1]; break;
        case GL_3_BYTES: id = ((GLuint)b[3 * i] * 256u + b[3 * i + 1]) * 256u + b[3 * i + 2]; break;
        case GL_4_BYTES: id = (((GLuint)b[4 * i] * 256u + b[4 * i + 1]) * 256u + b[4 * i + 2]) * 256u + b[4 * i + 3]; break;
        default:
            fpgl_error(GL_INVALID_ENUM, "glCallLists: bad type %s", fpgl_enum_str(type));
            return;
        }
        /* through the entry point: a list being compiled records the call */
        glCallList(c->list_base + id);
    }
}
