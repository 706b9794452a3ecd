#!/usr/bin/env bash
# compare_renders.sh — renders every shipped scene with two vkray binaries and
# checks that the images are bit-identical (a refactor's proof that nothing
# moved).
#
#   scripts/compare_renders.sh BEFORE AFTER [OUTDIR]
#
# BEFORE, AFTER: vkray executables (e.g. /work/baseline/vkray build/vkray).
# Every scene under scenes/ that the BEFORE binary loads (scenes/bad/ and
# schema.json skipped) is rendered on each of DEVICES (default: lavapipe cpu)
# with each of INTEGRATORS (default: whitted path) at WIDTH x HEIGHT, SPP
# samples, seed SEED, to linear .exr (SCENES, a list of paths under the
# repository, renders just those); a pair whose files differ is compared
# pixel by pixel with oiiotool (--fail 0: any difference fails). A render the
# BEFORE binary refuses (exit status 2: the integrator does not apply) is
# skipped, and AFTER must refuse it too. Prints one line per render and a
# summary; exits 1 if any pair differs or fails on one side only.
set -u
if [ $# -lt 2 ]; then
  echo "usage: $0 BEFORE AFTER [OUTDIR]" >&2
  exit 2
fi
before=$1
after=$2
out=${3:-$(mktemp -d /tmp/compare_renders.XXXXXX)}
root=$(cd "$(dirname "$0")/.." && pwd)
devices=${DEVICES:-lavapipe cpu}
integrators=${INTEGRATORS:-whitted path}
width=${WIDTH:-64}
height=${HEIGHT:-48}
spp=${SPP:-4}
seed=${SEED:-7}
mkdir -p "$out/before" "$out/after"

same=0
differ=0
skipped=0
failed=0
cd "$root"
scenes=${SCENES:-$(find scenes -type f \( -name '*.json' -o -name '*.gltf' -o -name '*.glb' -o -name '*.lua' \
  -o -name '*.xml' \) -not -path 'scenes/bad/*' -not -name schema.json | sort)}
for scene in $scenes; do
  for device in $devices; do
    for integrator in $integrators; do
      name=$(echo "$scene" | tr '/' '_')
      name="${name%.*}.$device.$integrator.exr"
      args=(render "$scene" --width "$width" --height "$height" --spp "$spp" --seed "$seed"
            --device "$device" --integrator "$integrator")
      "$before" "${args[@]}" -o "$out/before/$name" >/dev/null 2>"$out/before/$name.log"
      rb=$?
      "$after" "${args[@]}" -o "$out/after/$name" >/dev/null 2>"$out/after/$name.log"
      ra=$?
      if [ $rb -ne 0 ] || [ $ra -ne 0 ]; then
        if [ $rb -eq $ra ]; then
          echo "skip   $name (both exit $rb: $(tail -n 1 "$out/before/$name.log"))"
          skipped=$((skipped + 1))
        else
          echo "FAIL   $name (before exit $rb, after exit $ra)"
          failed=$((failed + 1))
        fi
        continue
      fi
      if cmp -s "$out/before/$name" "$out/after/$name" ||
         oiiotool "$out/before/$name" "$out/after/$name" --diff --fail 0 --failpercent 0 \
           --warn 0 >"$out/$name.diff" 2>&1; then
        echo "same   $name"
        same=$((same + 1))
      else
        echo "DIFFER $name ($(grep -m1 -i 'max error' "$out/$name.diff"))"
        differ=$((differ + 1))
      fi
    done
  done
done
echo "compare_renders: $same identical, $differ differ, $failed failed on one side, $skipped skipped" \
     "(${width}x${height}, $spp spp, seed $seed; images in $out)"
[ $differ -eq 0 ] && [ $failed -eq 0 ]
