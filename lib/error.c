/*
 * error.c - the context's error record: GL semantics (the first error
 * sticks until fp_get_error reads it), with a message.  A leaf: every
 * stage may record an error, and this file calls nothing back.
 */
#include "context.h"
#include <stdarg.h>
#include <stdio.h>

const char *fp_error_string(fp_enum code)
{
    switch (code) {
    case FP_NO_ERROR:          return "no error";
    case FP_INVALID_ENUM:      return "invalid enum";
    case FP_INVALID_VALUE:     return "invalid value";
    case FP_INVALID_OPERATION: return "invalid operation";
    case FP_STACK_OVERFLOW:    return "stack overflow";
    case FP_STACK_UNDERFLOW:   return "stack underflow";
    case FP_OUT_OF_MEMORY:     return "out of memory";
    default:                   return "unknown error";
    }
}

void fp_set_error(fp_context *ctx, fp_enum code, const char *fmt, ...)
{
    va_list ap;
    if (ctx->error != FP_NO_ERROR) return;   /* first error sticks (GL) */
    ctx->error = code;
    va_start(ap, fmt);
    vsnprintf(ctx->errmsg, sizeof ctx->errmsg, fmt, ap);
    va_end(ap);
}

fp_enum fp_get_error(fp_context *ctx)
{
    fp_enum e;
    if (!ctx) return FP_INVALID_OPERATION;
    e = ctx->error;
    ctx->error = FP_NO_ERROR;
    return e;
}

const char *fp_get_error_message(const fp_context *ctx)
{
    if (!ctx) return "NULL context";
    return ctx->error == FP_NO_ERROR ? "no error" : ctx->errmsg;
}
