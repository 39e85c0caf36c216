# fastphong-stats and the cycle model's overlap (suite 'stats').
exe = executable('test_overlap', 'test_overlap.c',
                 dependencies : fastphong_dep,
                 include_directories : fpt_inc)
test('overlap', exe, suite : 'stats', env : test_env, timeout : 60)
