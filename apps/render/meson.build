# fastphong-render: needs OpenImageIO for its image output.
if have_oiio
  fastphong_render = executable('fastphong-render', 'fastphong-render.cpp',
             dependencies : [fp_scene_lib_dep, fp_cli_lazy_dep],
             install : true)
endif
