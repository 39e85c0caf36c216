#!/usr/bin/env python3
"""gl_row.py - the GL row: one OSMesa program, real Mesa against fastphong.

  gl_row.py --prog gl_scene --lib DIR [--scene FILE] [--size 1024]
            [--frames 10] [--rounds 3] [--md FILE] [--instructions]

gl_scene draws the lit bunny (data/scenes/bunny.scene) in immediate mode
(glBegin/glNormal3fv/glVertex3fv per vertex) and prints the median time of
a frame (clear, draw, glFinish).  The same binary runs, in this one run:
  mesa                 the system's libOSMesa (llvmpipe, all its threads)
  fastphong gouraud    LD_LIBRARY_PATH=DIR
  fastphong fastphong  FASTPHONG_SHADING=fastphong FASTPHONG_TOLERANCE=1
  fastphong phong      FASTPHONG_SHADING=phong
Ratios are Mesa's time over ours (> 1: fastphong faster).  The rows run
in turn, --rounds times (Mesa, ours, ours, ours, Mesa, ...), so that a
machine whose speed drifts (a shared one) moves both sides of a ratio:
each row's ms/frame is its median over the rounds, each ratio the median
of the rounds' own ratios, with the smallest and largest beside it.  With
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
    ap.add_argument('--rounds', type=int, default=3)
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
    cmd = [args.prog, out, args.scene, size, str(args.frames)]
    times = [[] for _ in rows]
    for r in range(args.rounds):
        for i, (name, env) in enumerate(rows):
            print('gl_row: round %d/%d: %s ...' % (r + 1, args.rounds, name),
                  file=sys.stderr, flush=True)
            times[i].append(run(cmd, env))
    ins = [instructions([args.prog, out, args.scene, size, '1'], env) if args.instructions else None
           for name, env in rows]

    def median(v):
        v = sorted(v)
        n = len(v)
        return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])

    lines = ['| %s, %s, immediate mode, %d rounds | ms/frame (median) | Mesa ms / ms (median) | range |%s' % (
                 os.path.basename(args.scene), size, args.rounds,
                 ' instructions (1 frame, whole process) |' if args.instructions else ''),
             '|---|---:|---:|---:|%s' % ('---:|' if args.instructions else '')]
    for i, (name, env) in enumerate(rows):
        ratios = [m / t for m, t in zip(times[0], times[i])]
        lines.append('| %s | %.1f | %.2f | %.2f-%.2f |%s' % (
            name, median(times[i]), median(ratios), min(ratios), max(ratios),
            (' %.3g |' % ins[i] if ins[i] else ' - |') if args.instructions else ''))
    text = '\n'.join(lines) + '\n'
    print(text, end='')
    if args.md:
        with open(args.md, 'w') as f:
            f.write(text)
    return 0


if __name__ == '__main__':
    sys.exit(main())
