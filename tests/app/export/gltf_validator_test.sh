#!/bin/sh
# export-gltf's output passes Khronos' glTF-Validator with no error and no warning.
# usage: gltf_validator_test.sh VFCVIEW NODE VALIDATOR_DIR WORK_DIR (builtin | MODELS_DIR)
#   builtin     every built-in scene (the city's 80 MB take the validator about 10 s and 1.6 GB)
#   MODELS_DIR  every .gltf/.glb below it, imported and re-exported
set -eu
vfcview=$1 node=$2 validator=$3 work=$4 what=$5
here=$(dirname "$0")
if [ ! -d "$validator/node_modules/gltf-validator" ]; then
    echo "gltf-validator is not installed in $validator: run third_party/install-deps.sh" >&2
    exit 1
fi
rm -rf "$work"
mkdir -p "$work"
files=""
export_one() {  # $1 scene or path, $2 output name
    if ! "$vfcview" export-gltf "$1" -o "$work/$2.glb"; then
        echo "export-gltf $1 failed" >&2
        exit 1
    fi
    files="$files $work/$2.glb"
}
if [ "$what" = builtin ]; then
    for scene in $("$vfcview" --list-scenes | cut -f1); do
        export_one "$scene" "$scene"
    done
else
    # Models the importer refuses (Draco, say) are not re-exported: their refusal is tested elsewhere.
    for model in $(find "$what" -name '*.gltf' -o -name '*.glb' | sort); do
        name=$(basename "$(dirname "$model")")-$(basename "$model" | sed 's/\.[^.]*$//')
        if "$vfcview" export-bounds "$model" -o "$work/$name.bounds.json" 2>/dev/null; then
            export_one "$model" "$name"
        else
            echo "skipped $model: not importable"
        fi
    done
fi
[ -n "$files" ] || { echo "nothing was exported" >&2; exit 1; }
# shellcheck disable=SC2086
exec "$node" "$here/../../tools/validate_gltf.js" "$validator" $files
