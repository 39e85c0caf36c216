#!/usr/bin/env python3
"""The command-line tools under bad input and in daily use (meson suite 'cli').

    run_cli.py [tool paths] bad         the corpus of cases.txt
    run_cli.py [tool paths] conventions --help, --version, full disk
    run_cli.py [tool paths] formats     every mesh format renders as its OBJ
    run_cli.py [tool paths] viewer      the viewer's keys under xvfb-run

--tools a,b restricts bad and conventions to those tools (the bench
programs' cases run as their own test, tests/cli/bench).  With
FASTPHONG_CLI_SUBSET=asan in the environment, bad runs only the cases
marked [asan] in cases.txt (CI's sanitizer stage).

Each prints one line per check and a closing 'N passed, N failed' line;
exits 0 when all passed, 1 otherwise, 77 when nothing could run.
"""
import argparse
import json
import os
import resource
import shlex
import signal
import subprocess
import sys
import tempfile

TOOLS = ('render', 'ref', 'viewer', 'compare', 'accuracy', 'traversal')
TOOL_NAMES = {
    'render': 'fastphong-render', 'ref': 'fastphong-ref', 'viewer': 'fastphong-viewer',
    'compare': 'fastphong-compare', 'accuracy': 'accuracy', 'traversal': 'traversal',
}


class Results:
    def __init__(self):
        self.passed = 0
        self.failed = 0
        self.skipped = 0

    def ok(self, name):
        self.passed += 1
        print('ok   %s' % name)

    def fail(self, name, why):
        self.failed += 1
        print('FAIL %s: %s' % (name, why))

    def skip(self, name, why):
        self.skipped += 1
        print('skip %s: %s' % (name, why))

    def close(self):
        print('%d passed, %d failed, %d skipped' % (self.passed, self.failed, self.skipped))
        if self.failed:
            return 1
        return 0 if self.passed else 77


def tool_env():
    env = dict(os.environ)
    # a reader that crashes in the mesh-reading child is reported by the
    # parent; under AddressSanitizer let the child die of the signal
    asan = env.get('ASAN_OPTIONS', '')
    env['ASAN_OPTIONS'] = (asan + ':' if asan else '') + 'handle_segv=0'
    return env


def run(cmd, cwd=None, limit_fsize=None, timeout=120, env_extra=None):
    def pre():
        if limit_fsize is not None:
            # a full disk: writes past the limit fail with EFBIG
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit_fsize, limit_fsize))
    env = tool_env()
    env.update(env_extra or {})
    return subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          stdin=subprocess.DEVNULL, timeout=timeout, env=env,
                          preexec_fn=pre if limit_fsize is not None else None)


def check_stderr(tool, err):
    """Every stderr line is 'TOOL: ...'; returns the offending line or None."""
    prefix = TOOL_NAMES[tool] + ': '
    for line in err.splitlines():
        if not line.startswith(prefix):
            return line
    return None


def new_tmp(base):
    d = tempfile.mkdtemp(dir=base)
    os.mkdir(os.path.join(d, 'dir.obj'))
    os.mkfifo(os.path.join(d, 'fifo.obj'))
    for n in ('a.png', 'b.png'):
        with open(os.path.join(d, n), 'wb') as f:
            f.write(b'not a png')
    return d


def parse_cases(path, subset=False):
    """The cases of cases.txt: (lineno, tools, exit, args, fragment).  With
    subset, only the lines marked '[asan]' (the sanitizer stage's sample)."""
    cases = []
    with open(path) as f:
        for lineno, line in enumerate(f, 1):
            line = line.rstrip('\n')
            if not line.strip() or line.lstrip().startswith('#'):
                continue
            parts = [p.strip() for p in line.split('|', 3)]
            if len(parts) != 4:
                raise SystemExit('%s:%d: want TOOLS | EXIT | ARGS | FRAGMENT' % (path, lineno))
            marked = parts[0].startswith('[asan]')
            if marked:
                parts[0] = parts[0][len('[asan]'):].strip()
            if subset and not marked:
                continue
            tools = []
            for t in parts[0].split(','):
                t = t.strip()
                tools += (['render'] if t == 'scene' else
                          ['render', 'ref', 'viewer'] if t == 'scene+' else [t])
            for t in tools:
                if t not in TOOLS:
                    raise SystemExit('%s:%d: unknown tool %s' % (path, lineno, t))
            cases.append((lineno, tools, int(parts[1]), parts[2], parts[3]))
    return cases


def expand(args, corpus, good, tmp):
    out = []
    for a in shlex.split(args):
        if a.startswith('@'):
            a = os.path.join(corpus, a[1:])
        out.append(a.replace('{good}', good).replace('{tmp}', tmp))
    return out


def run_case(opt, base, lineno, tool, code, args, frag):
    """Runs one case; returns (name, None) when it passed, else (name, why)."""
    name = '%s:%d %s %s' % (os.path.basename(opt.cases), lineno, tool, args)
    exe = getattr(opt, tool)
    if not exe:
        return name, 'skip: tool not built'
    if not opt.vtk and ('--mesh' in args or 'mesh.scene' in args):
        return name, 'skip: built without VTK'
    tmp = new_tmp(base)
    before = set(os.listdir(tmp))
    argv = expand(args, opt.corpus, opt.good, tmp)
    extra = []
    if tool in ('render', 'ref'):
        if not any(a.startswith('--out') for a in argv):
            extra += ['--out', os.path.join(tmp, 'out.png')]
        if not any(a.startswith('--size') for a in argv):
            extra += ['--size', '64x64']
    elif tool == 'viewer' and not any(a in ('--check', '--script') for a in argv):
        if not any(a.startswith('--frames') for a in argv):
            extra += ['--frames', '1']
        if not any(a.startswith('--size') for a in argv):
            extra += ['--size', '64x64']
    try:
        p = run([exe] + extra + argv)
    except subprocess.TimeoutExpired:
        return name, 'timed out'
    err = p.stderr.decode('utf-8', 'replace')
    want_frag = frag.replace('{tmp}', tmp).replace('{good}', opt.good)
    after = set(os.listdir(tmp))
    if p.returncode != code:
        return name, 'exit %d, want %d; stderr: %s' % (p.returncode, code, err.strip())
    if want_frag not in err:
        return name, 'stderr lacks %r: %s' % (want_frag, err.strip())
    if check_stderr(tool, err):
        return name, 'stderr line without "%s: ": %r' % (TOOL_NAMES[tool], check_stderr(tool, err))
    if after != before:
        return name, 'files left behind: %s' % sorted(after - before)
    if p.stdout:
        return name, 'printed on stdout after a failure: %r' % p.stdout[:200]
    return name, None


def bad_inputs(opt, res):
    import concurrent.futures
    base = tempfile.mkdtemp(prefix='fp-cli-')
    subset = os.environ.get('FASTPHONG_CLI_SUBSET', '') == 'asan'
    jobs = [(lineno, tool, code, args, frag)
            for lineno, tools, code, args, frag in parse_cases(opt.cases, subset)
            for tool in tools if tool in opt.tools]
    if subset:
        print('FASTPHONG_CLI_SUBSET=asan: the %d runs of the cases marked [asan] '
              '(of %d runs in all)' % (len(jobs), sum(
                  1 for c in parse_cases(opt.cases) for t in c[1] if t in opt.tools)))
    # two at a time: the machine has two cores, and each tool start is
    # mostly its shared libraries' start-up
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as ex:
        for name, why in ex.map(lambda j: run_case(opt, base, *j), jobs):
            if why is None:
                res.ok(name)
            elif why.startswith('skip: '):
                res.skip(name, why[6:])
            else:
                res.fail(name, why)


def conventions(opt, res):
    import re
    for tool in opt.tools:
        exe = getattr(opt, tool)
        if not exe:
            res.skip('%s --help' % tool, 'tool not built')
            continue
        p = run([exe, '--help'])
        out = p.stdout.decode()
        if p.returncode != 0 or not out.startswith('usage: %s ' % TOOL_NAMES[tool]) or p.stderr:
            res.fail('%s --help' % tool, 'exit %d, stdout %r, stderr %r'
                     % (p.returncode, out[:80], p.stderr[:200]))
        elif 'Exit status: 0 success, 1 failure' not in out or '2 usage error' not in out:
            res.fail('%s --help' % tool, 'no exit statuses in the help')
        else:
            res.ok('%s --help' % tool)
        p = run([exe, '--version'])
        out = p.stdout.decode()
        if p.returncode != 0 or not re.match(r'^%s \(fastphong [0-9.]+\)\n$' % TOOL_NAMES[tool], out):
            res.fail('%s --version' % tool, 'exit %d, stdout %r' % (p.returncode, out))
        else:
            res.ok('%s --version' % tool)

    # a full disk (item 3): image writers and --stats report it, and no
    # partial file is left, neither at the path nor as a temporary file
    base = tempfile.mkdtemp(prefix='fp-cli-disk-')
    for tool in [t for t in ('render', 'ref') if t in opt.tools]:
        exe = getattr(opt, tool)
        if not exe:
            res.skip('%s full disk' % tool, 'tool not built')
            continue
        for ext in ('png', 'tif', 'exr') if tool == 'render' else ('png',):
            name = '%s full disk .%s' % (tool, ext)
            tmp = tempfile.mkdtemp(dir=base)
            out = os.path.join(tmp, 'out.' + ext)
            p = run([exe, '--scene', 'sphere', '--size', '256x256', '--out', out],
                    limit_fsize=2000)
            err = p.stderr.decode()
            if p.returncode != 1 or 'out.' + ext not in err or os.listdir(tmp):
                res.fail(name, 'exit %d, stderr %r, left %s' % (p.returncode, err, os.listdir(tmp)))
            else:
                res.ok(name)
            if ext != 'png':
                continue
            # the same write succeeds with room, and the file is whole
            p = run([exe, '--scene', 'sphere', '--size', '256x256', '--out', out])
            if p.returncode != 0 or sorted(os.listdir(tmp)) != ['out.' + ext]:
                res.fail(name + ' (with room)', 'exit %d, files %s' % (p.returncode, os.listdir(tmp)))
            else:
                res.ok(name + ' (with room)')
    # a missing image module (fastphong-image.so, apps/common/cli.h) is a
    # broken installation, a runtime failure (1), not a usage error (2)
    missing = {'FASTPHONG_IMAGE_MODULE': os.path.join(base, 'no-such-module.so')}
    for tool, args in (('render', ['--scene', 'sphere', '--size', '16x16', '--out', 'out.png']),
                       ('ref', ['--scene', 'sphere', '--size', '16x16', '--out', 'out.png']),
                       ('compare', ['--diff', 'd.png', 'a.png', 'b.png'])):
        if tool not in opt.tools:
            continue
        name = '%s without the image module' % tool
        if not getattr(opt, tool):
            res.skip(name, 'tool not built')
            continue
        tmp = tempfile.mkdtemp(dir=base)
        for n in ('a.png', 'b.png') if tool == 'compare' else ():
            with open(os.path.join(tmp, n), 'wb') as f:
                f.write(b'not a png')
        before = sorted(os.listdir(tmp))
        p = run([os.path.abspath(getattr(opt, tool))] + args, cwd=tmp, env_extra=missing)
        err = p.stderr.decode()
        if (p.returncode != 1 or "cannot load the image module '%s'" % missing[
                'FASTPHONG_IMAGE_MODULE'] not in err or check_stderr(tool, err)
                or sorted(os.listdir(tmp)) != before):
            res.fail(name, 'exit %d (want 1), stderr %r, files %s'
                     % (p.returncode, err, os.listdir(tmp)))
        else:
            res.ok(name)

    if opt.render and 'render' in opt.tools:
        tmp = tempfile.mkdtemp(dir=base)
        csv = os.path.join(tmp, 'stats.csv')
        p = run([opt.render, '--scene', 'default', '--size', '128x128', '--stats', csv],
                limit_fsize=4000)
        if p.returncode != 1 or 'stats.csv' not in p.stderr.decode() or os.listdir(tmp):
            res.fail('render --stats full disk', 'exit %d, stderr %r, left %s'
                     % (p.returncode, p.stderr.decode(), os.listdir(tmp)))
        else:
            res.ok('render --stats full disk')
        # the output format is checked before any rendering: a bad name
        # fails at once even for a large image
        p = run([opt.render, '--size', '16384x16384', '--frames', '1000000',
                 '--out', os.path.join(tmp, 'x.nosuchformat')], timeout=20)
        if p.returncode != 2:
            res.fail('render checks --out first', 'exit %d' % p.returncode)
        else:
            res.ok('render checks --out first')


def render_images(opt, tool, runs, tmp):
    """Renders [(args, out)] at 64x64 in one process of the tool (--batch,
    one line of tab-separated arguments per run): the images of 'formats'
    pay the tool's start-up once.  Returns the outputs."""
    batch = os.path.join(tmp, '%s.batch' % tool)
    with open(batch, 'w') as f:
        for args, out in runs:
            f.write('\t'.join(args + ['--size', '64x64', '--out', out]) + '\n')
    p = run([getattr(opt, tool), '--batch', batch])
    lines = p.stdout.decode().splitlines()
    if p.returncode != 0 or len(lines) != len(runs):
        raise RuntimeError('%s --batch: exit %d, %d result lines for %d runs: %s'
                           % (tool, p.returncode, len(lines), len(runs),
                              p.stderr.decode().strip()))
    return [out for _, out in runs]


def same_image(opt, a, b):
    """True when two PNGs the same tool wrote hold the same pixels: its
    encoder is deterministic, so equal pixels give equal bytes."""
    with open(a, 'rb') as fa, open(b, 'rb') as fb:
        return fa.read() == fb.read()


def formats(opt, res):
    if not opt.vtk:
        res.skip('formats', 'built without VTK')
        return
    tmp = tempfile.mkdtemp(prefix='fp-cli-formats-')
    g = lambda n: os.path.join(opt.good, n)
    for tool in ('render', 'ref'):
        if not getattr(opt, tool):
            res.skip('%s formats' % tool, 'tool not built')
            continue
        # the loading is shared: fastphong-ref samples one format
        exts = ('ply', 'stl', 'vtp', 'vtk') if tool == 'render' else ('stl',)
        out = lambda n: os.path.join(tmp, '%s-%s.png' % (tool, n))
        runs = [(['--mesh', g('pyramid.obj')], out('obj'))]
        runs += [(['--mesh', g('pyramid.' + ext)], out(ext)) for ext in exts]
        if tool == 'render':
            runs += [(['--mesh', g('pyramid.obj'), '--no-normals'], out('facet')),
                     (['--mesh', g('pyramid-normals.obj'), '--no-normals'], out('facet-vn')),
                     (['--mesh', g('pyramid.obj'), '--flip-normals'], out('flip'))]
        try:
            render_images(opt, tool, runs, tmp)
        except RuntimeError as e:
            res.fail('%s formats' % tool, str(e))
            continue
        ref = out('obj')
        for ext in exts:
            name = '%s: pyramid.%s renders as pyramid.obj' % (tool, ext)
            if same_image(opt, ref, out(ext)):
                res.ok(name)
            else:
                res.fail(name, 'images differ: %s %s' % (ref, out(ext)))
        if tool != 'render':
            continue
        checks = [
            ('--no-normals differs from smooth normals', not same_image(opt, ref, out('facet'))),
            ('--no-normals ignores the file\'s normals',
             same_image(opt, out('facet'), out('facet-vn'))),
            ('--flip-normals shows the inside', not same_image(opt, ref, out('flip'))),
        ]
        for n, good in checks:
            (res.ok if good else lambda x: res.fail(x, 'images'))('%s: %s' % (tool, n))


def viewer(opt, res):
    if not opt.viewer or not opt.xvfb_run:
        res.skip('viewer keys', 'viewer or xvfb-run missing')
        return
    tmp = tempfile.mkdtemp(prefix='fp-cli-viewer-')
    script = ['H', 'H', 'V', 'V', 'drag:40:10', 'R', 'scroll:3', 'R', '1', '4', 'S',
              'size:200x150']
    cmd = [opt.xvfb_run, '-a', '-s', '-screen 0 1024x768x24', opt.viewer,
           '--scene', 'sphere', '--size', '160x120', '--frames', str(len(script) + 1),
           '--check', '--shots', tmp, '--script', ','.join(script)]
    p = run(cmd, timeout=120)
    if p.returncode != 0:
        res.fail('viewer keys', 'exit %d: %s' % (p.returncode, p.stderr.decode().strip()))
        return
    st = json.loads(p.stdout.decode())
    h = st['window_hashes']
    # h[k] is the window after action k-1
    expect = [
        ('every frame shows exactly fastphong\'s buffer', st['mismatched_frames'] == 0),
        ('H hides the HUD', h[1] != h[0]),
        ('H again shows it as before', h[2] == h[0]),
        ('V shows the heatmap', h[3] != h[0]),
        ('V again: the shaded image as before', h[4] == h[0]),
        ('mouse drag orbits', h[5] != h[0]),
        ('R resets the orbit', h[6] == h[0]),
        ('the wheel zooms', h[7] != h[0]),
        ('R resets the zoom', h[8] == h[0]),
        ('1 switches to flat shading', h[9] != h[0]),
        ('4 back to fast Phong', h[10] == h[0]),
        ('S saves a screenshot', os.listdir(tmp) == ['fastphong-000.png']),
        ('the window resizes and the image follows', st['width'] == 200 and st['height'] == 150
         and h[12] != h[11]),
    ]
    for n, good in expect:
        (res.ok if good else lambda x: res.fail(x, 'hashes %s' % h))('viewer: ' + n)
    if opt.compare and os.listdir(tmp):
        # the screenshot is the window of that frame: HUD and all
        shot = os.path.join(tmp, 'fastphong-000.png')
        p2 = run([opt.compare, shot, shot])
        (res.ok if p2.returncode == 0 else lambda x: res.fail(x, 'unreadable'))(
            'viewer: the screenshot is a readable PNG')


def main():
    ap = argparse.ArgumentParser()
    for t in TOOLS:
        ap.add_argument('--' + t, default='')
    ap.add_argument('--xvfb-run', default='')
    ap.add_argument('--vtk', type=int, default=1)
    ap.add_argument('--corpus', required=True)
    ap.add_argument('--good', required=True)
    ap.add_argument('--cases', required=True)
    ap.add_argument('--tools', default=','.join(TOOLS),
                    help='the tools whose cases run (bad, conventions)')
    ap.add_argument('what', nargs='+', choices=['bad', 'conventions', 'formats', 'viewer'])
    opt = ap.parse_args()
    opt.tools = [t for t in opt.tools.split(',') if t]
    for t in opt.tools:
        if t not in TOOLS:
            ap.error('unknown tool %s' % t)
    res = Results()
    # every temporary directory below one, removed at the end
    import shutil
    top = tempfile.mkdtemp(prefix='fp-cli-run-')
    tempfile.tempdir = top
    try:
        for what in opt.what:
            {'bad': bad_inputs, 'conventions': conventions, 'formats': formats,
             'viewer': viewer}[what](opt, res)
    finally:
        tempfile.tempdir = None
        shutil.rmtree(top, ignore_errors=True)
    return res.close()


if __name__ == '__main__':
    sys.exit(main())
