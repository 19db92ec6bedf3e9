#!/usr/bin/python3
"""Peer comparison: Debian's Open3D 0.16 (python3-open3d) against slamm on the same RGB-D
frame folder, in the same run, on the same machine.

  /usr/bin/python3 tests/peers/open3d_redkitchen.py [--slamm build/release/slamm]
        [--dataset ../shared/data/7scenes-redkitchen] [--resolution 256]

Runs, and prints side by side with ratios:
  * Open3D legacy UniformTSDFVolume integration with the data set's ground-truth poses, at the
    same resolution and volume as slamm (ms per frame, wall clock);
  * Open3D legacy RGB-D odometry (hybrid term), frame to frame, and its ATE;
  * slamm fuse (tracking), its ATE and per-stage GPU ms from metrics.json;
  * at 256^3, slamm's whole frame as a multiple of Open3D's integration, beside issue 3's bar.
Open3D's tensor SLAM pipeline cannot run here: the Debian CPU build lacks its bilateral
filter ("FilterBilateral ... not implemented"), so it is not measured.
Use Debian's /usr/bin/python3: another python3 earlier on PATH may lack open3d.
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import open3d as o3d


# Issue 3: a whole frame at 256^3 in at most 140 ms on the machine where Open3D's
# UniformTSDFVolume integration took about 39 ms a frame.
ISSUE_RESOLUTION = 256
ISSUE_FRAME_MS = 140.0
ISSUE_OPEN3D_INTEGRATE_MS = 39.0


def load_frames(folder):
    ids = sorted(os.path.basename(p)[6:12] for p in glob.glob(os.path.join(folder, "frame-*.depth.png")))
    k = np.loadtxt(os.path.join(folder, "camera-intrinsics.txt"))
    poses = [np.loadtxt(os.path.join(folder, f"frame-{i}.pose.txt")) for i in ids]
    return ids, k, poses


def rgbd(folder, frame_id, depth_trunc):
    colour = o3d.io.read_image(os.path.join(folder, f"frame-{frame_id}.color.png"))
    depth = o3d.io.read_image(os.path.join(folder, f"frame-{frame_id}.depth.png"))
    return o3d.geometry.RGBDImage.create_from_color_and_depth(
        colour, depth, depth_scale=1000.0, depth_trunc=depth_trunc, convert_rgb_to_intensity=False)


def ate(estimate, truth):
    """RMSE of translation differences, estimate anchored at ground-truth pose 0 (no fit)."""
    d = [np.linalg.norm(e[:3, 3] - g[:3, 3]) for e, g in zip(estimate, truth)]
    return float(np.sqrt(np.mean(np.square(d))))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--slamm", default="build/release/slamm")
    ap.add_argument("--dataset", default="../shared/data/7scenes-redkitchen")
    ap.add_argument("--resolution", type=int, default=256)
    args = ap.parse_args()

    ids, k, poses = load_frames(args.dataset)
    with tempfile.TemporaryDirectory() as out:
        # slamm first: its metrics tell the volume it fitted, which Open3D then uses too.
        subprocess.run([args.slamm, "fuse", "--dataset", args.dataset, "--out", out,
                        "--resolution", str(args.resolution)], check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "metrics.json")) as f:
            slamm = json.load(f)
    side = slamm["volume_side_m"]
    intrinsic = o3d.camera.PinholeCameraIntrinsic(640, 480, k[0, 0], k[1, 1], k[0, 2], k[1, 2])

    # Open3D legacy uniform TSDF integration with ground-truth poses (extrinsic = world-to-camera).
    volume = o3d.pipelines.integration.UniformTSDFVolume(
        length=side, resolution=args.resolution, sdf_trunc=5.0 * side / args.resolution,
        color_type=o3d.pipelines.integration.TSDFVolumeColorType.RGB8,
        origin=np.array(slamm["volume_origin_m"], dtype=float).reshape(3, 1))
    images = [rgbd(args.dataset, i, 8.0) for i in ids]
    start = time.perf_counter()
    for image, pose in zip(images, poses):
        volume.integrate(image, intrinsic, np.linalg.inv(pose))
    o3d_integrate_ms = 1000.0 * (time.perf_counter() - start) / len(images)

    # Open3D legacy RGB-D odometry, frame to frame, hybrid (photometric + geometric) term.
    option = o3d.pipelines.odometry.OdometryOption()
    estimate = [poses[0]]
    start = time.perf_counter()
    for a, b in zip(images[:-1], images[1:]):
        ok, t_ab, _ = o3d.pipelines.odometry.compute_rgbd_odometry(
            b, a, intrinsic, np.identity(4), o3d.pipelines.odometry.RGBDOdometryJacobianFromHybridTerm(), option)
        estimate.append(estimate[-1] @ (t_ab if ok else np.identity(4)))
    o3d_odometry_ms = 1000.0 * (time.perf_counter() - start) / (len(images) - 1)
    o3d_ate = ate(estimate, poses)

    s_ms = slamm["ms"]
    rows = [
        ("ATE (m, anchored at ground truth 0)", slamm.get("ate_rmse_m", float("nan")), o3d_ate, "odometry"),
        ("integration ms/frame (slamm GPU, Open3D wall)", s_ms["integrate"]["median"], o3d_integrate_ms, "UniformTSDFVolume"),
        ("tracking ms/frame", s_ms["track"]["median"], o3d_odometry_ms, "RGB-D odometry"),
        ("whole frame ms (slamm wall)", s_ms["frame_total"]["median"], o3d_integrate_ms + o3d_odometry_ms,
         "integrate + odometry"),
    ]
    print(f"peer comparison on {args.dataset}, {len(ids)} frames, {args.resolution}^3 voxels, {side:.2f} m cube, "
          f"slamm device: {slamm['device']}, Open3D {o3d.__version__} (CPU)")
    print(f"{'measure':48} {'slamm':>10} {'Open3D':>10} {'Open3D/slamm':>13}  Open3D part")
    for name, a, b, part in rows:
        print(f"{name:48} {a:10.4f} {b:10.4f} {b / a if a else float('nan'):13.2f}  {part}")
    print(f"slamm tracking failures: {slamm['tracking_failures']} of {slamm['frames'] - 1} frames")
    # Issue 3's bar as a multiple of this run's Open3D integration: these machines swing by
    # ~1.7x between phases, the ratio does not.
    if args.resolution == ISSUE_RESOLUTION:
        frame_ms = s_ms["frame_total"]["median"]
        bar = ISSUE_FRAME_MS / ISSUE_OPEN3D_INTEGRATE_MS
        print(f"slamm's whole frame is {frame_ms / o3d_integrate_ms:.2f} times Open3D's integration "
              f"(the bar: {bar:.2f} times, {bar * o3d_integrate_ms:.0f} ms in this run; "
              f"{ISSUE_FRAME_MS:.0f} ms where Open3D integrated in {ISSUE_OPEN3D_INTEGRATE_MS:.0f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
