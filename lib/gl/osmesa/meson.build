# The library in a directory of its own, so that LD_LIBRARY_PATH can put it
# first without bringing anything else.
libosmesa = shared_library('OSMesa',
  gl_impl, gl_gen[0], gl_gen[1],
  include_directories : [fp_inc, include_directories('..')],
  link_whole : fp_core,
  dependencies : [m_dep, threads_dep],
  gnu_symbol_visibility : 'hidden',
  soversion : '8',
  version : '8.0.0',
  link_args : ['-Wl,--version-script=' + gl_map],
  link_depends : gl_map,
  install : true,
  install_dir : gl_installdir)
libosmesa_dir = meson.current_build_dir()
