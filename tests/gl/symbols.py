#!/usr/bin/env python3
"""symbols.py - symbol coverage of fastphong's libOSMesa.so.8.

  symbols.py LIB GL_FUNCTIONS_TXT GL_H OSMESA_H

Passes when the library's SONAME is libOSMesa.so.8 and its exported
functions are exactly: the commands gen_gl.py listed from gl.xml (which
must include every function the system's GL/gl.h declares) and every
OSMesa* function the system's GL/osmesa.h declares.
"""
import re
import subprocess
import sys


def main():
    lib, listed, gl_h, osmesa_h = sys.argv[1:5]
    dyn = subprocess.run(['objdump', '-p', lib], stdout=subprocess.PIPE,
                         universal_newlines=True, check=True).stdout
    m = re.search(r'SONAME\s+(\S+)', dyn)
    ok = True
    if not m or m.group(1) != 'libOSMesa.so.8':
        print('FAIL: SONAME is %s' % (m.group(1) if m else 'missing'))
        ok = False
    nm = subprocess.run(['nm', '-D', '--defined-only', lib], stdout=subprocess.PIPE,
                        universal_newlines=True, check=True).stdout
    exported = set(l.split()[-1] for l in nm.splitlines() if l.split() and l.split()[-2] in 'TtWi')
    with open(listed) as f:
        gl = set(l.strip() for l in f if l.strip())
    with open(gl_h) as f:
        header_gl = set(re.findall(r'\b(gl[A-Z]\w*)\s*\(', f.read()))
    with open(osmesa_h) as f:
        header_os = set(re.findall(r'\b(OSMesa[A-Z]\w*)\s*\(', f.read()))
    for what, missing in (('declared in GL/gl.h, not in the gl.xml list', header_gl - gl),
                          ('listed, not exported', gl - exported),
                          ('declared in GL/osmesa.h, not exported', header_os - exported),
                          ('exported, neither GL nor OSMesa', exported - gl - header_os)):
        if missing:
            print('FAIL: %s: %s' % (what, ' '.join(sorted(missing))))
            ok = False
    print('%d GL functions (gl.h declares %d), %d OSMesa functions exported'
          % (len(gl & exported), len(header_gl), len(header_os & exported)))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
