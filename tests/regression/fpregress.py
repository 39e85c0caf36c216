"""Shared helpers of the regression scripts (update_refs.py, run_scene.py,
measure.py): the case list (cases.txt), running the renderers (one image
per process, or many in one process with the tools' --batch mode) and the
batch image comparison (regress_compare)."""

import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_ROOT = os.path.dirname(os.path.dirname(HERE))
SHARED_DATA = os.path.join(os.path.dirname(SOURCE_ROOT), 'shared', 'data')
REF_DIR = os.path.join(SOURCE_ROOT, 'data', 'ref')

# fastphong mode -> the reference mode it is compared against
REF_MODE = {'flat': 'flat', 'gouraud': 'gouraud', 'phong': 'phong',
            'fastphong': 'phong'}


class Case:
    def __init__(self, cid, source, modes, live):
        self.id = cid
        self.source = source
        self.modes = modes
        self.live = live

    def source_args(self):
        """Command-line arguments selecting the scene, for both renderers."""
        if self.source.startswith('builtin:'):
            return ['--scene', self.source[len('builtin:'):]]
        return ['--scene-file', os.path.join(SOURCE_ROOT, self.source)]

    def ref_path(self, mode):
        return os.path.join(REF_DIR, '%s-%s.png' % (self.id, REF_MODE[mode]))

    def shared_missing(self):
        """The reason this case cannot run here, or None."""
        if self.live and not os.path.isdir(SHARED_DATA):
            return 'shared meshes not found at %s' % SHARED_DATA
        if self.live and os.environ.get('FASTPHONG_REGRESS_VTK') == '0':
            return 'OBJ meshes need VTK, and this build has none (meson option vtk)'
        return None


def read_cases(path=os.path.join(HERE, 'cases.txt')):
    """Returns (size string, [Case])."""
    size = '256x256'
    cases = []
    with open(path) as f:
        for line in f:
            words = line.split('#', 1)[0].split()
            if not words:
                continue
            if words[0] == 'size':
                size = words[1]
                continue
            live = words[-1] == 'live'
            modes = words[2:-1] if live else words[2:]
            cases.append(Case(words[0], words[1], modes, live))
    return size, cases


def find_case(cid):
    size, cases = read_cases()
    for c in cases:
        if c.id == cid:
            return size, c
    raise SystemExit('unknown case %r (see %s)' % (cid, os.path.join(HERE, 'cases.txt')))


def run_json(cmd, env=None):
    """Runs a tool that prints one JSON line; returns (exit code, dict)."""
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, env=env)
    if p.stderr:
        sys.stderr.write(p.stderr)
    data = {}
    for line in p.stdout.splitlines():
        line = line.strip()
        if line.startswith('{'):
            data = json.loads(line)
    return p.returncode, data


def render(tool, case, mode, size, out, clear_alpha=None, extra=(), env=None):
    """Renders case in mode with fastphong-render or fastphong-ref."""
    cmd = [tool] + case.source_args() + ['--shading', mode, '--size', size,
                                         '--out', out] + list(extra)
    if clear_alpha is not None:
        cmd += ['--clear-alpha', str(clear_alpha)]
    rc, data = run_json(cmd, env=env)
    if rc != 0:
        raise RuntimeError('%s failed (exit %d)' % (' '.join(cmd), rc))
    return data


def render_args(case, mode, size, out, clear_alpha=None, extra=()):
    """The arguments of one render of case in mode (both renderers)."""
    args = case.source_args() + ['--shading', mode, '--size', size, '--out', out] + list(extra)
    if clear_alpha is not None:
        args += ['--clear-alpha', str(clear_alpha)]
    return args


def render_batch(tool, runs, env=None):
    """Renders many images in one process of fastphong-render or
    fastphong-ref (--batch: one line of tab-separated arguments per run).
    runs: a list of argument lists (render_args).  Returns a list with,
    per run, its JSON dict, or None when it failed (its messages are on
    stderr)."""
    with tempfile.NamedTemporaryFile('w', suffix='.batch', delete=False) as f:
        for args in runs:
            if any('\t' in a or '\n' in a for a in args):
                raise RuntimeError('argument with a tab or newline: %r' % args)
            f.write('\t'.join(args) + '\n')
        batch = f.name
    try:
        p = subprocess.run([tool, '--batch', batch], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, universal_newlines=True, env=env)
    finally:
        os.remove(batch)
    if p.stderr:
        sys.stderr.write(p.stderr)
    lines = [json.loads(l) for l in p.stdout.splitlines() if l.strip().startswith('{')]
    if len(lines) != len(runs):
        raise RuntimeError('%s --batch: %d result lines for %d runs (exit %d)'
                           % (tool, len(lines), len(runs), p.returncode))
    return [None if 'batch_line' in d else d for d in lines]


def compare_batch(tool, pairs):
    """Compares image pairs in one regress_compare process (OpenImageIO's
    ImageBufAlgo::compare, as idiff).  pairs: tuples (name, image, reference,
    fail, failpercent, warn, warnpercent, diff path or '-', diff scale), the
    thresholds in idiff's units.  Prints the reports; returns {name:
    'PASS' | 'WARNING' | 'FAILURE...'} (a pair without a result line is
    missing)."""
    with tempfile.NamedTemporaryFile('w', suffix='.jobs', delete=False) as f:
        for p in pairs:
            f.write('\t'.join('%.6g' % x if isinstance(x, float) else str(x) for x in p) + '\n')
        jobs = f.name
    try:
        p = subprocess.run([tool, jobs], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           universal_newlines=True)
    finally:
        os.remove(jobs)
    results = {}
    names = {x[0] for x in pairs}
    for line in p.stdout.splitlines():
        print(line)
        head, sep, rest = line.partition(': ')
        if sep and head in names and rest.split(':')[0] in ('PASS', 'WARNING', 'FAILURE'):
            results[head] = rest
    return results
