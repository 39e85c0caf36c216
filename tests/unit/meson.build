# White-box tests of single stages (suite 'unit').  Most link the static
# core and see the private stage headers; test_traversal_identical uses the
# public API and the apps' scene library (and its VTK mesh loader when the
# build has VTK).
# Timeouts: the budgets of tests/README.md (about 9x the time measured on
# the development machine, so a 3x slower machine stays within a third).
# Priorities: the longest tests start first, so that they do not run alone
# at the end of `meson test` (higher starts earlier; default 0).
unit_tests = {
  'visit_counts' : ['test_visit_counts.c', 30, 0],   # hand-worked triangles
  'scan' : ['test_scan.c', 60, 0],                   # scanline runs: stepped = divided
  'stepping' : ['test_stepping.c', 30, 0],           # interp.h's vocabulary
  'forward_diff' : ['test_forward_diff.c', 480, 30],
  'taylor' : ['test_taylor.c', 30, 0],
  'lighting' : ['test_lighting.c', 30, 0],
  'fastpath' : ['test_fastpath.c', 120, 10],
  'stress' : ['test_stress.c', 240, 20],
  'simd_spans' : ['test_simd_spans.c', 60, 0],
  'simd_vertex' : ['test_simd_vertex.c', 30, 0],     # SIMD vertex phase = scalar, bit for bit
  'span_runs' : ['test_span_runs.c', 30, 0],         # batch linear spans = one by one
  'fastphong_bound' : ['test_fastphong_bound.c', 120, 10],
  'planes' : ['test_planes.c', 30, 0],               # set-up's planes in bulk = one by one
}
foreach name, t : unit_tests
  exe = executable('test_' + name, t[0],
                   dependencies : fastphong_core_dep,
                   include_directories : fpt_inc)
  test(name, exe, suite : 'unit', env : test_env, timeout : t[1], priority : t[2])
endforeach

exe = executable('test_fastphong_work', 'test_fastphong_work.c',
                 dependencies : fp_scene_lib_dep,
                 include_directories : fpt_inc)
test('fastphong_work', exe, suite : 'unit', env : test_env, timeout : 60)

exe = executable('test_pipeline', 'test_pipeline.c',
                 dependencies : fp_scene_lib_dep,
                 include_directories : fpt_inc)
test('pipeline', exe, suite : 'unit', env : test_env, timeout : 30)

exe = executable('test_traversal_identical', 'test_traversal_identical.c',
                 dependencies : fp_scene_lib_dep,
                 include_directories : fpt_inc)
test('traversal_identical', exe, suite : 'unit', env : test_env, timeout : 90)

exe = executable('test_traversal_props', 'test_traversal_props.c',
                 dependencies : fastphong_core_dep,
                 include_directories : fpt_inc)
test('traversal_props', exe, suite : 'unit', env : test_env, timeout : 120,
     priority : 10)

# Threads: byte-identical images and exact per-triangle statistics for
# 1, 2, 3 and 8 threads; suite 'thread' is the ThreadSanitizer stage's
# (.ci/run, with FPT_QUICK=1).
exe = executable('test_threads', 'test_threads.c',
                 dependencies : fp_scene_lib_dep,
                 include_directories : fpt_inc)
test('threads', exe, suite : ['unit', 'thread'], env : test_env, timeout : 300,
     priority : 5)

# SIMD span functions: every level the CPU supports gives the scalar bytes.
exe = executable('test_simd', 'test_simd.c',
                 dependencies : fp_scene_lib_dep,
                 include_directories : fpt_inc)
test('simd', exe, suite : 'unit', env : test_env, timeout : 300, priority : 5)
