# Tests: `meson test`.  Suites: api (public API, black box), unit (single
# stages, white box), fuzz (the fuzzer's corpus replayed).  Shared meshes
# are found through FASTPHONG_SHARED_DATA.
fpt_inc = include_directories('common')
# -Dshared_data=DIR puts them elsewhere; -Dshared_data=none leaves the
# variable empty, and every test skips its shared-mesh part (CI's ASan+UBSan
# build: those parts run in the normal build, and under ASan they would
# take most of the stage).
shared_data = get_option('shared_data')
if shared_data == ''
  shared_data = meson.project_source_root() / '..' / 'shared' / 'data'
elif shared_data == 'none'
  shared_data = ''
endif
test_env = environment()
test_env.set('FASTPHONG_SHARED_DATA', shared_data)

subdir('api')
subdir('unit')
subdir('fuzz')
subdir('regression')
subdir('stats')
subdir('cli')
subdir('gl')
