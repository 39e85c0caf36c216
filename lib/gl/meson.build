# libOSMesa.so.8 on fastphong: the GL 1.x + OSMesa layer (a meson feature,
# 'gl'; needs python3 and the Khronos registry, Debian's khronos-api).
#
# gen_gl.py reads gl.xml and the hand-written sources below and generates
# every entry point of Mesa's GL/gl.h: implemented commands call the
# fpgl_* functions here, the rest record GL_INVALID_OPERATION.  The library
# is built into build/lib/gl/osmesa/ and installed into
# $libdir/fastphong/, never over Mesa's.
fs = import('fs')
gl_xml = get_option('gl_xml')
gl_opt = get_option('gl')
have_gl = false
py3 = find_program('python3', required : gl_opt)
if py3.found() and fs.exists(gl_xml)
  have_gl = true
elif gl_opt.enabled()
  error('gl: ' + gl_xml + ' not found (Debian package khronos-api)')
else
  message('GL layer (libOSMesa) disabled: needs python3 and ' + gl_xml)
endif

if have_gl
  gl_impl = files('glerror.c', 'osmesa.c', 'glstate.c', 'glvertex.c', 'gllists.c',
                  'glget.c', 'glpixels.c', 'glfog.c',
                  'glattrib.c', 'glbatch.c', 'glselect.c', 'gleval.c', 'glraster.c', 'glindex.c', 'glstipple.c',
                  'glaccum.c')
  gl_gen = custom_target('gl_gen',
    input : ['gen_gl.py', gl_xml, gl_impl],
    output : ['gl_gen.h', 'gl_entry.c', 'gl_functions.txt', 'gl_unimplemented.txt'],
    command : [py3, '@INPUT0@', '@INPUT1@', '@OUTDIR@', gl_impl])
  gl_map = meson.current_source_dir() / 'libOSMesa.map'
  gl_installdir = get_option('libdir') / 'fastphong'
  subdir('osmesa')
  gl_functions_txt = gl_gen[2]
  gl_unimplemented_txt = gl_gen[3]

  fastphong_run_conf = configuration_data()
  fastphong_run_conf.set('LIBDIR', get_option('prefix') / gl_installdir)
  configure_file(input : 'fastphong-run.in', output : 'fastphong-run',
    configuration : fastphong_run_conf, install : true,
    install_dir : get_option('bindir'), install_mode : 'rwxr-xr-x')
  # for tests and the bench: a wrapper pointing at the build directory
  fastphong_run_build_conf = configuration_data()
  fastphong_run_build_conf.set('LIBDIR', libosmesa_dir)
  fastphong_run_build = configure_file(input : 'fastphong-run.in',
    output : 'fastphong-run-build', configuration : fastphong_run_build_conf)
endif
