# Differential GL tests: `meson test --suite gl`.
#
# Each program here is an ordinary OSMesa program, compiled once against
# the system's GL headers and linked with -lOSMesa (and -lGLU).
# difftest.py runs it on Mesa and through fastphong's libOSMesa.so.8
# (LD_LIBRARY_PATH) and compares what it prints exactly and the images it
# dumps (gltest.h) in one run of glcompare (OpenImageIO's
# ImageBufAlgo::compare; idiff's thresholds).  The programs link no image
# library, so that each run costs little more than its rendering.  A
# failing comparison leaves both images and the difference (PNG) in
# BUILD/meson-logs/gl/NAME/.
# Without Mesa or images: the layer linked straight to our libOSMesa, so
# that the sanitizer build runs it too (.ci/run's ASan+UBSan stage runs
# the suite 'sanitize': this test, not the comparisons with Mesa).
if have_gl and cc.has_header('GL/osmesa.h')
  gl_sanitize = executable('gl_sanitize', 'gl_sanitize.c', link_with : libosmesa)
  test('gl_sanitize', gl_sanitize, suite : ['gl', 'sanitize'], timeout : 30)
  # The immediate-mode resolver thread against the calling thread alone:
  # byte-identical buffers (also in the ThreadSanitizer stage, suite 'thread').
  gl_threads = executable('gl_threads', 'gl_threads.c', link_with : libosmesa,
    dependencies : m_dep)
  test('gl_threads', gl_threads, suite : ['gl', 'sanitize', 'thread'], timeout : 120)
endif

osmesa_sys = dependency('osmesa', required : false)
glu_sys = dependency('glu', required : false)
if not (have_gl and osmesa_sys.found() and glu_sys.found() and have_oiio)
  message('gl suite disabled: needs the GL layer, Mesa OSMesa and GLU, and OpenImageIO')
  subdir_done()
endif

gl_log_dir = meson.project_build_root() / 'meson-logs' / 'gl'
difftest = files('difftest.py')
gl_python = import('python').find_installation('python3')
glcompare = executable('glcompare', 'glcompare.cpp', dependencies : fp_images_dep)

# name : [extra difftest arguments]; thresholds are justified in README.md
# of this directory... see the comments at each entry.
gl_tests = {
  # Primitives and colours: the fill rule and colour rounding are Mesa's
  # (measured, tests/regression), so flat/depth/cull images are bit-exact;
  # smooth colours may differ by 1/255 where interpolation crosses a
  # rounding boundary (tests/regression: <= 0.8% of pixels).
  'gl_primitives' : ['--fail', '1.5', '--failpercent', '0'],
  # Lighting per vertex in float, in a different order of operations from
  # llvmpipe's: colours within 1/255 on most pixels (see tests/regression
  # for Gouraud: <= 0.8% differ by 1/255)
  'gl_lighting' : ['--fail', '1.5', '--failpercent', '0'],
  # Arrays and lists reach the same immediate-mode path: as primitives.
  'gl_arrays_lists' : ['--fail', '1.5', '--failpercent', '0'],
  # OSMesa formats: the same smooth-shaded picture in every byte layout;
  # measured: at most 2/255 on one pixel (Gouraud rounding).  RGB_565:
  # fastphong rounds its 8-bit colours to 5/6/5 bits, llvmpipe its float
  # colours: one 5-bit step (9/255 in the image, 5 bits widened to 8 by bit
  # replication) on ~18% of pixels.  GL_UNSIGNED_SHORT and GL_FLOAT RGBA
  # images (saved rounded to 8 bits): fastphong widens its 8-bit colours,
  # llvmpipe renders 16-bit/float ones: 1/255 on ~60% of pixels (the clear
  # colour's 0.3 * 255 = 76.5 is 76 in 8 bits), never more.
  'gl_osmesa' : ['--fail', '2.5', '--failpercent', '0',
                 '--image', 'rgb565_yup=9.5:0', '--image', 'rgb565_ydown_rowlen=9.5:0'],
  # Points and lines: points and depth-tested lines are bit-exact; of the
  # star of 24 lines, strips and loops, 4 pixels (0.024%) differ where a
  # line ends at or grazes a pixel's diamond (llvmpipe approximates GL's
  # diamond-exit rule; lib/lines.c applies it), and smooth colours by 1/255
  # on 6 more.  Fail: > 1/255 on more than 0.05% (8 pixels).
  # Wide lines (widths 2-7, rounded, smooth and flat, a strip, a polygon
  # as lines): bit-exact with llvmpipe's parallelograms; any pixel fails.
  'gl_points_lines' : ['--fail', '1.5', '--failpercent', '0.05', '--image', 'lineswide=1.5:0'],
  # Scissor: boxes are exact; lines within the star's measured 0.05%.
  'gl_scissor' : ['--fail', '1.5', '--failpercent', '0.05'],
  # Alpha test and colour mask: bit-exact.  Blending: 10.8% of pixels
  # differ by 1/255 and 0.2% by 2/255 (llvmpipe blends in 8-bit fixed
  # point, fastphong in float from the 8-bit colours; both round).
  # Fail: any pixel off by more than 2/255.
  'gl_fragment' : ['--fail', '2.5', '--failpercent', '0'],
  # one colour buffer under every name: the same triangles and clears as
  # Mesa's, so any pixel off fails
  'gl_buffers' : ['--fail', '0.5', '--failpercent', '0'],
  # bit operations on the 8-bit channels: exact; the background's and
  # the lines' own pixels are Mesa's (gl_fragment, gl_points_lines)
  'gl_logicop' : ['--fail', '0.5', '--failpercent', '0'],
  # colour-index state in RGBA: every glGet value must equal Mesa's; the
  # pictures (a smooth triangle, a point, flat quads from arrays with the
  # index array on) draw as without it: Gouraud rounding as gl_primitives
  # (measured: 3 pixels, 0.07%, by 1/255)
  'gl_index' : ['--fail', '1.5', '--failpercent', '0'],
  # polygon stipple: the masks, packed and unpacked, and the stencil
  # histogram must equal Mesa's; the pictures are flat polygons, lines,
  # points, a bitmap and pixels (bit-exact) and one smooth triangle
  # (Gouraud rounding: 1/255 as gl_primitives)
  'gl_stipple' : ['--fail', '1.5', '--failpercent', '0'],
  # line stipple: the queries must equal Mesa's.  Lines from pixel centre
  # to pixel centre ('centred': GL_LINES, strips, loops, both majors and
  # directions, wide, every factor, pairs): measured bit-exact, any pixel
  # fails.  Unstippled ('off', 'general_off'): the line ends of
  # gl_points_lines (measured 6 pixels, 0.04%, and 0).  End points anywhere
  # ('general'): llvmpipe cuts the pattern by the line's length (its draw
  # module's stipple stage), GL counts fragments; the dashes' ends move by
  # a pixel where they part: measured 41 pixels (0.25%).  Fail: > 0.4%.
  # accumulation buffer: every printed value (probes of the results,
  # bits, clear values) must equal Mesa's; the pictures are flat colours
  # accumulated with Mesa's arithmetic: any pixel off fails
  'gl_accum' : ['--fail', '0.5', '--failpercent', '0'],
  # depth bits for every request, with and without stencil: printed
  # values only (bits, the depth test, polygon offset's unit), equal to
  # Mesa's
  'gl_depthbits' : ['--fail', '0.5', '--failpercent', '0'],
  'gl_linestipple' : ['--fail', '1.5', '--failpercent', '0.05', '--image', 'centred=0.5:0',
                      '--image', 'general=1.5:0.4'],
  # Stencil: the masks and counts are exact (the printed histograms must
  # equal Mesa's); flat colours bit-exact, smooth ones within 1/255
  # (Gouraud rounding, as gl_primitives).
  'gl_stencil' : ['--fail', '1.5', '--failpercent', '0'],
  # Polygon offset: decals and a plane pushed back, see the measured figure.
  'gl_offset' : ['--fail', '1.5', '--failpercent', '0'],
  # Fog (linear, EXP, EXP2 on lit spheres, a perspective ground quad,
  # flat triangles, lines, points): measured within 1/255 everywhere; 18-25%
  # of pixels differ by 1/255, as many as with the fog factor forced to 1
  # (23%: Gouraud rounding on the large perspective quad and the spheres)
  # plus fog of the rounded 8-bit colour.  Fog then blending: 15 pixels
  # (0.09%) by 2/255 (both roundings).
  'gl_fog' : ['--fail', '1.5', '--failpercent', '0', '--image', 'blend=2.5:0'],
  # User clip planes: see the measured figures.
  'gl_clip' : ['--fail', '1.5', '--failpercent', '0'],
  # Polygon modes LINE and POINT: flat edges and points bit-exact; smooth
  # edges: 12 pixels (0.07%) by 1/255, 1 pixel by 2/255 (line ends, see
  # gl_points_lines).  The lit sphere as lines with depth test: 26 pixels
  # (0.16%) on silhouette edges, which a front and a back triangle both
  # draw in their own colours at equal depth; which wins the tie follows
  # each library's line depth rounding.  Fail: > 1.5/255 on > 0.05%, on
  # > 0.3% for the sphere.
  'gl_polymode' : ['--fail', '1.5', '--failpercent', '0.05', '--image', 'sphere=1.5:0.3'],
  # Edge flags in polygon modes LINE and POINT: as gl_polymode (measured:
  # at most 2 pixels by 2/255, line ends).  The points of clipped polygons
  # are bit-exact: there any pixel over 1.5/255 fails.
  'gl_edgeflag' : ['--fail', '1.5', '--failpercent', '0.05', '--image', 'clip_point=1.5:0'],
  # Attribute stacks: the glGet* values must equal Mesa's; the pictures
  # are lit flat triangles with depth (Gouraud rounding as gl_lighting).
  'gl_attrib' : ['--fail', '1.5', '--failpercent', '0'],
  # Immediate-mode batching (lib/gl/glbatch.c): smooth colours and
  # lighting as gl_primitives and gl_lighting.
  'gl_batch' : ['--fail', '1.5', '--failpercent', '0'],
  # Evaluators and GLU NURBS: see the measured figures.
  'gl_eval' : ['--fail', '1.5', '--failpercent', '0'],
  # Error codes must equal Mesa's; the image is one flat triangle.
  'gl_badinput' : ['--fail', '0.5', '--failpercent', '0'],
  # Raster positions, bitmaps, pixel rectangles (gl_pixels.c): the glGet
  # values must equal Mesa's; every image is bit-exact (bitmaps, every
  # format and zoom, depth images seen through depth-tested quads; also
  # the two blended pictures, measured: 0 pixels differ), so any pixel
  # off by 1/255 fails.
  'gl_pixels' : ['--fail', '0.5', '--failpercent', '0'],
  # glReadPixels under the pack state: every value read must equal Mesa's
  # (hashes of the whole output buffer); the picture is flat rectangles,
  # bit-exact.
  'gl_readpix' : ['--fail', '0.5', '--failpercent', '0'],
  # Selection and feedback: no image; hit records and feedback values
  # (to 1/1000) must equal Mesa's.
  'gl_select' : ['--fail', '0.5', '--failpercent', '0'],
}

foreach name, extra : gl_tests
  exe = executable(name, name + '.c', dependencies : [osmesa_sys, glu_sys, m_dep])
  test(name, gl_python, args : [difftest, '--prog', exe, '--lib', libosmesa_dir,
                             '--compare', glcompare, '--log-dir', gl_log_dir] + extra,
       depends : [libosmesa, glcompare], suite : 'gl', timeout : 300)
endforeach

# A scene drawn as GL programs draw lit meshes (glBegin/glNormal3fv/
# glVertex3fv): on Mesa against fastphong in Gouraud (thresholds of
# tests/regression: > 1/255 on at most 0.01% of pixels, the measured
# depth ties), and with FASTPHONG_SHADING=phong, fastphong only, against
# Mesa's GLSL per-fragment reference (data/ref, tests/regression's phong
# thresholds: > 2/255 on at most 0.01%) and fastphong-render --shading
# phong of the same scene (the same core; bit-identical).
gl_scene = executable('gl_scene', 'gl_scene.c',
  dependencies : [osmesa_sys, fp_scene_lib_dep])
# (data/scenes/spots.scene passes as well, within the same thresholds; it
# is left out to keep the suite within its time budget, tests/README.md.)
gl_scene_sources = {
  'default' : 'builtin:default',
}
foreach name, src : gl_scene_sources
  test('gl_scene_' + name, gl_python,
       args : [difftest, '--prog', gl_scene, '--lib', libosmesa_dir,
               '--compare', glcompare, '--log-dir', gl_log_dir, '--name', 'gl_scene_' + name,
               '--arg', src, '--arg', '128x128', '--fail', '1.5', '--failpercent', '0.01'],
       depends : [libosmesa, glcompare], suite : 'gl', timeout : 300)
  render_src = src.startswith('builtin:') ? ['--scene', name] : ['--scene-file', src]
  render_args = []
  foreach a : render_src + ['--shading', 'phong', '--size', '256x256']
    render_args += '--render-arg=' + a
  endforeach
  test('gl_phong_' + name, gl_python,
       args : [difftest, '--prog', gl_scene, '--lib', libosmesa_dir,
               '--compare', glcompare, '--log-dir', gl_log_dir, '--name', 'gl_phong_' + name,
               '--arg', src, '--arg', '256x256', '--no-mesa',
               '--ours-env', 'FASTPHONG_SHADING=phong',
               '--ref', name + '=' + (meson.project_source_root() / 'data' / 'ref' / name + '-phong.png'),
               '--fail', '2.5', '--failpercent', '0.01',
               '--render', fastphong_render.full_path(), '--render-threshold', '0.5:0']
              + render_args,
       depends : [libosmesa, glcompare, fastphong_render], suite : 'gl', timeout : 300)
endforeach

# fastphong only: checks of its own (see the program's header); the
# unimplemented entry point names itself once on stderr, not at all under
# FASTPHONG_QUIET=1.
gl_only = executable('gl_fastphong_only', 'gl_fastphong_only.c',
  dependencies : [osmesa_sys])
foreach quiet : ['0', '1']
  test('gl_fastphong_only' + (quiet == '1' ? '_quiet' : ''), gl_python,
       args : [difftest, '--prog', gl_only, '--lib', libosmesa_dir,
               '--compare', glcompare, '--log-dir', gl_log_dir,
               '--name', 'gl_fastphong_only' + quiet, '--no-mesa',
               '--stderr-once', 'glBindTexture is not implemented',
               '--ours-env', 'FASTPHONG_QUIET=' + quiet],
       depends : [libosmesa, glcompare], suite : 'gl', timeout : 60)
endforeach

# Symbol coverage: exactly the gl.xml list (all of GL/gl.h) and OSMesa.
gl_sys_inc = osmesa_sys.get_variable(pkgconfig : 'includedir', default_value : '/usr/include')
test('gl_symbols', gl_python,
     args : [files('symbols.py'), libosmesa, gl_functions_txt,
             gl_sys_inc / 'GL' / 'gl.h', gl_sys_inc / 'GL' / 'osmesa.h'],
     suite : 'gl', timeout : 30)

# The build tree's wrapper (README: "Use as libOSMesa") runs a program on
# our library: the program checks it renders through fastphong.
test('gl_fastphong_run', fastphong_run_build,
     args : [gl_only, meson.current_build_dir()],
     env : ['FASTPHONG_QUIET=1'], depends : [libosmesa], suite : 'gl', timeout : 60)
