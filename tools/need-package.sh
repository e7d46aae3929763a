#!/bin/sh
# need-package.sh PACKAGE FILE: make sure the Debian PACKAGE providing FILE is
# installed. As root it installs it with apt-get; otherwise it stops with the
# exact command to run. Used by the Makefile so a fresh clone sets itself up.
pkg=$1
file=$2
[ -e "$file" ] && exit 0
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "softrast: installing $pkg (for $file) with apt-get" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get install -y -q "$pkg" >/dev/null 2>&1 ||
        { apt-get update -q >/dev/null 2>&1 && apt-get install -y -q "$pkg" >/dev/null; } ||
        { echo "softrast: apt-get install $pkg failed" >&2; exit 1; }
    [ -e "$file" ] && exit 0
    echo "softrast: $pkg installed but $file is still missing" >&2
    exit 1
fi
echo "softrast: missing $file. Install it with:" >&2
echo "    sudo apt-get install -y $pkg" >&2
exit 1
