# Black-box tests of the public API (suite 'api').  Each is one program
# printing what it checked; exit 77 means skipped.  See the comment at the
# top of each source for what it asserts.  Timeouts: the budgets of
# tests/README.md.

test_coverage = executable('test_coverage', 'test_coverage.c',
  include_directories : fpt_inc,
  dependencies : fastphong_dep)
test('coverage', test_coverage, suite : 'api', env : test_env, timeout : 60)

# The mesh part needs the OBJ reader of apps/common (VTK) and the shared
# meshes; it is a separate test so that it can be skipped on its own.
test_watertight = executable('test_watertight', 'test_watertight.c',
  include_directories : fpt_inc,
  dependencies : [fastphong_dep, fp_scene_lib_dep])
test('watertight', test_watertight, args : ['2d'], suite : 'api', env : test_env,
     timeout : 150, priority : 15)
test('watertight_meshes', test_watertight, args : ['meshes'], suite : 'api',
     env : test_env, timeout : 60)

test_bad_input = executable('test_bad_input', 'test_bad_input.c',
  include_directories : fpt_inc,
  dependencies : fastphong_dep)
test('bad_input', test_bad_input, suite : 'api', env : test_env, timeout : 30)

test_depth_ties = executable('test_depth_ties', 'test_depth_ties.c',
  include_directories : fpt_inc,
  dependencies : fastphong_dep)
test('depth_ties', test_depth_ties, suite : 'api', env : test_env, timeout : 30)

test_unorm8 = executable('test_unorm8', 'test_unorm8.c',
  include_directories : fpt_inc,
  dependencies : fastphong_dep)
test('unorm8', test_unorm8, suite : 'api', env : test_env, timeout : 30)

test_snap = executable('test_snap', 'test_snap.c',
  include_directories : fpt_inc,
  dependencies : fastphong_dep)
test('snap', test_snap, suite : 'api', env : test_env, timeout : 60)

test_normalize = executable('test_normalize', 'test_normalize.c',
  include_directories : fpt_inc,
  dependencies : fastphong_dep)
test('normalize', test_normalize, suite : 'api', env : test_env, timeout : 30)

test_tolerance = executable('test_tolerance', 'test_tolerance.c',
  include_directories : fpt_inc,
  dependencies : fastphong_dep)
test('tolerance', test_tolerance, suite : 'api', env : test_env, timeout : 60)
