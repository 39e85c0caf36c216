#!/usr/bin/env python3
"""difftest.py - run one GL program on Mesa and through fastphong, compare.

  difftest.py --prog P --lib DIR --compare C --log-dir D
              [--fail F --failpercent Q] [--image NAME=F:Q ...]
              [--ours-env K=V ...] [--mesa-env K=V ...]

The program (tests/gl/*.c, linked with -lOSMesa) runs twice: with the
system's libOSMesa (Mesa) and with LD_LIBRARY_PATH=DIR (fastphong).  Its
standard output (glGetError codes, glGet values) must be identical.  Every
image it dumped into its output directory (gltest.h) is compared by one
run of glcompare (C, OpenImageIO's ImageBufAlgo::compare): a pixel fails
when a channel differs by more than F/255; more than Q percent of failing
pixels fail the image.  On a failure both images (PNG) and their
|difference| x16 stay in D/NAME/; on success the directory is removed.
Exit: 0 pass, 1 fail.
"""
import argparse
import difflib
import os
import shutil
import subprocess
import sys


def run(prog, outdir, env, extra):
    os.makedirs(outdir, exist_ok=True)
    p = subprocess.run([prog, outdir] + extra, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, env=env, timeout=300)
    return p.returncode, p.stdout, p.stderr


def compare(args, work, cases):
    """cases: (name, ours, ref, fail, percent); one glcompare run for all."""
    if not cases:
        print('no images')
        return True
    cmd = [args.compare, '--keep', work] + ['%s=%s,%s,%.6g,%.6g' % c for c in cases]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    print(p.stdout, end='')
    if p.returncode not in (0, 1):
        print('FAIL: %s exits %d' % (args.compare, p.returncode))
    return p.returncode == 0


def finish_refs(args, work, rc_o, out_o, err_o):
    """fastphong's images against given references and fastphong-render."""
    ok = rc_o == 0
    if not ok:
        print('FAIL: program exits %d on fastphong\n%s%s' % (rc_o, out_o, err_o))
    if args.stderr_once is not None:
        n = sum(1 for l in err_o.splitlines() if args.stderr_once in l)
        quiet = args.ours_env and any(e == 'FASTPHONG_QUIET=1' for e in args.ours_env)
        want = 0 if quiet else 1
        print('stderr lines with "%s": %d (want %d)' % (args.stderr_once, n, want))
        if n != want:
            print(err_o)
            ok = False
    print(out_o, end='')
    outdir = os.path.join(work, 'fastphong')
    images = sorted(f for f in os.listdir(outdir) if f.endswith('.pix'))
    cases = []
    for s in args.ref:
        n, path = s.split('=', 1)
        cases.append((n + '-vs-ref', os.path.join(outdir, n + '.pix'), path,
                      args.fail, args.failpercent))
    if args.render:
        out = os.path.join(work, 'render.png')
        cmd = [args.render] + args.render_arg + ['--out', out]
        p = subprocess.run(cmd, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, universal_newlines=True)
        if p.returncode != 0 or not images:
            print('FAIL: %s: %s' % (' '.join(cmd), p.stdout))
            ok = False
        else:
            f, q = (float(x) for x in args.render_threshold.split(':'))
            cases.append((images[0][:-4] + '-vs-render', os.path.join(outdir, images[0]), out, f, q))
    ok = compare(args, work, cases) and ok
    if ok:
        shutil.rmtree(work, ignore_errors=True)
        return 0
    return 1


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--prog', required=True)
    ap.add_argument('--lib', required=True)
    ap.add_argument('--compare', required=True, help='glcompare')
    ap.add_argument('--log-dir', required=True)
    ap.add_argument('--fail', type=float, default=0.5)
    ap.add_argument('--failpercent', type=float, default=0.0)
    ap.add_argument('--image', action='append', default=[])
    ap.add_argument('--ours-env', action='append', default=[])
    ap.add_argument('--mesa-env', action='append', default=[])
    ap.add_argument('--arg', action='append', default=[], help='program argument after OUTDIR')
    ap.add_argument('--no-mesa', action='store_true',
                    help='compare fastphong with --ref / --render images only')
    ap.add_argument('--ref', action='append', default=[],
                    help='NAME=PATH: compare image NAME with PATH (a Mesa reference)')
    ap.add_argument('--render', default=None,
                    help='fastphong-render: its image (--render-arg=..., --out added) is '
                         'compared with the first image of the program')
    ap.add_argument('--render-arg', action='append', default=[])
    ap.add_argument('--name', default=None, help='test name (log directory)')
    ap.add_argument('--stderr-once', default=None,
                    help='fastphong only: this text must appear on exactly one stderr line')
    ap.add_argument('--render-threshold', default='0.5:0')
    args = ap.parse_args()
    name = args.name or os.path.basename(args.prog)
    work = os.path.join(args.log_dir, name)
    shutil.rmtree(work, ignore_errors=True)

    base = dict(os.environ)
    base.pop('LD_LIBRARY_PATH', None)
    for k in list(base):
        if k.startswith('FASTPHONG_'):
            del base[k]
    mesa_env = dict(base)
    mesa_env['LIBGL_ALWAYS_SOFTWARE'] = '1'
    for kv in args.mesa_env:
        k, v = kv.split('=', 1)
        mesa_env[k] = v
    ours_env = dict(base)
    ours_env['LD_LIBRARY_PATH'] = os.path.abspath(args.lib)
    if args.stderr_once is None:
        ours_env['FASTPHONG_QUIET'] = '1'
    for kv in args.ours_env:
        k, v = kv.split('=', 1)
        ours_env[k] = v

    ok = True
    rc_o, out_o, err_o = run(args.prog, os.path.join(work, 'fastphong'), ours_env, args.arg)
    if rc_o == 77:
        print('SKIP: %s' % (out_o + err_o).strip())
        shutil.rmtree(work, ignore_errors=True)
        return 77
    if args.no_mesa:
        return finish_refs(args, work, rc_o, out_o, err_o)
    rc_m, out_m, err_m = run(args.prog, os.path.join(work, 'mesa'), mesa_env, args.arg)
    if rc_m != 0:
        print('FAIL: program exits %d on Mesa\n%s%s' % (rc_m, out_m, err_m))
        return 1
    if rc_o != 0:
        print('FAIL: program exits %d on fastphong\n%s%s' % (rc_o, out_o, err_o))
        ok = False
    if out_m != out_o:
        print('FAIL: output differs (- Mesa, + fastphong):')
        sys.stdout.writelines(difflib.unified_diff(out_m.splitlines(True), out_o.splitlines(True),
                                                   'mesa', 'fastphong'))
        ok = False
    else:
        print('output identical (%d lines)' % len(out_m.splitlines()))
    thresholds = {}
    for s in args.image:
        n, fq = s.split('=', 1)
        f, q = fq.split(':')
        thresholds[n] = (float(f), float(q))
    images = sorted(f for f in os.listdir(os.path.join(work, 'mesa')) if f.endswith('.pix'))
    cases = []
    for img in images:
        a = os.path.join(work, 'mesa', img)
        b = os.path.join(work, 'fastphong', img)
        if not os.path.exists(b):
            print('FAIL %s: fastphong wrote no image' % img)
            ok = False
            continue
        f, q = thresholds.get(img[:-4], (args.fail, args.failpercent))
        cases.append((img[:-4], b, a, f, q))
    ok = compare(args, work, cases) and ok
    if ok:
        shutil.rmtree(work, ignore_errors=True)
        return 0
    return 1


if __name__ == '__main__':
    sys.exit(main())
