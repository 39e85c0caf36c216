# libfastphong: C99, needs only libc and libm.  One source file per stage
# of the pipeline; see README.md for the map, lib/README.md for who calls whom.
fp_sources = files(
  'context.c',     # context, buffers, state setters
  'error.c',       # the error record (a leaf: called by all, calls none)
  'matrix.c',      # MODELVIEW / PROJECTION stacks
  'lights.c',      # light, light model and material setters
  'immediate.c',   # begin/end, vertex attributes, bulk draw
  'validate.c',    # dirty bits -> derived state, span-table choice
  'lighting.c',    # the GL 1.x lighting equation
  'geometry.c',    # transform, assembly, clipping, viewport
  'feedback.c',    # fp_feedback: the geometry's output instead of pixels
  'raster.c',      # the driver: set-up -> bin -> traversal -> span; threads
  'setup.c',       # triangle setup: edge functions, register block
  'traverse.c',    # the paper's traversal, Pineda's, bounding box
  'quadratic.c',   # fast-Phong quadratics: Taylor, 6-point fit, folding, error
  'funit.c',       # function processing unit: shading set-up, span functions
  'pipeline.c',    # cycle model of the 3-stage pipeline (Section V)
  'resize.c',      # fp_resize: new buffers for a context
  'lines.c',       # points and lines: clipping, rasterization, accessor
  'scissor.c',     # scissor test: box clamp and scissored clear
  'fragment.c',    # per-fragment operations: alpha test, blending, colour mask
  'offset.c',      # polygon offset of filled triangles' depth
  'simd.c',        # SIMD level of the span functions: CPU detection, FASTPHONG_SIMD
  'span_sse2.c',   # span functions with SSE2 (x86-64 only; empty elsewhere)
  'clipplane.c',   # user clip planes (the clipper is in geometry.c)
  'polymode.c',    # polygon modes LINE and POINT
)

fp_c_args = ['-DFP_BUILDING_LIBRARY']
threads_dep = dependency('threads')

# The AVX2 span functions: their own flags (AVX2, no FMA contraction, so
# every lane rounds as the scalar code); chosen at run time (simd.c).
fp_avx2_args = []
if host_machine.cpu_family() == 'x86_64' and cc.has_multi_arguments('-mavx2', '-ffp-contract=off')
  fp_avx2_args = ['-mavx2', '-ffp-contract=off']
endif
fp_avx2 = static_library('fastphong_avx2', 'span_avx2.c',
  include_directories : fp_inc,
  c_args : fp_c_args + fp_avx2_args,
  gnu_symbol_visibility : 'hidden',
  pic : true)

# Everything, with internal symbols reachable: tests of single stages link it.
fp_core = static_library('fastphong_core', fp_sources,
  include_directories : fp_inc,
  c_args : fp_c_args,
  objects : fp_avx2.extract_all_objects(recursive : false),
  dependencies : [m_dep, threads_dep],
  gnu_symbol_visibility : 'hidden',
  pic : true)

libfastphong = library('fastphong',
  link_whole : fp_core,
  dependencies : [m_dep, threads_dep],
  gnu_symbol_visibility : 'hidden',
  version : meson.project_version(),
  install : true)

fastphong_dep = declare_dependency(link_with : libfastphong,
  include_directories : fp_inc, dependencies : [m_dep, threads_dep])
# For white-box tests: the static core plus the private stage headers.
fastphong_core_dep = declare_dependency(link_with : fp_core,
  include_directories : [fp_inc, include_directories('.')], dependencies : [m_dep, threads_dep])

pkg = import('pkgconfig')
pkg.generate(libfastphong,
  name : 'fastphong',
  description : 'Software rasterizer with the fast-Phong architecture of Choi, Wee and Hwang',
  libraries_private : ['-lm', '-lpthread'])

# The libOSMesa.so.8 drop-in (GL 1.x layer): lib/gl/.
subdir('gl')
