# fastphong-stats and the cycle model's overlap (suite 'stats').  Timeouts
# about 9x the worst time measured on the shared development machine
# (tests/README.md): overlap 0.4 s, coverage 9 s, single 6 s, consistency
# 14 s, bad-input 23 s (seven launches of the tool, mostly start-up).
exe = executable('test_overlap', 'test_overlap.c',
                 dependencies : fastphong_dep,
                 include_directories : fpt_inc)
test('overlap', exe, suite : 'stats', env : test_env, timeout : 30)

if not have_fastphong_stats
  message('stats suite: fastphong-stats not built (needs VTK, OpenImageIO, OSMesa or EGL)')
  subdir_done()
endif

# MALLOC_PERTURB_=0: meson sets a random MALLOC_PERTURB_ by default, which
# makes glibc fill every allocation and every freed block; the tool
# processes these tests start are mostly OpenImageIO, VTK and Mesa (LLVM)
# start-up and allocation, and the filling more than doubled their CPU time
# (tests/README.md).  The library's own tests (unit, api, fuzz, and overlap here) keep it.
stats_env = environment({'FASTPHONG_SHARED_DATA' : shared_data, 'MALLOC_PERTURB_' : '0'})
test_stats = executable('test_stats', 'test_stats.cpp',
                        dependencies : [vtk_stats_dep, fp_images_dep])
stats_work = meson.current_build_dir() / 'work'
src = meson.current_source_dir()
# Per-triangle coverage against Mesa at 512x512 (the shared meshes skip
# when ../shared/data is absent).
coverage_cases = {
  'default' : ['--scene', 'default'],
  'spot' : ['--mesh', '@shared/spot.obj'],
  'cow' : ['--mesh', '@shared/cow.obj'],
  'fandisk' : ['--mesh', '@shared/fandisk.obj'],
}
foreach name, args : coverage_cases
  test('coverage-' + name, test_stats,
       args : [fastphong_stats, stats_work / 'coverage-' + name, 'coverage', name,
               '--size', '512x512', '--shading', 'flat'] + args,
       depends : fastphong_stats, suite : 'stats', env : stats_env, timeout : 90)
endforeach
test('consistency', test_stats,
     args : [fastphong_stats, stats_work / 'consistency', 'consistency',
             '--scene', 'default', '--size', '256x256'],
     depends : fastphong_stats, suite : 'stats', env : stats_env, timeout : 150)
test('single-triangle', test_stats,
     args : [fastphong_stats, stats_work / 'single', 'single', src / 'one-triangle.obj'],
     depends : fastphong_stats, suite : 'stats', env : stats_env, timeout : 60)
test('bad-input', test_stats,
     args : [fastphong_stats, stats_work / 'bad-input', 'bad-input', src],
     depends : fastphong_stats, suite : 'stats', env : stats_env, timeout : 240)
