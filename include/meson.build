install_headers('fastphong.h')
fp_inc = include_directories('.')
