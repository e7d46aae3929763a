#!/bin/sh
# test-install.sh DIR: installs softrast into DIR/prefix with `make install`
# and builds a small program against it using only pkg-config (shared and
# static), runs both and checks what they print. Exit 0 on success, 77 when
# pkg-config is missing and cannot be installed (not root), 1 on failure.
# Run from the repository's top (tests/test_cli.c does).
set -e
dir=${1:?usage: tools/test-install.sh DIR}
prefix="$dir/prefix"
mkdir -p "$dir"
if ! command -v pkg-config >/dev/null 2>&1; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "test-install: installing pkg-config with apt-get" >&2
        export DEBIAN_FRONTEND=noninteractive
        apt-get install -y -q pkg-config >/dev/null 2>&1 ||
            { apt-get update -q >/dev/null 2>&1 && apt-get install -y -q pkg-config >/dev/null 2>&1; } || true
    fi
    if ! command -v pkg-config >/dev/null 2>&1; then
        echo "test-install: SKIPPED: pkg-config is not installed (sudo apt-get install -y pkg-config)" >&2
        exit 77
    fi
fi
# A clean make: not the sanitizer build a parent `make test SAN=1` passes down.
env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL -u SAN make -s install SAN=0 PREFIX="$prefix" >"$dir/install.log" 2>&1 ||
    { cat "$dir/install.log" >&2; echo "test-install: make install failed" >&2; exit 1; }
for f in include/softrast.h include/softrast/scene_file.h lib/libsoftrast.a lib/libsoftrast.so \
         lib/libsoftrast.so.1 lib/pkgconfig/softrast.pc bin/softrast; do
    [ -e "$prefix/$f" ] || { echo "test-install: $prefix/$f was not installed" >&2; exit 1; }
done
cat >"$dir/hello.c" <<'PROG'
/* A program outside the tree: one red unlit triangle over the middle. */
#include <stdio.h>
#include <softrast.h>
int main(void)
{
    sr_context *ctx;
    sr_framebuffer *fb;
    if (sr_context_create(NULL, &ctx) || sr_framebuffer_create(ctx, &(sr_framebuffer_desc){.width = 8, .height = 8}, &fb))
        return 1;
    sr_framebuffer_clear(fb, sr_v3(0, 0, 1));
    sr_vec3 p[3] = {{-1, -1, 0.5f}, {1, -1, 0.5f}, {0, 1, 0.5f}};
    uint32_t idx[3] = {0, 1, 2};
    sr_mesh mesh = {.vertex_count = 3, .positions = p, .triangle_count = 1, .indices = idx};
    sr_material red = sr_material_default();
    red.diffuse = sr_v3(1, 0, 0);
    sr_scene scene = {0};
    if (sr_draw(ctx, fb, &scene, &(sr_draw_desc){.mesh = &mesh, .material = &red, .shading = SR_SHADING_UNLIT}, NULL))
        return 1;
    const uint8_t *c = fb->rgba8 + (4 * 8 + 4) * 4, *b = fb->rgba8;
    printf("%s centre %u %u %u corner %u %u %u\n", SOFTRAST_VERSION, c[0], c[1], c[2], b[0], b[1], b[2]);
    sr_framebuffer_destroy(fb);
    sr_context_destroy(ctx);
    return 0;
}
PROG
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
version=$(pkg-config --modversion softrast)
want="$version centre 255 0 0 corner 0 0 255"
cc=${CC:-cc}
# shared: the default when both libraries are there
$cc -std=c11 -o "$dir/hello_shared" "$dir/hello.c" $(pkg-config --cflags --libs softrast)
got=$(LD_LIBRARY_PATH="$prefix/lib" "$dir/hello_shared")
[ "$got" = "$want" ] || { echo "test-install: shared: got '$got', want '$want'" >&2; exit 1; }
if command -v ldd >/dev/null 2>&1; then
    LD_LIBRARY_PATH="$prefix/lib" ldd "$dir/hello_shared" | grep -q "$prefix/lib/libsoftrast.so.1" ||
        { echo "test-install: hello_shared does not load the installed libsoftrast.so.1" >&2; exit 1; }
fi
# static: pkg-config --static adds the private dependencies
$cc -std=c11 -static -o "$dir/hello_static" "$dir/hello.c" $(pkg-config --static --cflags --libs softrast)
got=$("$dir/hello_static")
[ "$got" = "$want" ] || { echo "test-install: static: got '$got', want '$want'" >&2; exit 1; }
# the installed command runs too
"$prefix/bin/softrast" --version | grep -q "softrast $version" ||
    { echo "test-install: the installed softrast does not run" >&2; exit 1; }
echo "test-install: shared and static programs built with pkg-config against $prefix: ok"
