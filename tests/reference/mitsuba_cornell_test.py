#!/usr/bin/env python3
"""Reference test: vkray's scenes/cornell-box.json on lavapipe against Mitsuba
3's mi.cornell_box(), by the statistical rule of DESIGN.md (z_test.py).

Mitsuba renders K images in-process (seeds 0 .. K-1); `vkray render` renders K
EXR images of the shipped scene (seeds 0 .. K-1) on lavapipe with the
validation layer.

Two settings make both sides estimate the same image. Mitsuba's film gets
sample_border, so that the Gaussian filter of an edge pixel reaches past the
image as vkray's importance-sampled filter does (without it the bottom row,
where the floor ends, is rejected). And the variant is llvm_ad_rgb: Mitsuba's
scalar variants splat with a tabulated filter (ReconstructionFilter::
eval_discretized, 0.665 at 0.5 px where the Gaussian is 0.606), a wider
filter than the exact one its JIT variants and vkray use, which shows at the
light's edges (scalar_rgb is rejected there). Near those edges vkray's
estimate is heavy-tailed (a few of its filter samples reach the light), so
the odd pixel channel above the light may be rejected; the rule allows 0.25%. The shipped scene must pass. To show that the test can fail,
the same is done with a copy of the scene whose light is --perturb times as
bright, which must be rejected. Prints the pass fractions and the worst pixel
channels; writes both means as EXR and PNG, and on a failure the rejected
channels as a mask, into --out-dir.

Exit status: 0 passed, 1 failed, 77 (CTest's SKIP_RETURN_CODE) when Mitsuba 3
is not installed (the reason is printed).
"""
import argparse
import json
import pathlib
import subprocess
import sys
import time

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
sys.path.insert(0, str(HERE))
import mitsuba_env  # noqa: E402

SKIP = 77


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--vkray", required=True, help="the vkray executable")
    p.add_argument("--scene", default=str(ROOT / "scenes" / "cornell-box.json"))
    p.add_argument("--size", type=int, default=32, help="image width and height")
    p.add_argument("--spp", type=int, default=256, help="samples per pixel of each render")
    p.add_argument("--renders", type=int, default=8, help="independent renders per side (K)")
    p.add_argument("--variant", default="llvm_ad_rgb",
                   help="Mitsuba variant (scalar_rgb splats through a tabulated filter: see above)")
    p.add_argument("--device", default="lavapipe", help="vkray's --device")
    p.add_argument("--perturb", type=float, default=1.05,
                   help="light scale of the perturbed scene that must be rejected (1: no such check)")
    p.add_argument("--out-dir", default="reference-output")
    return p.parse_args()


def render_mitsuba(mi, args):
    """K renders of mi.cornell_box(): (K, size, size, 3)."""
    import numpy as np
    # sample_border: the edge pixels' filter reaches past the image, as vkray's does
    scene = mi.load_dict(mitsuba_env.cornell_box_dict(mi, args.size, args.spp, sample_border=True))
    images = []
    for seed in range(args.renders):
        images.append(np.array(mi.render(scene, spp=args.spp, seed=seed))[..., :3])
    return np.stack(images)


def render_vkray(mi, args, scene_path, tag):
    """K renders of `scene_path` by `vkray render`: (K, size, size, 3)."""
    import numpy as np
    images = []
    for seed in range(args.renders):
        out = pathlib.Path(args.out_dir) / f"{tag}-{seed}.exr"
        cmd = [args.vkray, "render", str(scene_path), "--width", str(args.size), "--height",
               str(args.size), "--spp", str(args.spp), "--seed", str(seed), "--device", args.device,
               "--validate", "-o", str(out)]
        run = subprocess.run(cmd, capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"FAILED: {' '.join(cmd)} exited with {run.returncode}:\n{run.stderr}")
        images.append(np.array(mi.Bitmap(str(out)))[..., :3])
        out.unlink()
    return np.stack(images)


def perturbed_scene(args):
    """A copy of the scene, in --out-dir, with every emission scaled by --perturb."""
    scene = json.loads(pathlib.Path(args.scene).read_text())
    for material in scene["materials"].values():
        if "emission" in material:
            material["emission"] = [args.perturb * c for c in material["emission"]]
    path = pathlib.Path(args.out_dir) / f"cornell-box-light-x{args.perturb:g}.json"
    path.write_text(json.dumps(scene, indent=2) + "\n")
    return path


def write_images(mi, args, tag, mean):
    import numpy as np
    out = pathlib.Path(args.out_dir)
    bitmap = mi.Bitmap(np.ascontiguousarray(mean, dtype=np.float32))
    bitmap.write(str(out / f"{tag}.exr"))
    bitmap.convert(mi.Bitmap.PixelFormat.RGB, mi.Struct.Type.UInt8, True).write(str(out / f"{tag}.png"))


def compare(mi, args, name, vkray, mitsuba):
    """Runs the rule on one pair, prints the figures; returns the Result."""
    import numpy as np
    import z_test
    result = z_test.z_test(vkray, mitsuba)
    failing = int(result.passed.size - np.count_nonzero(result.passed))
    print(f"{name}: {100 * result.pass_fraction:.3f}% of {result.passed.size} pixel channels pass"
          f" (needed {100 * z_test.PASS_FRACTION:.2f}%; {failing} rejected at the Sidak-corrected"
          f" alpha {result.alpha_sidak:.3g}); mean vkray / Mitsuba per channel"
          f" {np.round(vkray.mean.mean(axis=(0, 1)) / mitsuba.mean.mean(axis=(0, 1)), 4).tolist()}")
    print("  worst pixel channels (vkray vs Mitsuba, mean +- standard error):")
    print("\n".join(z_test.worst(result, vkray, mitsuba)))
    if not result.ok:
        mask = np.where(result.passed, 0.0, 1.0).astype(np.float32)
        mi.Bitmap(mask).write(str(pathlib.Path(args.out_dir) / f"{name}-rejected.exr"))
    return result


def main():
    args = parse_args()
    mi, reason = mitsuba_env.import_mitsuba(args.variant)
    if mi is None:
        print(f"SKIPPED: the Mitsuba 3 reference test needs Mitsuba: {reason}")
        return SKIP
    import z_test
    pathlib.Path(args.out_dir).mkdir(parents=True, exist_ok=True)
    print(f"Mitsuba {mi.__version__} {args.variant} against vkray ({args.device}): "
          f"{args.size}x{args.size}, {args.renders} renders x {args.spp} spp per side, max_depth 8")

    start = time.time()
    mitsuba = z_test.estimate(render_mitsuba(mi, args), args.spp)
    print(f"Mitsuba: {time.time() - start:.1f} s")
    start = time.time()
    vkray = z_test.estimate(render_vkray(mi, args, args.scene, "vkray"), args.spp)
    print(f"vkray: {time.time() - start:.1f} s")
    write_images(mi, args, "mitsuba-mean", mitsuba.mean)
    write_images(mi, args, "vkray-mean", vkray.mean)

    ok = compare(mi, args, "shipped", vkray, mitsuba).ok
    if not ok:
        print(f"FAILED: vkray's {args.scene} differs from mi.cornell_box(); images in {args.out_dir}")
    if args.perturb != 1:
        tag = f"light-x{args.perturb:g}"
        start = time.time()
        bright = z_test.estimate(render_vkray(mi, args, perturbed_scene(args), "vkray-" + tag), args.spp)
        print(f"vkray, light x{args.perturb:g}: {time.time() - start:.1f} s")
        if compare(mi, args, tag, bright, mitsuba).ok:
            print(f"FAILED: the test cannot tell a light x{args.perturb:g} from the shipped one: "
                  f"it has too few samples to detect that bias")
            ok = False
        else:
            print(f"as required, the light x{args.perturb:g} is rejected")
    print("PASSED" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
