#!/usr/bin/env bash
# quickstart.sh - the two Quick start commands of README.md.
#   bash quickstart.sh render [DIR]  render the built-in default scene in
#                                    every shading mode into DIR (out/default)
#   bash quickstart.sh test          build what the tests need and run the
#                                    test suite (all but the suite bench)
# Each installs missing Debian packages (apt-get, as root), configures and
# builds in build/, then runs.  Safe to run again.
# FP_WERROR=1 builds with -Werror (CI).  FP_BUILD_DIR overrides build/.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(meson ninja-build pkg-config gcc g++ cmake
          libosmesa6-dev libegl-dev libgl1-mesa-dri libglu1-mesa-dev
          libglfw3-dev xvfb libopenimageio-dev openimageio-tools libvtk9-dev
          fonts-dejavu-core python3 xauth khronos-api)
BUILD=${FP_BUILD_DIR:-build}

install_deps() {
    local missing=()
    for p in "${PACKAGES[@]}"; do
        dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
    done
    if [ ${#missing[@]} -gt 0 ]; then
        echo "quickstart: installing ${missing[*]}" >&2
        if [ "$(id -u)" -ne 0 ]; then
            echo "quickstart: need root to apt-get install ${missing[*]}" >&2
            exit 1
        fi
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
    fi
}

configure() {
    # -O2 without debug info (asserts stay on): the C++ tools and tests
    # compile ~25% faster without it, and neither command needs a debugger
    # (a developer's own `meson setup build` keeps debugoptimized's -g)
    local opts=(-Doptimization=2 -Ddebug=false -Db_ndebug=false)
    [ "${FP_WERROR:-0}" = 1 ] && opts+=(-Dwerror=true)
    if [ -f "$BUILD/build.ninja" ]; then
        meson configure "$BUILD" "${opts[@]}" >/dev/null
    else
        # gold (binutils) links when there is one: the tests and tools link
        # OpenImageIO, VTK and Mesa, whose symbol tables GNU ld reads slowly
        # (about 22 s of CPU over the build's 65 links, gold about 2 s).
        # CC_LD / CXX_LD set by the caller win; meson reads them at setup.
        if [ -z "${CC_LD:-}${CXX_LD:-}" ] && command -v ld.gold >/dev/null 2>&1; then
            CC_LD=gold CXX_LD=gold meson setup "$BUILD" "${opts[@]}" >/dev/null
        else
            meson setup "$BUILD" "${opts[@]}" >/dev/null
        fi
    fi
}

build() {
    configure
    ninja -C "$BUILD" | tail -n 3
}

case "${1:-}" in
render)
    install_deps
    build
    out=${2:-out/default}
    mkdir -p "$out"
    for mode in flat gouraud phong fastphong; do
        "$BUILD/apps/render/fastphong-render" --scene default --shading "$mode" \
            --size 1024x1024 --out "$out/$mode.png"
    done
    echo "quickstart: images in $out/" >&2
    ;;
test)
    install_deps
    configure
    # meson test builds what the tests depend on: of bench/, the programs
    # the test cli-bench runs (CI's sanitizer stages compile the rest)
    meson test -C "$BUILD" --print-errorlogs --num-processes 2
    ;;
*)
    echo "usage: bash quickstart.sh render [DIR] | test" >&2
    exit 2
    ;;
esac
