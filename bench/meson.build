# Benchmarks: built with the project, never run by `meson test`.
#   build/bench/accuracy --size 1024 --frames 3     run time against error
#   (--ref-tool: the osmesa-llvmpipe-phong row from fastphong-ref; --png:
#   the chart, with OpenImageIO; accuracy_chart.cpp and traversal_chart.cpp
#   share chart_common.h, and are compiled once, into the static library
#   fpchart that accuracy, traversal and speed link)
chart_deps = []
chart_args = []
if have_oiio
  fp_chart_lib = static_library('fpchart', 'accuracy_chart.cpp', 'traversal_chart.cpp',
                                dependencies : [fp_images_dep])
  chart_deps = [declare_dependency(link_with : fp_chart_lib, dependencies : [fp_images_dep])]
  chart_args = ['-DFASTPHONG_HAVE_OIIO=1']
endif
accuracy_src = ['accuracy.c']
accuracy_deps = [fp_scene_lib_dep] + chart_deps
accuracy_args = ['-D_POSIX_C_SOURCE=200809L'] + chart_args
accuracy = executable('accuracy', accuracy_src,
  dependencies : accuracy_deps,
  c_args : accuracy_args)
accuracy_cmd = [accuracy, '--size', '1024', '--frames', '3',
                '--data', meson.project_source_root() / '..' / 'shared' / 'data',
                '--csv', meson.project_build_root() / 'accuracy.csv',
                '--md', meson.project_build_root() / 'accuracy.md',
                '--png', meson.project_build_root() / 'accuracy.png']
if have_fastphong_ref
  accuracy_cmd += ['--ref-tool', fastphong_ref]
endif
run_target('bench-accuracy', command : accuracy_cmd)

#   build/bench/traversal --sizes 512,1024,2048     traversals on the cycle model
traversal_src = ['traversal.c']
traversal_deps = [fp_scene_lib_dep] + chart_deps
traversal_args = ['-D_POSIX_C_SOURCE=200809L'] + chart_args
traversal = executable('traversal', traversal_src,
  dependencies : traversal_deps,
  c_args : traversal_args)
run_target('bench-traversal',
  command : [traversal, '--sizes', '512,1024,2048', '--count', '2000',
             '--data', meson.project_source_root() / '..' / 'shared' / 'data',
             '--csv', meson.project_build_root() / 'traversal.csv',
             '--md', meson.project_build_root() / 'traversal.md',
             '--png', meson.project_build_root() / 'traversal.png'])

#   build/bench/speed --quick                 the speed goals against llvmpipe
#   (ninja -C build bench-speed; CSV, Markdown, PNG chart with OpenImageIO)
#   build/bench/frame --scene stanford-bunny --mode fastphong-tol1
#                                             one timed mode, no image library
#                                             (for callgrind / perf stat)
speed_src = ['speed.c']
speed_deps = [fp_scene_lib_dep] + chart_deps
speed_args = ['-D_POSIX_C_SOURCE=200809L'] + chart_args
speed = executable('speed', speed_src,
  dependencies : speed_deps,
  c_args : speed_args)
executable('frame', 'frame.c',
  dependencies : [fp_scene_lib_dep],
  c_args : ['-D_POSIX_C_SOURCE=200809L'])
speed_cmd = [speed,
             '--data', meson.project_source_root() / '..' / 'shared' / 'data',
             '--csv', meson.project_build_root() / 'speed.csv',
             '--md', meson.project_build_root() / 'speed.md',
             '--png', meson.project_build_root() / 'speed.png']
if have_fastphong_ref
  speed_cmd += ['--ref-tool', fastphong_ref]
endif

#   build/bench/vertex --gl-tool build/bench/vertex_gl    lit vertices per
#   second through fp_begin..fp_end and fp_draw_elements against llvmpipe
#   through glBegin..glEnd and glDrawElements (vertex_gl, when OSMesa is
#   found); bench/speed runs it at the end (--vertex-tool) and appends its
#   table to the Markdown
vertex = executable('vertex', 'vertex.c',
  dependencies : [fastphong_dep, m_dep],
  c_args : ['-D_POSIX_C_SOURCE=200809L'])
speed_cmd += ['--vertex-tool', vertex]
if have_osmesa
  vertex_gl = executable('vertex_gl', 'vertex_gl.c',
    dependencies : [osmesa_dep, m_dep],
    c_args : ['-D_POSIX_C_SOURCE=200809L'])
  speed_cmd += ['--vertex-gl-tool', vertex_gl]
endif
run_target('bench-speed', command : speed_cmd)
run_target('bench-speed-quick', command : speed_cmd + ['--quick'])

#   ninja -C build bench-gl     the GL row: the lit bunny in immediate mode,
#   one OSMesa program on Mesa and through fastphong's libOSMesa (gl_row.py)
if is_variable('gl_scene')
  run_target('bench-gl',
    command : [find_program('python3'), files('gl_row.py'), '--prog', gl_scene,
               '--lib', libosmesa_dir, '--size', '1024', '--frames', '10',
               '--md', meson.project_build_root() / 'gl_row.md'],
    depends : [libosmesa])
endif
