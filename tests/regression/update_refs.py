#!/usr/bin/env python3
"""Regenerates the golden references in data/ref/ with real Mesa.

  update_refs.py --ref fastphong-ref [--out DIR] [--backend osmesa]
  update_refs.py --ref fastphong-ref --check --compare regress_compare --log-dir D

For every case of cases.txt that is not `live` and every mode it lists,
renders DIR/ID-MODE.png with fastphong-ref (OSMesa, llvmpipe unless
GALLIUM_DRIVER says otherwise) and writes DIR/MANIFEST: the Mesa version,
GL_RENDERER, GL_VERSION, depth bits, image size and one line per image.
Called by `ninja update-refs` (meson run target).

--check renders the same images into D instead and compares each with the
stored one as idiff does (regress_compare, OpenImageIO's
ImageBufAlgo::compare; more than 0.1% of pixels off by over 1/255 fails;
the exact match is reported): the regression test
`refs-current`, which notices when the installed Mesa no longer makes the
stored references.  Exit 77 when fastphong-ref cannot run OSMesa.
All images are rendered in one fastphong-ref process (--batch) and, with
--check, compared in one regress_compare process.
"""

import argparse
import datetime
import hashlib
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fpregress as fr  # noqa: E402


def sha256(path):
    with open(path, 'rb') as f:
        return hashlib.sha256(f.read()).hexdigest()


def read_manifest(path):
    info = {}
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                if ':' in line and not line.startswith(' '):
                    k, v = line.split(':', 1)
                    info[k.strip()] = v.strip()
    return info


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--ref', required=True)
    ap.add_argument('--out', default=fr.REF_DIR)
    ap.add_argument('--backend', default='osmesa')
    ap.add_argument('--check', action='store_true')
    ap.add_argument('--compare', default='')
    ap.add_argument('--log-dir', default='.')
    args = ap.parse_args()

    if not args.ref:
        print('SKIP: fastphong-ref was not built (meson options osmesa, oiio)')
        return 77
    size, cases = fr.read_cases()
    jobs = [(c, m) for c in cases if not c.live for m in c.modes]
    out_dir = args.log_dir if args.check else args.out
    os.makedirs(out_dir, exist_ok=True)
    lines = []
    info = None
    failed = []
    paths = [os.path.join(out_dir, ('live-' if args.check else '') + '%s-%s.png' % (c.id, m))
             for c, m in jobs]
    try:
        infos = fr.render_batch(args.ref, [
            fr.render_args(c, m, size, p, extra=['--backend', args.backend])
            for (c, m), p in zip(jobs, paths)])
    except RuntimeError as e:
        infos = [None] * len(jobs)
        print(e)
    if None in infos:
        if args.check and infos[0] is None:
            print('SKIP: fastphong-ref cannot render with %s (messages above)' % args.backend)
            return 77
        print('FAIL: fastphong-ref failed on %s' % ', '.join(
            '%s-%s' % (c.id, m) for (c, m), i in zip(jobs, infos) if i is None))
        return 1
    info = infos[-1]
    pairs = []
    for (case, mode), path, i in zip(jobs, paths, infos):
        name = '%s-%s.png' % (case.id, mode)
        src = ' '.join(case.source_args()).replace(fr.SOURCE_ROOT + '/', '')
        lines.append('  %-24s %s  %s --shading %s  (%s)' % (
            name, sha256(path)[:16], src, mode, i['pipeline']))
        if args.check:
            # Within 1/255 on all but 0.1% of the pixels: Mesa against Mesa
            # (EGL FBO against OSMesa) differs by 1 on up to 0.017%, which a
            # CPU-feature change of llvmpipe's code generation can also cause
            # on another machine; a change in what Mesa renders is larger.
            # As `idiff -fail 0.004 -failpercent 0.1 -warn 0 -abs -scale 16
            # -od` with only its exit 0 accepted: warn 0 makes any differing
            # pixel a warning, so what passes is an exact match.
            diff = os.path.join(out_dir, 'live-' + name.replace('.png', '-diff.png'))
            pairs.append((name, path, os.path.join(args.out, name), 0.004, 0.1, 0.0, 0.0,
                          diff, 16))
        else:
            print('wrote %s' % path)
    if args.check:
        results = fr.compare_batch(args.compare, pairs)
        for (name, path, *_rest) in pairs:
            r = results.get(name, 'FAILURE: no result from regress_compare')
            same = r == 'PASS'
            print('%s: %s' % (name, 'same' if same else 'DIFFERENT (%s)' % r))
            if same:
                os.remove(path)
            else:
                failed.append(name)

    if args.check:
        stored = read_manifest(os.path.join(args.out, 'MANIFEST'))
        print('stored references: %s; %s' % (stored.get('GL_RENDERER'), stored.get('GL_VERSION')))
        print('live Mesa:         %s; %s' % (info['gl_renderer'], info['gl_version']))
        if failed:
            print('FAIL: %d of %d references differ from what this Mesa renders: %s.\n'
                  'If the difference is Mesa\'s (version, driver or CPU features), '
                  'inspect the live-*-diff.png images in %s and regenerate with '
                  '`ninja update-refs`.' % (len(failed), len(jobs), ', '.join(failed), out_dir))
            return 1
        print('all %d references match this Mesa (within 1/255 on 99.9%% of pixels)' % len(jobs))
        return 0

    version = info['gl_version']
    mesa = version[version.find('Mesa'):] if 'Mesa' in version else version
    with open(os.path.join(args.out, 'MANIFEST'), 'w') as f:
        f.write('# Golden references made by real Mesa with fastphong-ref (never by\n'
                '# fastphong).  Regenerate: ninja -C BUILD update-refs.  Cases and\n'
                '# modes: tests/regression/cases.txt.  Flat and Gouraud: fixed-function\n'
                '# pipeline; phong: GLSL per-fragment GL 1.5 lighting.\n')
        f.write('Mesa: %s\n' % mesa)
        f.write('GL_RENDERER: %s\n' % info['gl_renderer'])
        f.write('GL_VERSION: %s\n' % version)
        f.write('GL_VENDOR: %s\n' % info.get('gl_vendor'))
        f.write('backend: %s%s\n' % (args.backend, ' GALLIUM_DRIVER=' + info['gallium_driver']
                                     if info.get('gallium_driver') else ''))
        f.write('depth bits: %s\n' % info['depth_bits'])
        f.write('size: %s\n' % size)
        f.write('generated: %s\n' % datetime.date.today().isoformat())
        f.write('images (name, sha256 prefix, scene, mode):\n')
        f.write('\n'.join(lines) + '\n')
    print('wrote %s' % os.path.join(args.out, 'MANIFEST'))
    return 0


if __name__ == '__main__':
    sys.exit(main())
