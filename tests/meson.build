# Tests: `meson test`.  Suites: api (public API, black box), unit (single
# stages, white box), fuzz (the fuzzer's corpus replayed).  Shared meshes
# are found through FASTPHONG_SHARED_DATA.
fpt_inc = include_directories('common')
shared_data = meson.project_source_root() / '..' / 'shared' / 'data'
test_env = environment()
test_env.set('FASTPHONG_SHARED_DATA', shared_data)

subdir('api')
subdir('unit')
subdir('fuzz')
subdir('regression')
subdir('stats')
subdir('cli')
subdir('gl')
