#!/usr/bin/env python3
"""gen_gl.py - generate fastphong's GL entry points from the Khronos registry.

    gen_gl.py GL_XML OUTDIR IMPL.c...

Reads gl.xml (Debian's khronos-api) and writes into OUTDIR:

  gl_gen.h         GL types, the enums of the API below, and a prototype of
                   fpgl_glFoo() for every command (the hand-written
                   implementations in lib/gl/*.c define these).
  gl_entry.c       the exported glFoo() of every command:
                     - implemented (IMPL.c defines fpgl_glFoo, or the command
                       is an attribute variant generated here): records itself
                       into the display list being compiled (GL 1.1 sec. 5.4),
                       checks glBegin/glEnd (sec. 2.6.3) and calls fpgl_glFoo;
                     - otherwise: records GL_INVALID_OPERATION and names
                       itself once per process (fpgl_unimplemented).
                   Also the attribute variants (glVertex2s ... glColor4uiv,
                   glTexCoord*, glMultiTexCoord*, glRasterPos*, glRect*) converted to float
                   by GL's rules, the name table of OSMesaGetProcAddress and
                   the enum name table used in error messages.
  gl_functions.txt the exported command names, one per line (tests).

The API is what Mesa's GL/gl.h declares: GL 1.0 to 1.3, ARB_multitexture,
the ARB_imaging subset, OES_EGL_image and ATI_blend_equation_separate (457
commands; the last is not in the registry and is given here).  Enums additionally include WIN_phong_shading.
"""
import re
import sys
import xml.etree.ElementTree as ET

FEATURES = ['GL_VERSION_1_0', 'GL_VERSION_1_1', 'GL_VERSION_1_2', 'GL_VERSION_1_3']
EXTENSIONS = ['GL_ARB_multitexture', 'GL_ARB_imaging', 'GL_OES_EGL_image']
# Mesa's gl.h also declares GL_ATI_blend_equation_separate, which the
# registry does not list; its one command, in the registry's own form:
EXTRA_COMMANDS = ['<command><proto>void <name>glBlendEquationSeparateATI</name></proto>'
                  '<param><ptype>GLenum</ptype> <name>modeRGB</name></param>'
                  '<param><ptype>GLenum</ptype> <name>modeA</name></param></command>']
ENUM_EXTENSIONS = EXTENSIONS + ['GL_WIN_phong_shading']

BASIC_TYPES = ['GLenum', 'GLboolean', 'GLbitfield', 'GLvoid', 'GLbyte', 'GLshort',
               'GLint', 'GLubyte', 'GLushort', 'GLuint', 'GLsizei', 'GLfloat',
               'GLclampf', 'GLdouble', 'GLclampd', 'GLeglImageOES']

# GL 1.1 sec. 5.4: commands executed immediately, never compiled.
NOT_LISTED = {
    'glNewList', 'glEndList', 'glDeleteLists', 'glFeedbackBuffer',
    'glSelectBuffer', 'glRenderMode', 'glReadPixels', 'glPixelStoref',
    'glPixelStorei', 'glFinish', 'glFlush', 'glDeleteTextures',
    'glAreTexturesResident', 'glClientActiveTexture', 'glClientActiveTextureARB',
    'glColorPointer', 'glVertexPointer', 'glNormalPointer', 'glTexCoordPointer',
    'glIndexPointer', 'glEdgeFlagPointer', 'glInterleavedArrays',
    'glEnableClientState', 'glDisableClientState', 'glPushClientAttrib',
    'glPopClientAttrib', 'glGetError', 'glGetString',
}
# Compiled by their implementation (they dereference client memory whose
# size depends on other state: arrays, list names).
SELF_COMPILED = {'glCallLists', 'glDrawArrays', 'glDrawElements', 'glArrayElement',
                 'glMap1f', 'glMap1d', 'glMap2f', 'glMap2d', 'glBitmap', 'glDrawPixels',
                 'glPixelMapfv', 'glPixelMapuiv', 'glPixelMapusv', 'glPolygonStipple'}
# GL 1.1 sec. 2.6.3: the only commands allowed between glBegin and glEnd.
# Commands that do not draw the immediate-mode batch first (glbatch.c):
# the vertex attributes (generated variants), glBegin/glEnd (they decide
# themselves), glArrayElement, glEvalCoord and glEvalPoint (they give
# attributes through the same sinks), glIndex (the current index is the
# layer's alone: it draws nothing in RGBA, glindex.c).
NO_SYNC = {'glBegin', 'glEnd', 'glArrayElement', 'glEdgeFlag', 'glEdgeFlagv',
           'glEvalPoint1', 'glEvalPoint2'} | set(
    'glIndex%s%s' % (t, v) for t in ('d', 'f', 'i', 's', 'ub') for v in ('', 'v')) | set(
    'glEvalCoord%d%s' % (n, t) for n in (1, 2) for t in ('f', 'd', 'fv', 'dv'))
INSIDE_BEGIN = re.compile(r'^gl(Vertex|Color|Index(d|f|i|s|ub)v?$|Normal|TexCoord|MultiTexCoord|'
                          r'EvalCoord|EvalPoint|ArrayElement|Material|EdgeFlag|'
                          r'CallList|End$)')

ATTR = re.compile(r'^gl(Vertex|Normal|Color|TexCoord|MultiTexCoord|RasterPos)([1-4])'
                  r'(b|s|i|f|d|ub|us|ui)(v?)(ARB)?$')
RECT = re.compile(r'^glRect(s|i|f|d)(v?)$')


def text(el):
    return ''.join(el.itertext()).strip() if el is not None else ''


class Param:
    def __init__(self, el):
        self.name = el.find('name').text
        parts = []
        if el.text:
            parts.append(el.text)
        for ch in el:
            if ch.tag == 'name':
                break
            parts.append(ch.text or '')
            parts.append(ch.tail or '')
        self.ctype = ' '.join(''.join(parts).split())
        self.len = el.get('len')
        self.pointer = '*' in self.ctype

    def base(self):
        return ' '.join(self.ctype.replace('*', ' ').replace('const', ' ').split())

    def decl(self):
        t = self.ctype
        return (t + self.name) if t.endswith('*') else (t + ' ' + self.name)


class Command:
    def __init__(self, el):
        proto = el.find('proto')
        self.name = proto.find('name').text
        rt = (proto.text or '') + ''.join((c.text or '') + (c.tail or '')
                                           for c in proto if c.tag != 'name')
        self.ret = ' '.join(rt.split())
        self.params = [Param(p) for p in el.findall('param')]

    def sig(self, name):
        ps = ', '.join(p.decl() for p in self.params) or 'void'
        return '%s GLAPIENTRY %s(%s)' % (self.ret, name, ps)

    def args(self):
        return ', '.join(p.name for p in self.params)


def main():
    xml_path, outdir = sys.argv[1], sys.argv[2]
    impl = set()
    for src in sys.argv[3:]:
        with open(src, encoding='utf-8') as f:
            impl |= set(re.findall(r'^[A-Za-z][\w *]*\bfpgl_(gl\w+)\s*\(', f.read(), re.M))
    root = ET.parse(xml_path).getroot()
    cmds = {}
    for c in root.find('commands').findall('command'):
        cmd = Command(c)
        cmds[cmd.name] = cmd
    names, enum_names = [], []
    extra = [Command(ET.fromstring(x)) for x in EXTRA_COMMANDS]
    for cmd in extra:
        cmds[cmd.name] = cmd

    def take(req, only_enums=False):
        if req.get('api') not in (None, 'gl') or req.get('profile') == 'core':
            return
        for c in req.findall('command'):
            if not only_enums and c.get('name') not in names:
                names.append(c.get('name'))
        for e in req.findall('enum'):
            if e.get('name') not in enum_names:
                enum_names.append(e.get('name'))

    for f in root.findall('feature'):
        if f.get('api') == 'gl' and f.get('name') in FEATURES:
            for req in f.findall('require'):
                take(req)
    exts = {e.get('name'): e for e in root.find('extensions')}
    for x in ENUM_EXTENSIONS:
        for req in exts[x].findall('require'):
            take(req, only_enums=x not in EXTENSIONS)
    names += [cmd.name for cmd in extra]
    values = {}
    for es in root.findall('enums'):
        for e in es.findall('enum'):
            if e.get('api') in (None, 'gl'):
                values.setdefault(e.get('name'), e.get('value'))
    types = {}
    for t in root.find('types').findall('type'):
        n = t.find('name')
        if n is not None and n.text in BASIC_TYPES and t.get('api') in (None, 'gl'):
            types.setdefault(n.text, text(t))

    gen_attr = {}
    for n in names:
        m = ATTR.match(n)
        if m:
            gen_attr[n] = m
        m = RECT.match(n)
        if m:
            gen_attr[n] = m
    implemented = set(n for n in names if n in impl or n in gen_attr)
    unknown = impl - set(names)
    if unknown:
        sys.exit('gen_gl.py: fpgl_ functions that are not GL commands: %s' % sorted(unknown))

    # ---- gl_gen.h
    h = ['/* Generated by lib/gl/gen_gl.py from gl.xml: do not edit. */',
         '#ifndef FPGL_GEN_H', '#define FPGL_GEN_H', '#include <stddef.h>',
         '#include <stdint.h>', '#ifndef GLAPIENTRY', '#define GLAPIENTRY', '#endif',
         '#if defined(__GNUC__)', '#define FPGL_API __attribute__((visibility("default")))',
         '#else', '#define FPGL_API', '#endif',
         '/* the registry\'s types are written on khronos_platform.h\'s */',
         'typedef int8_t khronos_int8_t;', 'typedef uint8_t khronos_uint8_t;',
         'typedef int16_t khronos_int16_t;', 'typedef uint16_t khronos_uint16_t;',
         'typedef float khronos_float_t;']
    for t in BASIC_TYPES:
        h.append(types[t])
    for e in enum_names:
        if e in values:
            h.append('#define %s %s' % (e, values[e]))
    for n in names:
        if n not in gen_attr:   # generated attribute calls: static in gl_entry.c
            h.append(cmds[n].sig('fpgl_' + n) + ';')
        h.append('FPGL_API ' + cmds[n].sig(n) + ';')
    h.append('#define FPGL_NUM_COMMANDS %d' % len(names))
    h.append('#endif')

    # ---- gl_entry.c
    c = ['/* Generated by lib/gl/gen_gl.py from gl.xml: do not edit. */',
         '#include "glcontext.h"', '#include <string.h>', '',
         '/* A command compiled into a display list takes a function of its own',
         ' * (list_glFoo), out of line, so that the path of the executed command',
         ' * (every glVertex and glNormal of a mesh) is short and needs no frame. */',
         '#if defined(__GNUC__)',
         '#define FPGL_COLD __attribute__((noinline, cold))',
         '#else',
         '#define FPGL_COLD',
         '#endif', '']
    c += attr_impls(names, cmds, gen_attr)
    for n in names:
        cmd = cmds[n]
        voidret = cmd.ret == 'void'
        ret0 = 'return;' if voidret else 'return 0;'
        if n not in implemented:
            c.append('FPGL_API %s' % cmd.sig(n))
            c.append('{')
            for p in cmd.params:
                c.append('    (void)%s;' % p.name)
            c.append('    fpgl_unimplemented("%s");' % n)
            if not voidret:
                c.append('    return 0;')
            c.append('}')
            c.append('')
            continue
        inside_ok = bool(INSIDE_BEGIN.match(n))
        # exec_: the begin/end rule, then the implementation
        c.append('static %s' % cmd.sig('exec_' + n))
        c.append('{')
        if not inside_ok:
            c.append('    if (fpgl_cur && fpgl_cur->in_begin) {')
            c.append('        fpgl_error(GL_INVALID_OPERATION, "%s between glBegin and glEnd");' % n)
            c.append('        %s' % ret0)
            c.append('    }')
        if n not in NO_SYNC and not (n in gen_attr and not n.startswith(('glRect', 'glRasterPos'))):
            c.append('    FPGL_SYNC(fpgl_cur);')
        c.append('    %sfpgl_%s(%s);' % ('' if voidret else 'return ', n, cmd.args()))
        c.append('}')
        listed = (n not in NOT_LISTED and n not in SELF_COMPILED and
                  not n.startswith(('glGet', 'glIs', 'glGen')) and voidret)
        if listed:
            c += replay_fn(cmd)
            c.append('static FPGL_COLD %s' % cmd.sig('list_' + n))
            c.append('{')
            c += record_code(cmd)
            c.append('    if (fpgl_cur->compile_execute) exec_%s(%s);' % (n, cmd.args()))
            c.append('}')
        c.append('FPGL_API %s' % cmd.sig(n))
        c.append('{')
        if listed:
            c.append('    if (fpgl_cur && fpgl_cur->compiling) {')
            c.append('        list_%s(%s);' % (n, cmd.args()))
            c.append('        return;')
            c.append('    }')
        c.append('    %sexec_%s(%s);' % ('' if voidret else 'return ', n, cmd.args()))
        c.append('}')
        c.append('')
    c.append('const fpgl_proc_entry fpgl_procs[] = {')
    for n in sorted(names):
        c.append('    { "%s", (fpgl_proc)%s },' % (n, n))
    c.append('    { NULL, NULL }')
    c.append('};')
    c.append('const fpgl_enum_name fpgl_enum_names[] = {')
    seen = set()
    for e in enum_names:
        v = values.get(e)
        if v is None or e.endswith('_BIT') or e in ('GL_FALSE', 'GL_TRUE', 'GL_NONE', 'GL_ZERO', 'GL_ONE', 'GL_NO_ERROR'):
            continue
        if v in seen:
            continue
        seen.add(v)
        c.append('    { %s, "%s" },' % (v, e))
    c.append('    { 0, NULL }')
    c.append('};')

    with open(outdir + '/gl_gen.h', 'w') as f:
        f.write('\n'.join(h) + '\n')
    with open(outdir + '/gl_entry.c', 'w') as f:
        f.write('\n'.join(c) + '\n')
    with open(outdir + '/gl_functions.txt', 'w') as f:
        f.write('\n'.join(names) + '\n')
    with open(outdir + '/gl_unimplemented.txt', 'w') as f:
        f.write('\n'.join(n for n in names if n not in implemented) + '\n')


def slot(p):
    b = p.base()
    if p.pointer:
        return 'p'
    if b in ('GLfloat', 'GLclampf', 'GLdouble', 'GLclampd'):
        return 'd'
    return 'i'


def replay_fn(cmd):
    out = ['static void replay_%s(const fpgl_slot *a)' % cmd.name, '{']
    args = []
    for k, p in enumerate(cmd.params):
        s = slot(p)
        if s == 'p':
            args.append('(%s)a[%d].p' % (p.ctype, k))
        else:
            args.append('(%s)a[%d].%s' % (p.base(), k, s))
    if not cmd.params:
        out.append('    (void)a;')
    out.append('    exec_%s(%s);' % (cmd.name, ', '.join(args)))
    out.append('}')
    return out


def record_code(cmd):
    out = ['    {']
    sizes = []
    for p in cmd.params:
        if not p.pointer:
            continue
        if p.len is None:
            sys.exit('gen_gl.py: %s: pointer %s without a length' % (cmd.name, p.name))
        if p.len.isdigit():
            sizes.append((p, p.len))
        elif re.match(r'^COMPSIZE\(pname\)$', p.len):
            sizes.append((p, 'fpgl_pname_count(pname)'))
        else:
            sys.exit('gen_gl.py: %s: length %s of %s unknown: compile it by hand'
                     % (cmd.name, p.len, p.name))
    out.append('        size_t extra = 0;')
    for p, n in sizes:
        out.append('        size_t n_%s = %s ? (size_t)(%s) * sizeof(%s) : 0;' % (p.name, p.name, n, p.base()))
        out.append('        extra += (n_%s + 7) & ~(size_t)7;' % p.name)
    out.append('        {')
    out.append('            unsigned char *data;')
    out.append('            fpgl_slot *a = fpgl_list_add(replay_%s, %d, extra, &data);' % (cmd.name, len(cmd.params)))
    out.append('            if (a) {')
    out.append('                (void)data;')
    for k, p in enumerate(cmd.params):
        s = slot(p)
        if s == 'p':
            out.append('                if (%s) { memcpy(data, %s, n_%s); a[%d].p = data; data += (n_%s + 7) & ~(size_t)7; }'
                       % (p.name, p.name, p.name, k, p.name))
            out.append('                else a[%d].p = NULL;' % k)
        else:
            out.append('                a[%d].%s = %s;' % (k, s, p.name))
    out.append('            }')
    out.append('        }')
    out.append('    }')
    return out


# GL 1.1 table 2.6: integer components to floating point (colours and
# normals); vertex and texture coordinates convert directly.
CONV = {
    'b': '(2.0f * (float)(%s) + 1.0f) * (1.0f / 255.0f)',
    's': '(2.0f * (float)(%s) + 1.0f) * (1.0f / 65535.0f)',
    'i': '(float)((2.0 * (double)(%s) + 1.0) * (1.0 / 4294967295.0))',
    'ub': '(float)(%s) * (1.0f / 255.0f)',
    'us': '(float)(%s) * (1.0f / 65535.0f)',
    'ui': '(float)((double)(%s) * (1.0 / 4294967295.0))',
    'f': '(float)(%s)', 'd': '(float)(%s)',
}


def attr_impls(names, cmds, gen):
    out = []
    for n in names:
        if n not in gen:
            continue
        m = gen[n]
        cmd = cmds[n]
        # static: inlined into the exported entry (one call, one load of
        # the current context, for every glVertex and glNormal of a mesh)
        out.append('static inline %s' % cmd.sig('fpgl_' + n))
        out.append('{')
        if n.startswith('glRect'):
            t, vec = m.group(1), m.group(2)
            if vec:
                out.append('    if (!v1 || !v2) { fpgl_error(GL_INVALID_VALUE, "%s: NULL pointer"); return; }' % n)
                vals = ['v1[0]', 'v1[1]', 'v2[0]', 'v2[1]']
            else:
                vals = [p.name for p in cmd.params]
            out.append('    fpgl_rect(%s);' % ', '.join('(float)(%s)' % v for v in vals))
            out.append('}')
            continue
        what, cnt, t, vec = m.group(1), int(m.group(2)), m.group(3), m.group(4)
        if vec:
            pv = cmd.params[-1].name
            out.append('    if (!%s) { fpgl_error(GL_INVALID_VALUE, "%s: NULL pointer"); return; }' % (pv, n))
            comps = ['%s[%d]' % (pv, k) for k in range(cnt)]
        else:
            comps = [p.name for p in cmd.params if p.name not in ('target',)]
        normalized = what in ('Normal', 'Color')
        conv = [(CONV[t] if normalized else '(float)(%s)') % x for x in comps]
        if what == 'Color':
            while len(conv) < 4:
                conv.append('1.0f')
            out.append('    fpgl_attr_color(%s);' % ', '.join(conv))
        elif what == 'Normal':
            out.append('    fpgl_fast_normal(%s);' % ', '.join(conv))
        else:
            while len(conv) < 4:
                conv.append('0.0f' if len(conv) < 3 else '1.0f')
            if what == 'Vertex':
                if cnt < 4:
                    conv[3] = '1.0f'
                out.append('    fpgl_fast_vertex(%s);' % ', '.join(conv))
            elif what == 'RasterPos':
                out.append('    fpgl_raster_pos(%s);' % ', '.join(conv))
            elif what == 'TexCoord':
                out.append('    fpgl_attr_texcoord(GL_TEXTURE0, %s);' % ', '.join(conv))
            else:
                out.append('    fpgl_attr_texcoord(target, %s);' % ', '.join(conv))
        out.append('}')
    return out


if __name__ == '__main__':
    main()
