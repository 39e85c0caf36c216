#!/usr/bin/env python3
"""gl_row.py - the GL row: one OSMesa program, real Mesa against fastphong.

  gl_row.py --prog gl_scene --lib DIR [--scene FILE] [--size 1024]
            [--frames 10] [--md FILE] [--instructions]

gl_scene draws the lit bunny (data/scenes/bunny.scene) in immediate mode
(glBegin/glNormal3fv/glVertex3fv per vertex) and prints the median time of
a frame (clear, draw, glFinish).  The same binary runs, in this one run:
  mesa                 the system's libOSMesa (llvmpipe, all its threads)
  fastphong gouraud    LD_LIBRARY_PATH=DIR
  fastphong fastphong  FASTPHONG_SHADING=fastphong FASTPHONG_TOLERANCE=1
  fastphong phong      FASTPHONG_SHADING=phong
Ratios are Mesa's time over ours (> 1: fastphong faster).  With
--instructions, perf stat counts the instructions of each whole process
(user space, all threads; loading the mesh included).
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile


def run(cmd, env):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, env=env)
    m = re.search(r'ms_per_frame: ([0-9.]+)', p.stderr)
    if p.returncode == 77:
        sys.exit('gl_row: the shared bunny mesh is missing: skipped')
    if p.returncode != 0 or not m:
        sys.exit('gl_row: %s failed (%d): %s' % (' '.join(cmd), p.returncode, p.stderr))
    return float(m.group(1))


def instructions(cmd, env):
    p = subprocess.run(['perf', 'stat', '-x,', '-e', 'instructions:u'] + cmd,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, env=env)
    for line in p.stderr.splitlines():
        f = line.split(',')
        if len(f) > 2 and 'instructions' in f[2] and f[0].isdigit():
            return int(f[0])
    return None


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser()
    ap.add_argument('--prog', required=True)
    ap.add_argument('--lib', required=True)
    ap.add_argument('--scene', default=os.path.join(here, '..', 'data', 'scenes', 'bunny.scene'))
    ap.add_argument('--size', type=int, default=1024)
    ap.add_argument('--frames', type=int, default=10)
    ap.add_argument('--md', default=None)
    ap.add_argument('--instructions', action='store_true')
    args = ap.parse_args()
    base = {k: v for k, v in os.environ.items()
            if k != 'LD_LIBRARY_PATH' and not k.startswith('FASTPHONG_')}
    ours = dict(base, LD_LIBRARY_PATH=os.path.abspath(args.lib), FASTPHONG_QUIET='1')
    rows = [('Mesa OSMesa (llvmpipe), GL_SMOOTH', dict(base)),
            ('fastphong, GL_SMOOTH (Gouraud)', dict(ours)),
            ('fastphong, FASTPHONG_SHADING=fastphong FASTPHONG_TOLERANCE=1',
             dict(ours, FASTPHONG_SHADING='fastphong', FASTPHONG_TOLERANCE='1')),
            ('fastphong, FASTPHONG_SHADING=phong', dict(ours, FASTPHONG_SHADING='phong'))]
    out = tempfile.mkdtemp(prefix='gl_row.')
    size = '%dx%d' % (args.size, args.size)
    results = []
    for name, env in rows:
        print('gl_row: %s ...' % name, file=sys.stderr, flush=True)
        cmd = [args.prog, out, args.scene, size, str(args.frames)]
        ms = run(cmd, env)
        ins = instructions([args.prog, out, args.scene, size, '1'], env) if args.instructions else None
        results.append((name, ms, ins))
    mesa = results[0][1]
    lines = ['| %s, %s, immediate mode | ms/frame | Mesa ms / ms |%s' % (
                 os.path.basename(args.scene), size, ' instructions (1 frame, whole process) |' if args.instructions else ''),
             '|---|---:|---:|%s' % ('---:|' if args.instructions else '')]
    for name, ms, ins in results:
        lines.append('| %s | %.1f | %.2f |%s' % (name, ms, mesa / ms,
                                                 (' %.3g |' % ins if ins else ' - |') if args.instructions else ''))
    text = '\n'.join(lines) + '\n'
    print(text, end='')
    if args.md:
        with open(args.md, 'w') as f:
            f.write(text)
    return 0


if __name__ == '__main__':
    sys.exit(main())
