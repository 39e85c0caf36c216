# Regression suite: `meson test --suite regression`.
#
# Every test renders a scene with fastphong-render and compares it with a
# reference that real Mesa made (data/ref/, `ninja update-refs`; never our
# own output) with OpenImageIO's ImageBufAlgo::compare, the comparison of
# idiff (regress_compare, many pairs per process).  Cases: cases.txt, one scene per
# line with the modes that have references; each scene is tested in those
# modes and, where it has a phong reference, in fastphong mode against it:
#   flat      vs Mesa fixed-function GL_FLAT
#   gouraud   vs Mesa fixed-function GL_SMOOTH
#   phong     vs Mesa GLSL per-fragment Phong (same GL 1.5 equation)
#   fastphong vs Mesa GLSL per-fragment Phong
# `live` scenes use the shared meshes (../shared/data): their references
# are rendered with OSMesa during the test, and they skip (77) without the
# meshes.  On a failure, the image and |difference| x16 are left in
# BUILD/meson-logs/regression/.
#
# All figures below were MEASURED with tests/regression/measure.py at
# 256x256 against OSMesa llvmpipe (Mesa 22.3.6, LLVM 15), over all pixels;
# see tests/regression/README.md for the full table.

fs = import('fs')
python = import('python').find_installation('python3')

if not have_oiio
  message('regression suite disabled: needs OpenImageIO (fastphong-render, regress_compare)')
  subdir_done()
endif

# MALLOC_PERTURB_=0: meson sets a random MALLOC_PERTURB_ by default, which
# makes glibc fill every allocation and every freed block; the tool
# processes these tests start are mostly OpenImageIO, VTK and Mesa (LLVM)
# start-up and allocation, and the filling more than doubled their CPU time
# (tests/README.md).  The library's own tests (unit, api, fuzz) keep it.
regress_env = environment()
regress_env.set('MALLOC_PERTURB_', '0')
regress_env.set('PYTHONDONTWRITEBYTECODE', '1')
regress_env.set('FASTPHONG_REGRESS_VTK', have_vtk ? '1' : '0')
regress_log_dir = meson.project_build_root() / 'meson-logs' / 'regression'
ref_tool_args = []
ref_deps = []
ref_path = ''
if have_fastphong_ref
  ref_tool_args = ['--ref-tool', fastphong_ref]
  ref_deps = [fastphong_ref]
  ref_path = fastphong_ref.full_path()
endif

# Thresholds [fail, failpercent, warn, warnpercent] (strings: meson has no
# floats): fail/warn in 1/255
# units (a pixel fails when a channel differs by more), percentages of all
# pixels allowed above them.  idiff warnings do not fail a test.
thresholds = {
  # flat: bit-identical on every scene except one pixel (0.0015%) of
  # `mixed`, where culling is off and a torus front face and back face meet
  # at the silhouette with depths equal to within interpolation precision:
  # the two renderers keep different faces (differs by 40/255).  So any
  # pixel off by more than 1/255 counts, and 0.01% (6 pixels) may be,
  # for such depth ties; any difference at all on more than 0.005% warns.
  'flat' : ['1.5', '0.01', '0.5', '0.005'],
  # gouraud: at most 0.48% of pixels (bunny 0.81%) differ, all by exactly
  # 1/255, balanced in sign (float interpolation in llvmpipe against
  # fastphong's 32-fraction-bit planes, crossing an 8-bit rounding
  # boundary); beyond 1/255 only the depth-tie pixel of `mixed` (0.0015%).
  # Fail: > 1/255 on more than 0.01%; warn: any difference on more than
  # 1.5% (twice the worst measured).
  'gouraud' : ['1.5', '0.01', '0.5', '1.5'],
  # phong: differs on at most 0.44% (bunny 0.92%), by 1/255, balanced in
  # sign; beyond 1/255 only the `mixed` depth tie (29/255) and one teapot
  # pixel at 2/255 (0.0015% each).  Fail: > 2/255 on more than 0.01%;
  # warn: any difference on more than 1.5% (1.6x the worst measured).
  'phong' : ['2.5', '0.01', '0.5', '1.5'],
}
# fastphong: fast Phong's error against exact Phong depends on the scene by
# orders of magnitude (tessellation; per-triangle L, H, attenuation and spot
# factor for positional and spot lights), so its thresholds are per scene:
# fail at 16/255 with the measured share of pixels above 16/255 times about
# 1.5 (at least 0.01%), warn at 4/255 likewise.  Measured % > 16/255 and %
# > 4/255:  default 0 / 0.049, sphere 0.28 / 5.8, torus 0.22 / 3.7,
# spots 4.19 / 17.0, attenuation 9.91 / 33.9, mixed 1.32 / 12.1,
# teapot 0.003 / 0.026, bunny 0.008 / 0.050.
fastphong_thresholds = {
  'default'     : ['16', '0.01', '4', '0.08'],
  'sphere'      : ['16', '0.45', '4', '8.7'],
  'torus'       : ['16', '0.35', '4', '5.6'],
  'spots'       : ['16', '6.3', '4', '25.5'],
  'attenuation' : ['16', '15.0', '4', '51.0'],
  'mixed'       : ['16', '2.0', '4', '18.2'],
  'teapot'      : ['16', '0.01', '4', '0.04'],
  'bunny'       : ['16', '0.015', '4', '0.08'],
}

regress_compare = executable('regress_compare', 'regress_compare.cpp',
                             dependencies : fp_images_dep)

# cases.txt: `id source modes... [live]`, `size WxH`, comments with '#'.
# One test per scene (run_scene.py): its modes rendered in one
# fastphong-render process and compared in one regress_compare process, a
# pass/fail line per case (ID-MODE) in the test's log.
foreach line : fs.read('cases.txt').split('\n')
  words = line.strip().split()
  if words.length() < 3 or words[0].startswith('#') or words[0] == 'size'
    continue
  endif
  id = words[0]
  modes = []
  foreach w : words
    if w in ['flat', 'gouraud', 'phong']
      modes += w
    endif
  endforeach
  if 'phong' in modes
    modes += 'fastphong'
  endif
  threshold_args = []
  foreach mode : modes
    t = mode == 'fastphong' ? fastphong_thresholds[id] : thresholds[mode]
    threshold_args += ['--thresholds', '@0@=@1@'.format(mode, ','.join(t))]
  endforeach
  test(id, python,
       args : [files('run_scene.py'), '--render', fastphong_render,
               '--compare', regress_compare, '--case', id,
               '--log-dir', regress_log_dir] + threshold_args + ref_tool_args,
       depends : ref_deps + [fastphong_render, regress_compare],
       env : regress_env,
       suite : 'regression',
       timeout : 150)
endforeach

# The stored references are still what the installed Mesa renders (within
# 1/255 on 99.9% of pixels, Mesa-against-Mesa noise): notices Mesa or driver
# changes that would make the refs stale.
test('refs-current', python,
     args : [files('update_refs.py'), '--check', '--compare', regress_compare,
             '--log-dir', regress_log_dir / 'refs-current',
             '--ref', ref_path],
     depends : ref_deps + [regress_compare],
     env : regress_env,
     suite : 'regression',
     # timeout: 9x the 84 s measured on the shared development machine
     # (tests/README.md); the longest test of the suite starts first
     timeout : 780,
     priority : 25)

# Mesa's coverage rule against fastphong's on tie-heavy tiny triangles
# (apps/ref/fastphong-coverage-probe.cpp): llvmpipe (OSMesa and EGL) owns
# centres on left edges and on horizontal edges with the interior above
# (y up), the top-left rule of its y-down raster; lib/setup.c uses the same
# rule, so every probe triangle must cover the same pixels.
if have_fastphong_ref
  test('coverage-rule', fastphong_coverage_probe,
       args : ['--count', '2000', '--check'],
       suite : 'regression',
       timeout : 120)
endif

# ninja update-refs: regenerate data/ref/ with OSMesa (see update_refs.py).
if have_fastphong_ref
  run_target('update-refs',
             command : [python, files('update_refs.py'), '--ref', fastphong_ref,
                        '--out', meson.project_source_root() / 'data' / 'ref'],
             depends : fastphong_ref)
endif
