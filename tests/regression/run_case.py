#!/usr/bin/env python3
"""One regression test: renders a case with fastphong-render and compares it
with its reference with idiff.

  run_case.py --render R --idiff I --case ID --mode MODE --log-dir D
              --fail F --failpercent P --warn W --warnpercent Q
              [--ref-tool fastphong-ref]

F and W are in 1/255 units (idiff gets F/255, W/255), P and Q in percent
of the pixels.  The reference is data/ref/ID-REFMODE.png (REFMODE: phong
for fastphong, else MODE); for `live` cases (shared meshes) it is rendered
now with fastphong-ref --backend osmesa instead.  On failure (and on a
warning) the fastphong image and idiff's absolute difference image,
scaled by 16, are left in D as ID-MODE.png and ID-MODE-diff.png.

Exit: 0 pass (also with an idiff warning, which is printed), 1 fail,
77 skipped (shared meshes or fastphong-ref missing), 99 setup error.
"""

import argparse
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fpregress as fr  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--render', required=True)
    ap.add_argument('--idiff', required=True)
    ap.add_argument('--ref-tool', default='')
    ap.add_argument('--case', required=True)
    ap.add_argument('--mode', required=True)
    ap.add_argument('--log-dir', required=True)
    ap.add_argument('--fail', type=float, required=True)
    ap.add_argument('--failpercent', type=float, required=True)
    ap.add_argument('--warn', type=float, required=True)
    ap.add_argument('--warnpercent', type=float, required=True)
    args = ap.parse_args()

    size, case = fr.find_case(args.case)
    name = '%s-%s' % (case.id, args.mode)
    os.makedirs(args.log_dir, exist_ok=True)
    out = os.path.join(args.log_dir, name + '.png')
    diff = os.path.join(args.log_dir, name + '-diff.png')
    for stale in (out, diff):
        if os.path.exists(stale):
            os.remove(stale)

    why = case.shared_missing()
    if why:
        print('SKIP %s: %s' % (name, why))
        return 77
    if case.live:
        if not args.ref_tool:
            print('SKIP %s: live reference needs fastphong-ref (meson option '
                  'osmesa), not built' % name)
            return 77
        # one file per test: ID-phong and ID-fastphong both need the phong
        # reference and may run at the same time
        ref = os.path.join(args.log_dir, '%s-%s.ref.png' % (case.id, args.mode))
        try:
            info = fr.render(args.ref_tool, case, fr.REF_MODE[args.mode], size, ref,
                             extra=['--backend', 'osmesa'])
        except RuntimeError as e:
            print('SKIP %s: cannot render the live reference: %s' % (name, e))
            return 77
        print('live reference: %s, %s' % (info.get('gl_renderer'), info.get('gl_version')))
    else:
        ref = case.ref_path(args.mode)
        if not os.path.exists(ref):
            print('ERROR %s: reference %s missing; run `ninja update-refs`' % (name, ref))
            return 99

    try:
        info = fr.render(args.render, case, args.mode, size, out)
    except RuntimeError as e:
        print('FAIL %s: %s' % (name, e))
        return 1
    print('fastphong: %s' % info)

    cmd = [args.idiff, '-v', '-fail', '%.6g' % (args.fail / 255.0),
           '-failpercent', '%g' % args.failpercent,
           '-warn', '%.6g' % (args.warn / 255.0),
           '-warnpercent', '%g' % args.warnpercent,
           '-abs', '-scale', '16', '-o', diff, out, ref]
    print(' '.join(cmd))
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    print(p.stdout)
    # idiff: 0 pass, 1 warning, 2 failure, 3 sizes differ, 4 unreadable
    if p.returncode in (0, 1):
        if p.returncode == 1:
            print('WARNING %s: above the warn threshold; kept %s and %s' % (name, out, diff))
        else:
            for keep in (out, diff):
                if os.path.exists(keep):
                    os.remove(keep)
        return 0
    print('FAIL %s (idiff exit %d): fastphong image %s, |difference| x16 %s, '
          'reference %s' % (name, p.returncode, out, diff, ref))
    return 1


if __name__ == '__main__':
    sys.exit(main())
