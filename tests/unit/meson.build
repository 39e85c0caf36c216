# White-box tests of single stages (suite 'unit').  Most link the static
# core and see the private stage headers; test_traversal_identical uses the
# public API and the apps' scene library (and its VTK mesh loader when the
# build has VTK).
unit_tests = {
  'forward_diff' : 'test_forward_diff.c',
  'taylor' : 'test_taylor.c',
  'lighting' : 'test_lighting.c',
  'fastpath' : 'test_fastpath.c',
  'stress' : 'test_stress.c',
}
foreach name, src : unit_tests
  exe = executable('test_' + name, src,
                   dependencies : fastphong_core_dep,
                   include_directories : fpt_inc)
  test(name, exe, suite : 'unit', env : test_env, timeout : 120)
endforeach

exe = executable('test_fastphong_work', 'test_fastphong_work.c',
                 dependencies : fp_scene_lib_dep,
                 include_directories : fpt_inc)
test('fastphong_work', exe, suite : 'unit', env : test_env, timeout : 300)

exe = executable('test_pipeline', 'test_pipeline.c',
                 dependencies : fp_scene_lib_dep,
                 include_directories : fpt_inc)
test('pipeline', exe, suite : 'unit', env : test_env, timeout : 120)

exe = executable('test_traversal_identical', 'test_traversal_identical.c',
                 dependencies : fp_scene_lib_dep,
                 include_directories : fpt_inc)
test('traversal_identical', exe, suite : 'unit', env : test_env, timeout : 120)

exe = executable('test_traversal_props', 'test_traversal_props.c',
                 dependencies : fastphong_core_dep,
                 include_directories : fpt_inc)
test('traversal_props', exe, suite : 'unit', env : test_env, timeout : 120)

# Threads: byte-identical images and exact per-triangle statistics for
# 1, 2, 3 and 8 threads (also built under ThreadSanitizer by .ci/run).
exe = executable('test_threads', 'test_threads.c',
                 dependencies : fp_scene_lib_dep,
                 include_directories : fpt_inc)
test('threads', exe, suite : ['unit', 'threads'], env : test_env, timeout : 600)
