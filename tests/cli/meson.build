# CLI suite: `meson test --suite cli`.  The tools under the bad inputs of
# corpus/ (cases.txt: exit status, message, no file left behind), their
# conventions (--help, --version, a full disk), every mesh format against
# its OBJ (good/), and the viewer's keys under xvfb-run.  run_cli.py runs
# them; images are 64x64 (the viewer 160x120) so the suite takes seconds.
if not have_oiio
  message('cli suite disabled: needs OpenImageIO (fastphong-render)')
  subdir_done()
endif
cli_python = import('python').find_installation('python3')
cli_args = [files('run_cli.py'),
            '--corpus', meson.current_source_dir() / 'corpus',
            '--good', meson.current_source_dir() / 'good',
            '--cases', files('cases.txt'),
            '--vtk', have_vtk ? '1' : '0',
            '--render', fastphong_render]
# The bench programs' cases (accuracy, traversal): tests/cli/bench, wired
# in the top-level meson.build after bench/ (the test 'cli-bench', suites
# cli and bench), so that a run without the suite bench builds no bench
# program.
cli_bench_args = cli_args + ['--tools', 'accuracy,traversal', 'bad', 'conventions']
cli_args += ['--tools', 'render,ref,viewer,compare']
cli_deps = [fastphong_render]
if have_fastphong_ref
  cli_args += ['--ref', fastphong_ref]
  cli_deps += fastphong_ref
endif
if have_fastphong_compare
  cli_args += ['--compare', fastphong_compare]
  cli_deps += fastphong_compare
endif
if is_variable('fastphong_viewer')
  cli_args += ['--viewer', fastphong_viewer]
  cli_deps += fastphong_viewer
  if xvfb_run.found()
    cli_args += ['--xvfb-run', xvfb_run.full_path()]
  endif
endif
# MALLOC_PERTURB_=0: meson sets a random MALLOC_PERTURB_ by default, which
# makes glibc fill every allocation and every freed block; the tool
# processes these tests start are mostly OpenImageIO, VTK and Mesa (LLVM)
# start-up and allocation, and the filling more than doubled their CPU time
# (tests/README.md).  The library's own tests (unit, api, fuzz) keep it.
cli_env = environment()
cli_env.set('MALLOC_PERTURB_', '0')
cli_env.set('PYTHONDONTWRITEBYTECODE', '1')
foreach what : ['bad', 'conventions', 'formats', 'viewer']
  test('cli-' + what, cli_python, args : cli_args + [what], depends : cli_deps,
       env : cli_env, suite : 'cli', timeout : 900)
endforeach
