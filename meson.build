project('fastphong', ['c', 'cpp'],
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 0.63',
  default_options : ['c_std=c99', 'cpp_std=c++17', 'warning_level=2',
                     'buildtype=debugoptimized', 'b_ndebug=if-release'])

cc = meson.get_compiler('c')
m_dep = cc.find_library('m', required : false)

add_project_arguments(cc.get_supported_arguments(['-fno-strict-aliasing']),
                      language : 'c')

subdir('include')
subdir('lib')
subdir('apps')
subdir('tests')
subdir('bench')
# the CLI cases of the bench programs: after bench/, whose programs they run
# (suites cli and bench; `bash quickstart.sh test` runs all but bench)
subdir('tests/cli/bench')
