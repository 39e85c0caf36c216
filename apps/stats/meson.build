# fastphong-stats: per-triangle statistics against real Mesa, written onto
# the mesh.  Needs VTK (the .vtp and the lookup tables), OpenImageIO and
# fastphong-ref's GL library (ref/: fp_gl_dep).
#
# Exported for tests/: have_fastphong_stats, fastphong_stats.
have_fastphong_stats = false
if have_vtk and have_oiio and have_fastphong_ref
  vtk_stats_dep = dependency('VTK', method : 'cmake',
                             modules : ['VTK::IOXML', 'VTK::CommonCore',
                                        'VTK::CommonDataModel'],
                             include_type : 'system')
  fastphong_stats = executable('fastphong-stats',
                               'fastphong-stats.cpp', 'stats_images.cpp',
                               dependencies : [fp_gl_dep, fp_scene_lib_dep, fp_cli_dep,
                                               vtk_stats_dep],
                               install : true)
  have_fastphong_stats = true
endif
