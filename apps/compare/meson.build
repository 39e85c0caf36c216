# fastphong-compare: difference and coverage statistics between two renders
# (OpenImageIO).  Used by tests/regression/measure.py.
have_fastphong_compare = false
if have_oiio
  fastphong_compare = executable('fastphong-compare', 'fastphong-compare.cpp',
                                 dependencies : [fp_cli_dep, fastphong_dep],
                                 install : false)
  have_fastphong_compare = true
endif
