#!/usr/bin/env bash
# compare_renders_config.sh — renders every shipped scene (scenes/, not
# scenes/bad/) with two vkray binaries on lavapipe and on the CPU reference,
# small (64 x 48, 4 spp, seed 1), to EXR, and compares the pixels exactly
# (idiff, any difference fails). A scene that fails to render must fail alike
# (same exit status) with both. Prints one line per scene and device; exits 1
# when anything differs.
#   usage: scripts/compare_renders_config.sh BEFORE_VKRAY AFTER_VKRAY OUT_DIR [DEVICE...]
# (Written for branch `config` of issue 12; scripts/compare_renders.sh, from
# the `layout` branch, does the same job.)
set -u
if [ $# -lt 3 ]; then
  echo "usage: $0 BEFORE_VKRAY AFTER_VKRAY OUT_DIR [DEVICE...]" >&2
  exit 2
fi
before=$1 after=$2 out=$3
shift 3
devices=("$@")
[ ${#devices[@]} -eq 0 ] && devices=(lavapipe cpu)
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"

differ=0 same=0
while IFS= read -r scene; do
  rel=${scene#"$root/scenes/"}
  name=$(echo "$rel" | tr '/' '_')
  for device in "${devices[@]}"; do
    a="$out/$name.$device.before.exr" b="$out/$name.$device.after.exr"
    rm -f "$a" "$b"
    args=(render "$scene" --device "$device" --width 64 --height 48 --spp 4 --seed 1)
    "$before" "${args[@]}" -o "$a" > /dev/null 2> "$out/$name.$device.before.log"
    sa=$?
    "$after" "${args[@]}" -o "$b" > /dev/null 2> "$out/$name.$device.after.log"
    sb=$?
    if [ $sa -ne $sb ]; then
      echo "DIFFER  $rel $device: exit status $sa before, $sb after"
      differ=$((differ + 1))
    elif [ $sa -ne 0 ]; then
      echo "same    $rel $device: both exit $sa ($(tail -n 1 "$out/$name.$device.after.log"))"
      same=$((same + 1))
    elif idiff -fail 0 -failpercent 0 -warn 0 "$a" "$b" > "$out/$name.$device.idiff" 2>&1; then
      echo "same    $rel $device"
      same=$((same + 1))
    else
      echo "DIFFER  $rel $device: pixels ($(grep -m1 -i 'max error' "$out/$name.$device.idiff"))"
      differ=$((differ + 1))
    fi
  done
done < <(find "$root/scenes" -path "$root/scenes/bad" -prune -o -type f \
           \( -name '*.json' -o -name '*.gltf' -o -name '*.glb' -o -name '*.lua' -o -name '*.xml' \) \
           ! -name schema.json -print | sort)

echo "$same same, $differ differing"
[ $differ -eq 0 ]
