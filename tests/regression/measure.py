#!/usr/bin/env python3
"""Measures how far libfastphong is from real Mesa, per scene and mode.

For every case of cases.txt (and every mode, plus fastphong against the
phong reference) renders with fastphong-render and with fastphong-ref
(live, --backend, default osmesa), each twice: as is, and with
--clear-alpha 0 for a coverage mask.  fastphong-compare gives, over all
pixels: % differing at all, % over 1/255, % over 2/255, max difference;
the same over pixels both cover and over interior pixels (away from
silhouettes); and the coverage difference (pixels only fastphong writes,
pixels only Mesa writes).  --also egl,softpipe adds Mesa-against-Mesa rows
(EGL FBO against OSMesa; softpipe against llvmpipe) for scale.

Prints a Markdown table and writes all numbers to OUT_DIR/measure.json.

  measure.py --render R --ref F --compare C [--out-dir D] [--size WxH]
             [--cases id,id] [--also egl,softpipe] [--reuse-refs]
"""

import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fpregress as fr  # noqa: E402


def compare(tool, a, b, ma, mb, label, diff=None):
    cmd = [tool, a, b, '--mask-a', ma, '--mask-b', mb, '--label', label]
    if diff:
        cmd += ['--diff', diff]
    rc, data = fr.run_json(cmd)
    if rc != 0:
        raise RuntimeError('fastphong-compare failed on %s' % label)
    return data


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--render', required=True)
    ap.add_argument('--ref', required=True)
    ap.add_argument('--compare', required=True)
    ap.add_argument('--out-dir', default='regression-measure')
    ap.add_argument('--size')
    ap.add_argument('--cases')
    ap.add_argument('--backend', default='osmesa')
    ap.add_argument('--also', default='')
    ap.add_argument('--reuse-refs', action='store_true',
                    help='keep Mesa renders already in OUT_DIR')
    args = ap.parse_args()

    size, cases = fr.read_cases()
    size = args.size or size
    if args.cases:
        want = args.cases.split(',')
        cases = [c for c in cases if c.id in want]
    os.makedirs(args.out_dir, exist_ok=True)
    also = [a for a in args.also.split(',') if a]
    rows = []
    meta = {}

    for case in cases:
        why = case.shared_missing()
        if why:
            print('skipping %s: %s' % (case.id, why), file=sys.stderr)
            continue
        base = os.path.join(args.out_dir, case.id)
        refs = {}

        def ref(mode, backend=args.backend, env=None, tag=''):
            key = (mode, backend, tag)
            if key not in refs:
                img = '%s-%s.%s%s.png' % (base, mode, backend, tag)
                msk = '%s-%s.%s%s-mask.png' % (base, mode, backend, tag)
                if not (args.reuse_refs and os.path.exists(img) and os.path.exists(msk)):
                    info = fr.render(args.ref, case, mode, size, img,
                                     extra=['--backend', backend], env=env)
                    fr.render(args.ref, case, mode, size, msk, clear_alpha=0,
                              extra=['--backend', backend], env=env)
                    meta.setdefault(backend + tag, {k: info.get(k) for k in
                                                    ('gl_renderer', 'gl_version',
                                                     'depth_bits')})
                refs[key] = (img, msk)
            return refs[key]

        fp_modes = list(case.modes) + (['fastphong'] if 'phong' in case.modes else [])
        for mode in fp_modes:
            img = '%s-%s.fp.png' % (base, mode)
            msk = '%s-%s.fp-mask.png' % (base, mode)
            fr.render(args.render, case, mode, size, img)
            fr.render(args.render, case, mode, size, msk, clear_alpha=0)
            rimg, rmsk = ref(fr.REF_MODE[mode])
            pair = '%s vs %s %s' % (mode, args.backend, fr.REF_MODE[mode])
            d = compare(args.compare, img, rimg, msk, rmsk,
                        '%s %s' % (case.id, pair),
                        diff='%s-%s.fp-diff.png' % (base, mode))
            d['case'], d['pair'] = case.id, pair
            rows.append(d)
        for other in also:
            for mode in case.modes:
                if other == 'egl':
                    oimg, omsk = ref(mode, backend='egl')
                    pair = 'egl %s vs osmesa' % mode
                elif other == 'softpipe':
                    env = dict(os.environ, GALLIUM_DRIVER='softpipe')
                    oimg, omsk = ref(mode, env=env, tag='-softpipe')
                    pair = 'softpipe %s vs llvmpipe' % mode
                else:
                    raise SystemExit('unknown --also %r' % other)
                rimg, rmsk = ref(mode)
                d = compare(args.compare, oimg, rimg, omsk, rmsk,
                            '%s %s' % (case.id, pair))
                d['case'], d['pair'] = case.id, pair
                rows.append(d)

    with open(os.path.join(args.out_dir, 'measure.json'), 'w') as f:
        json.dump({'size': size, 'mesa': meta, 'rows': rows}, f, indent=1)

    print('Mesa: %s' % json.dumps(meta))
    print()
    print('| scene | pair | differ % | >1/255 % | >2/255 % | max | '
          'interior >1 % | interior >2 % | interior max | only fp px | only Mesa px |')
    print('|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|')
    for r in rows:
        a, i = r['all'], r['interior']
        print('| %s | %s | %.3f | %.3f | %.3f | %d | %.3f | %.3f | %d | %d | %d |' % (
            r['case'], r['pair'], a['differ_pct'], a['over1_pct'], a['over2_pct'],
            a['max'], i['over1_pct'], i['over2_pct'], i['max'], r['only_a'],
            r['only_b']))


if __name__ == '__main__':
    main()
