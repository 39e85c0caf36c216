#!/usr/bin/env python3
"""One regression test: a scene of cases.txt in each of its modes, rendered
with fastphong-render and compared with the references real Mesa made.

  run_scene.py --render R --compare C --case ID --log-dir D
               --thresholds MODE=F,P,W,Q [--thresholds ...]
               [--ref-tool fastphong-ref]

For every mode of the scene (and fastphong, against the phong reference,
when it has one) F and W are in 1/255 units, P and Q in percent of the
pixels: a case fails when more than P % of its pixels have a channel off
by more than F/255 (idiff -fail F/255 -failpercent P), and warns likewise
with W and Q.  The reference is data/ref/ID-REFMODE.png (REFMODE: phong for
fastphong, else the mode); for `live` scenes (shared meshes) it is rendered
now with fastphong-ref --backend osmesa.

All the scene's images are rendered in one fastphong-render process
(--batch), the live references in one fastphong-ref process, and compared
in one regress_compare process (OpenImageIO's ImageBufAlgo::compare, as
idiff), so the test pays each tool's start-up once.  Every case prints
idiff's report and a line 'ok ID-MODE', 'WARNING ID-MODE' or
'FAIL ID-MODE: why'.  On a failure (and a warning) the fastphong image and
|difference| x16 are left in D as ID-MODE.png and ID-MODE-diff.png.

Exit: 0 every case passed (warnings allowed), 1 a case failed, 77 skipped
(shared meshes or fastphong-ref missing), 99 setup error.
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fpregress as fr  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--render', required=True)
    ap.add_argument('--compare', required=True)
    ap.add_argument('--ref-tool', default='')
    ap.add_argument('--case', required=True)
    ap.add_argument('--log-dir', required=True)
    ap.add_argument('--thresholds', action='append', default=[],
                    help='MODE=FAIL,FAILPERCENT,WARN,WARNPERCENT')
    args = ap.parse_args()

    size, case = fr.find_case(args.case)
    thresholds = {}
    for t in args.thresholds:
        mode, _, v = t.partition('=')
        thresholds[mode] = [float(x) for x in v.split(',')]
    modes = list(case.modes) + (['fastphong'] if 'phong' in case.modes else [])
    missing = [m for m in modes if m not in thresholds or len(thresholds[m]) != 4]
    if missing:
        print('ERROR %s: no thresholds for %s' % (case.id, ', '.join(missing)))
        return 99
    os.makedirs(args.log_dir, exist_ok=True)
    names = {m: '%s-%s' % (case.id, m) for m in modes}
    outs = {m: os.path.join(args.log_dir, names[m] + '.png') for m in modes}
    diffs = {m: os.path.join(args.log_dir, names[m] + '-diff.png') for m in modes}
    for m in modes:
        for stale in (outs[m], diffs[m]):
            if os.path.exists(stale):
                os.remove(stale)

    why = case.shared_missing()
    if why:
        print('SKIP %s: %s' % (case.id, why))
        return 77
    refs = {}
    if case.live:
        if not args.ref_tool:
            print('SKIP %s: live references need fastphong-ref (meson option '
                  'osmesa), not built' % case.id)
            return 77
        ref_modes = sorted({fr.REF_MODE[m] for m in modes})
        paths = {r: os.path.join(args.log_dir, '%s-%s.ref.png' % (case.id, r))
                 for r in ref_modes}
        try:
            infos = fr.render_batch(args.ref_tool, [
                fr.render_args(case, r, size, paths[r], extra=['--backend', 'osmesa'])
                for r in ref_modes])
        except RuntimeError as e:
            print('SKIP %s: cannot render the live references: %s' % (case.id, e))
            return 77
        if None in infos:
            print('SKIP %s: cannot render the live references (messages above)' % case.id)
            return 77
        print('live references: %s, %s' % (infos[0].get('gl_renderer'),
                                           infos[0].get('gl_version')))
        refs = {m: paths[fr.REF_MODE[m]] for m in modes}
    else:
        refs = {m: case.ref_path(m) for m in modes}
        absent = sorted({r for r in refs.values() if not os.path.exists(r)})
        if absent:
            print('ERROR %s: references missing: %s; run `ninja update-refs`'
                  % (case.id, ', '.join(absent)))
            return 99

    failed = []
    try:
        infos = fr.render_batch(args.render, [fr.render_args(case, m, size, outs[m])
                                              for m in modes])
    except RuntimeError as e:
        print('FAIL %s: %s' % (case.id, e))
        return 1
    pairs = []
    for m, info in zip(modes, infos):
        if info is None:
            failed.append(names[m])
            print('FAIL %s: fastphong-render failed (messages above)' % names[m])
            continue
        print('%s: fastphong: %s' % (names[m], info))
        f, fp, w, wp = thresholds[m]
        print('%s: idiff-equivalent: -fail %.6g -failpercent %g -warn %.6g -warnpercent %g '
              '-abs -scale 16 -o %s %s %s'
              % (names[m], f / 255.0, fp, w / 255.0, wp, diffs[m], outs[m], refs[m]))
        pairs.append((names[m], outs[m], refs[m], f / 255.0, fp, w / 255.0, wp, diffs[m], 16))
    results = fr.compare_batch(args.compare, pairs) if pairs else {}

    for m in modes:
        name = names[m]
        if name in failed:
            continue
        r = results.get(name, 'FAILURE: no result from regress_compare')
        if r == 'PASS':
            print('ok   %s' % name)
            os.remove(outs[m])
        elif r == 'WARNING':
            print('WARNING %s: above the warn threshold; kept %s and %s'
                  % (name, outs[m], diffs[m]))
        else:
            failed.append(name)
            print('FAIL %s (%s): fastphong image %s, |difference| x16 %s, reference %s'
                  % (name, r, outs[m], diffs[m], refs[m]))
    if case.live and not failed:
        for p in set(refs.values()):
            os.remove(p)
    print('%s: %d of %d cases passed%s' % (case.id, len(modes) - len(failed), len(modes),
                                          ': failed ' + ', '.join(failed) if failed else ''))
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
