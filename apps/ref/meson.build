# fastphong-ref: the same scenes rendered by real Mesa, through OSMesa
# and/or EGL surfaceless.  GL itself is never linked: every entry point
# comes from OSMesaGetProcAddress / eglGetProcAddress, so libOSMesa and
# libEGL (libglvnd) can live in one program.
#
# Exported for tests/: have_fastphong_ref and fastphong_ref (when built),
# have_osmesa, have_egl; for stats/: fp_gl_dep, the static library of the
# GL contexts (glbackend) and the scene drawn on them (glscene, with the ID
# pass) that fastphong-ref renders with.
osmesa_dep = dependency('osmesa', required : get_option('osmesa'))
egl_dep = dependency('egl', required : get_option('egl'))
have_osmesa = osmesa_dep.found()
have_egl = egl_dep.found()
# GL/gl.h + GL/glext.h: from gl.pc when there is one (libgl-dev), else
# the system include path (mesa-common-dev, which libosmesa6-dev pulls in).
gl_headers_dep = dependency('gl', required : false)

have_fastphong_ref = false
if (have_osmesa or have_egl) and have_oiio
  ref_args = []
  ref_deps = [fp_scene_lib_dep, fp_cli_lazy_dep]
  if gl_headers_dep.found()
    ref_deps += gl_headers_dep.partial_dependency(compile_args : true,
                                                  includes : true)
  endif
  if have_osmesa
    ref_args += '-DFP_REF_HAVE_OSMESA=1'
    ref_deps += osmesa_dep
  endif
  if have_egl
    ref_args += '-DFP_REF_HAVE_EGL=1'
    ref_deps += egl_dep
  endif
  fp_gl_lib = static_library('fpgl', 'glbackend.cpp', 'glscene.cpp',
                             cpp_args : ref_args,
                             dependencies : ref_deps)
  fp_gl_dep = declare_dependency(link_with : fp_gl_lib,
                                 include_directories : include_directories('.'),
                                 dependencies : ref_deps)
  ref_deps = [fp_gl_dep]
  fastphong_ref = executable('fastphong-ref',
                             'fastphong-ref.cpp',
                             cpp_args : ref_args,
                             dependencies : ref_deps,
                             install : false)
  have_fastphong_ref = true
  # Mesa's coverage rule, measured against libfastphong's (a tool; the
  # regression suite's coverage test runs it).
  fastphong_coverage_probe = executable('fastphong-coverage-probe',
                             'fastphong-coverage-probe.cpp',
                             cpp_args : ref_args,
                             dependencies : ref_deps + [fastphong_dep],
                             install : false)
  # float -> unorm8 conversion and colour interpolation, against Mesa and
  # against exact arithmetic (a measuring tool, not a test).
  fastphong_color_probe = executable('fastphong-color-probe',
                             'fastphong-color-probe.cpp',
                             cpp_args : ref_args,
                             dependencies : ref_deps + [fastphong_dep],
                             install : false)
endif
