# Fuzzing of the public API (suite 'fuzz').
#
# fuzz_api.c is a libFuzzer harness (LLVMFuzzerTestOneInput).  Here it is
# linked with a plain main() (fuzz_replay.c) and run over the seed corpus,
# so every build checks the corpus with the normal compiler.  The libFuzzer
# build with sanitizers is tests/fuzz/run-fuzz.sh (needs clang).
# make_seeds regenerates the seeds:  make_seeds tests/fuzz/corpus
if host_machine.system() != 'windows'
  fuzz_replay = executable('fuzz_replay', 'fuzz_api.c', 'fuzz_replay.c',
                           dependencies : fastphong_dep)
  make_seeds = executable('make_seeds', 'make_seeds.c',
                          dependencies : fastphong_dep)
  test('fuzz-corpus', fuzz_replay,
       args : [meson.current_source_dir() / 'corpus'],
       suite : 'fuzz', env : test_env, timeout : 60)
endif
