# Black-box tests of the public API (suite 'api').  Each is one program
# printing what it checked; exit 77 means skipped.  See the comment at the
# top of each source for what it asserts.  Timeouts: the budgets of
# tests/README.md.

# name : timeout (s); each is test_NAME.c, linked with the public library
api_tests = {
  'coverage' : 120,   # 11.9 s in the normal build on a 2-core AMD EPYC VM (13% of 90)
  'bad_input' : 30,
  'depth_ties' : 30,
  'unorm8' : 30,
  'snap' : 60,
  'normalize' : 30,
  'tolerance' : 60,
  'raster_ops' : 30,
  'fragments' : 30,
}
foreach name, timeout : api_tests
  exe = executable('test_' + name, 'test_' + name + '.c',
                   include_directories : fpt_inc,
                   dependencies : fastphong_dep)
  test(name, exe, suite : 'api', env : test_env, timeout : timeout)
endforeach

# The mesh part needs the OBJ reader of apps/common (VTK) and the shared
# meshes; it is a separate test so that it can be skipped on its own.
test_watertight = executable('test_watertight', 'test_watertight.c',
  include_directories : fpt_inc,
  dependencies : [fastphong_dep, fp_scene_lib_dep])
test('watertight', test_watertight, args : ['2d'], suite : 'api', env : test_env,
     timeout : 240, priority : 15)
test('watertight_meshes', test_watertight, args : ['meshes'], suite : 'api',
     env : test_env, timeout : 60)
