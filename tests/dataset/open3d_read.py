"""Open3D's side of tests/dataset/pcd_open3d_test.cpp (Debian's python3-open3d).

  open3d_read.py read PCD OUT.json        load PCD the way OpenCOOD does
  open3d_read.py write_opv2v IN.json PCD  write PCD the way OPV2V's files were written

`read` is OpenCOOD's opencood/utils/pcd_utils.py:pcd_to_np step by step: the legacy
o3d.io.read_point_cloud, xyz = points, intensity = first colour channel, float32. It
writes {"open3d", "n", "has_colors", "points", "intensity"} to OUT.json; the float32
values go out as exact decimal doubles. `write_opv2v` is OpenCDA's DataDumper
(save_lidar_points): colours (intensity, 0, 0), write_point_cloud(write_ascii=True),
from IN.json {"points": [[x, y, z], ...], "intensity": [...]}.
Exit 3 when open3d cannot be imported, 2 on bad arguments.
"""
import json
import sys

try:
    import numpy as np
    import open3d as o3d
except ImportError as e:
    sys.stderr.write("cannot import open3d (%s): install Debian's python3-open3d "
                     "(scripts/install.sh does)\n" % e)
    sys.exit(3)


def pcd_to_np(path):
    pcd = o3d.io.read_point_cloud(path)
    xyz = np.asarray(pcd.points)
    intensity = np.expand_dims(np.asarray(pcd.colors)[:, 0], -1)
    # Raises when colours are missing (0 rows against N): what OpenCOOD's loader hits.
    return pcd, np.asarray(np.hstack((xyz, intensity)), dtype=np.float32)


def read(path, out):
    pcd, lidar = pcd_to_np(path)
    result = {
        "open3d": o3d.__version__,
        "n": int(lidar.shape[0]),
        "has_colors": bool(pcd.has_colors()),
        "points": [[float(v) for v in row[:3]] for row in lidar],
        "intensity": [float(row[3]) for row in lidar],
    }
    with open(out, "w") as f:
        json.dump(result, f)


def write_opv2v(src, path):
    with open(src) as f:
        data = json.load(f)
    intensity = np.asarray(data["intensity"], dtype=np.float64)
    colours = np.c_[intensity, np.zeros_like(intensity), np.zeros_like(intensity)]
    pcd = o3d.geometry.PointCloud()
    pcd.points = o3d.utility.Vector3dVector(np.asarray(data["points"], dtype=np.float64))
    pcd.colors = o3d.utility.Vector3dVector(colours)
    if not o3d.io.write_point_cloud(path, pointcloud=pcd, write_ascii=True):
        sys.stderr.write("open3d could not write %s\n" % path)
        sys.exit(1)


if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[1] not in ("read", "write_opv2v"):
        sys.stderr.write(__doc__)
        sys.exit(2)
    (read if sys.argv[1] == "read" else write_opv2v)(sys.argv[2], sys.argv[3])
