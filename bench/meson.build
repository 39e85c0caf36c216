# Benchmarks: built with the project, never run by `meson test`.
#   build/bench/accuracy --size 1024 --frames 3     run time against error
accuracy = executable('accuracy', 'accuracy.c',
  dependencies : fp_scene_lib_dep,
  c_args : ['-D_POSIX_C_SOURCE=200809L'])
run_target('bench-accuracy',
  command : [accuracy, '--size', '1024', '--frames', '3',
             '--data', meson.project_source_root() / '..' / 'shared' / 'data',
             '--csv', meson.project_build_root() / 'accuracy.csv',
             '--md', meson.project_build_root() / 'accuracy.md'])
