# fastphong-viewer: an interactive window (GLFW); GL is reached through
# glfwGetProcAddress, so it does not link libGL.  The HUD text and the
# screenshots go through OpenImageIO.
glfw_dep = dependency('glfw3', required : get_option('glfw'))
if glfw_dep.found() and have_oiio
  fastphong_viewer = executable('fastphong-viewer', 'fastphong-viewer.c', 'viewer_io.cpp',
                                dependencies : [fp_scene_lib_dep, fp_cli_dep, glfw_dep, m_dep],
                                install : true)
elif glfw_dep.found()
  message('fastphong-viewer disabled: needs OpenImageIO (HUD text, screenshots)')
endif

# The window shows exactly fastphong's image (read back after every
# frame), under a virtual X server; tests/cli drives its keys.
xvfb_run = find_program('xvfb-run', required : false)
if glfw_dep.found() and have_oiio and xvfb_run.found()
  test('viewer-window', xvfb_run,
       args : ['-a', '-s', '-screen 0 1024x768x24', fastphong_viewer,
               '--scene', 'sphere', '--size', '320x240', '--frames', '5', '--check'],
       suite : 'viewer', timeout : 60)
endif
