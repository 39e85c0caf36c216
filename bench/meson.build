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

#   build/bench/traversal --sizes 512,1024,2048     traversals on the cycle model
traversal_src = ['traversal.c']
traversal_deps = [fp_scene_lib_dep]
traversal_args = ['-D_POSIX_C_SOURCE=200809L']
if have_oiio
  traversal_src += 'traversal_chart.cpp'
  traversal_deps += oiio_dep
  traversal_args += '-DFASTPHONG_HAVE_OIIO=1'
endif
traversal = executable('traversal', traversal_src,
  dependencies : traversal_deps,
  c_args : traversal_args)
run_target('bench-traversal',
  command : [traversal, '--sizes', '512,1024,2048', '--count', '2000',
             '--data', meson.project_source_root() / '..' / 'shared' / 'data',
             '--csv', meson.project_build_root() / 'traversal.csv',
             '--md', meson.project_build_root() / 'traversal.md',
             '--png', meson.project_build_root() / 'traversal.png'])
