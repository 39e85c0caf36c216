# Tools around libfastphong: render/ (fastphong-render), ref/ (fastphong-ref
# and the probes, on real Mesa), compare/ (fastphong-compare).
#
# Exported for tests/ and bench/:
#   fp_opt_dep        the option parser and exit statuses (opts.h)
#   fp_scene_lib_dep  the scene descriptions of apps/common (scene.h,
#                     scenefile.h, and mesh_vtk.h when have_vtk; the
#                     dependency then defines FASTPHONG_HAVE_VTK)
#   vtk_dep, have_vtk, oiio_dep, have_oiio, fp_images_dep (when have_oiio:
#                     common/images.h, OpenImageIO's work behind a header
#                     that does not include it)
#   fastphong_render (when have_oiio), have_fastphong_ref, fastphong_ref,
#   have_osmesa, have_egl, have_fastphong_compare (see ref/, compare/)

vtk_dep = dependency('VTK', method : 'cmake',
                     modules : ['VTK::IOGeometry', 'VTK::IOPLY', 'VTK::IOXML',
                                'VTK::IOLegacy', 'VTK::FiltersCore',
                                'VTK::CommonCore', 'VTK::CommonDataModel',
                                'VTK::CommonExecutionModel'],
                     required : get_option('vtk'),
                     include_type : 'system')
have_vtk = vtk_dep.found()

oiio_dep = dependency('OpenImageIO', required : get_option('oiio'),
                      include_type : 'system')
have_oiio = oiio_dep.found()

# The command-line convention of every tool (apps/common/opts.h): C99 and
# libc only, so the viewer and the bench programs use it too.
fp_opt_lib = static_library('fpopt', 'common/opts.c',
                            c_args : ['-DFASTPHONG_VERSION="@0@"'.format(meson.project_version())],
                            dependencies : m_dep)
fp_opt_dep = declare_dependency(link_with : fp_opt_lib,
                                include_directories : include_directories('common'))

fp_scene_src = files('common/scene.c', 'common/scenefile.c')
fp_scene_deps = [fastphong_dep, m_dep, fp_opt_dep]
fp_scene_args = []
if have_vtk
  fp_scene_src += files('common/mesh_vtk.cpp', 'common/objcheck.c')
  fp_scene_deps += vtk_dep
  fp_scene_args += '-DFASTPHONG_HAVE_VTK=1'
endif

fp_scene_lib = static_library('fpscene', fp_scene_src,
                              c_args : fp_scene_args,
                              dependencies : fp_scene_deps)
fp_scene_lib_dep = declare_dependency(
  link_with : fp_scene_lib,
  include_directories : include_directories('common'),
  compile_args : fp_scene_args,
  dependencies : fp_scene_deps)

# The image work of the tools, tests and bench charts (common/images.h):
# OpenImageIO called from one source file, whose header does not include
# OpenImageIO's, so that those headers (about 4 s of CPU per file that
# includes them) are compiled once per build.  Position-independent, as
# the image module below links it too.
#   fp_images_dep     the functions of images.h, linked with OpenImageIO
if have_oiio
  fp_images_lib = static_library('fpimages', 'common/images.cpp',
                                 dependencies : [oiio_dep],
                                 gnu_symbol_visibility : 'hidden',
                                 pic : true)
  fp_images_dep = declare_dependency(link_with : fp_images_lib,
    include_directories : include_directories('common'),
    dependencies : [oiio_dep.partial_dependency(links : true, link_args : true)])
endif

# Helpers of the command-line tools (option parsing, JSON, image output).
# The image output calls OpenImageIO through the module fastphong-image.so
# (common/image_module.h), dlopen()ed on first use, so that the programs
# that only sometimes write an image do not pay OpenImageIO's start-up
# (about 0.5 s of CPU per process) on every run:
#   fp_cli_dep        the helpers, and images.h for programs that use
#                     OpenImageIO directly too (viewer, stats, compare)
#   fp_cli_lazy_dep   the helpers without OpenImageIO (render, ref)
# The module is built beside the tools and installed in libdir/fastphong.
if have_oiio
  fp_image_module = shared_module('fastphong-image', 'common/image_module.cpp',
                                  name_prefix : '',
                                  dependencies : [fp_images_dep],
                                  install : true,
                                  install_dir : get_option('libdir') / 'fastphong')
  dl_dep = dependency('dl', required : false)
  fp_cli_lib = static_library('fpcli', 'common/cli.cpp',
    cpp_args : [
      '-DFP_IMAGE_MODULE_BUILD="@0@"'.format(fp_image_module.full_path()),
      '-DFP_IMAGE_MODULE_INSTALL="@0@"'.format(get_option('prefix') / get_option('libdir')
                                               / 'fastphong' / 'fastphong-image.so'),
      '-DFP_INSTALL_BINDIR="@0@"'.format(get_option('prefix') / get_option('bindir'))],
    dependencies : [fastphong_dep, fp_opt_dep, dl_dep])
  # Every program using the helpers needs the module at run time, though it
  # does not link it: a generated (empty) header that depends on the module
  # is in the dependency's sources, so building any of the programs builds
  # the module first (`meson test` builds only what its tests depend on).
  fp_image_module_stamp = custom_target('fp-image-module-stamp',
    output : 'fp_image_module_built.h',
    command : [import('python').find_installation(), '-c',
               'import sys; open(sys.argv[1], "w").write("/* fastphong-image.so is built */\\n")',
               '@OUTPUT@'],
    depends : fp_image_module)
  fp_cli_lazy_dep = declare_dependency(link_with : fp_cli_lib,
                                       sources : fp_image_module_stamp,
                                       include_directories : include_directories('common'),
                                       dependencies : [fp_opt_dep, dl_dep])
  fp_cli_dep = declare_dependency(dependencies : [fp_cli_lazy_dep, fp_images_dep])
endif

subdir('render')
subdir('ref')
subdir('compare')
subdir('viewer')
subdir('stats')
