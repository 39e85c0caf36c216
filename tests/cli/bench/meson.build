# The CLI corpus (tests/cli/cases.txt) and the --help/--version conventions
# of the bench programs accuracy and traversal.  Wired in the top-level
# meson.build after bench/, whose programs it runs; suites cli and bench:
# `bash quickstart.sh test` leaves out the suite bench, so it does not build
# bench/ (CI runs this test in its ASan+UBSan CLI stage, which builds the
# two programs; a plain `meson test` runs it too).
if is_variable('cli_bench_args')
  test('cli-bench', cli_python,
       args : cli_bench_args + ['--accuracy', accuracy, '--traversal', traversal],
       depends : [accuracy, traversal], env : cli_env, suite : ['cli', 'bench'],
       timeout : 300)
endif
