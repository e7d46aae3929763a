#!/bin/sh
# render-scenes.sh SOFTRAST OUTDIR: renders every examples/scenes/*.scene
# with the softrast command into OUTDIR/<name>.png and prints each path.
# Run from the repository's top (make demo does).
set -e
cli=${1:?usage: tools/render-scenes.sh SOFTRAST OUTDIR}
out=${2:?usage: tools/render-scenes.sh SOFTRAST OUTDIR}
mkdir -p "$out"
for scene in examples/scenes/*.scene; do
    name=$(basename "$scene" .scene)
    "$cli" render "$scene" -o "$out/$name.png"
    echo "$out/$name.png"
done
