#!/usr/bin/env python3
"""What a reduced (float32) snapshot encoding would cost in a strain window.

For pairs of snapshots of a run log that are d eps1 apart in the biaxial test
(default 1e-5, the paper's d eps_p), computes each grain's unwrapped
displacement u = h1 (s1 + image1) - h0 (s0 + image0) from the float64
snapshots and from the same positions rounded to float32, then:
  - the rms displacement error relative to the rms non-affine displacement;
  - the error of the best-fit (least-squares) displacement gradient's shear
    invariant d gamma = eps_I - eps_II relative to d gamma itself.
Prints one line per pair and the worst case.

  /usr/bin/python3 docs/scripts/snapshot_precision.py LOG [--deps1 1e-5] [--pairs 5]
"""
import argparse
import glob
import os

import h5py
import numpy as np


def load(path):
    with h5py.File(path, "r") as f:
        s = f["grains/reduced_position"][...]
        image = f["grains/image"][...]
        h = f["cell"].attrs["h"]
        phase = f.attrs["phase"]
        phase = phase.decode() if isinstance(phase, bytes) else str(phase)
        h_y0 = float(np.ravel(f["cell"].attrs["reference_h_y0"])[0])
        step = int(np.ravel(f.attrs["step"])[0])
    return dict(s=s, image=image, h=h, phase=phase, eps1=(h_y0 - h[1]) / h_y0, step=step)


def unwrapped(snap, dtype):
    # What a reader of a float32 file would rebuild: positions stored as float32.
    r = (snap["s"] + snap["image"]) * snap["h"]
    return r.astype(dtype).astype(np.float64)


def shear(grad):
    sym = 0.5 * (grad + grad.T)
    ev = np.linalg.eigvalsh(sym)
    return ev[1] - ev[0]


def gradient(r0, u):
    # Least squares u = A (r0 - mean) + b; A is the mean displacement gradient.
    x = r0 - r0.mean(axis=0)
    a, *_ = np.linalg.lstsq(x, u - u.mean(axis=0), rcond=None)
    return a.T


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("log")
    ap.add_argument("--deps1", type=float, default=1e-5)
    ap.add_argument("--pairs", type=int, default=5)
    args = ap.parse_args()
    snaps = [load(p) for p in sorted(glob.glob(os.path.join(args.log, "snapshots", "step_*.h5")))]
    snaps = [s for s in snaps if s["phase"] == "biaxial"]
    if len(snaps) < 2:
        raise SystemExit(f"{args.log}: needs at least two biaxial snapshots")
    picks = np.linspace(0, len(snaps) - 2, args.pairs).astype(int)
    worst_u, worst_g = 0.0, 0.0
    print("step0,step1,deps1,rms_u_nonaffine,rel_rms_u_error_f32,dgamma,rel_dgamma_error_f32")
    for k in picks:
        a = snaps[k]
        # the first later snapshot at least deps1 further
        later = [b for b in snaps[k + 1:] if b["eps1"] - a["eps1"] >= args.deps1 * (1 - 1e-6)]
        if not later:
            continue
        b = later[0]
        r0 = unwrapped(a, np.float64)
        u64 = unwrapped(b, np.float64) - r0
        u32 = unwrapped(b, np.float32) - unwrapped(a, np.float32)
        g64 = gradient(r0, u64)
        g32 = gradient(unwrapped(a, np.float32), u32)
        x = r0 - r0.mean(axis=0)
        nonaffine = u64 - u64.mean(axis=0) - x @ g64.T
        rms_na = np.sqrt(np.mean(np.sum(nonaffine**2, axis=1)))
        rel_u = np.sqrt(np.mean(np.sum((u32 - u64) ** 2, axis=1))) / rms_na
        dg = shear(g64)
        rel_g = abs(shear(g32) - dg) / dg
        worst_u, worst_g = max(worst_u, rel_u), max(worst_g, rel_g)
        print(f"{a['step']},{b['step']},{b['eps1'] - a['eps1']:.4g},{rms_na:.4g},{rel_u:.3g},{dg:.4g},{rel_g:.3g}")
    print(f"# worst: float32 positions give {worst_u:.3g} of the rms non-affine displacement, "
          f"{worst_g:.3g} of d gamma")


if __name__ == "__main__":
    main()
