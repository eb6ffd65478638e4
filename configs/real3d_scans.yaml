# Train on synthetic, test on real: the problem of configs/paper3d_office_desk.yaml (T = 10, B = 12 m,
# |A| = 50, the same depth camera and view sampling) on real tabletop scans from Debian's python3-pcl
# package (scripts/fetch-test-data.sh puts them in .cache/data/pcl): a SICK LMS400 laser scan of a
# table with objects, and two Kinect / stereo captures of tabletops. Each scan is voxelised at the
# training resolution, levelled so its dominant plane (floor or table) is horizontal (world.up: auto),
# and is one world with eval.node_sets random node sets of views around it.
seed: 1
budget: 12
horizon: 10
nodes: 50
world:
  scenes:
    - ../.cache/data/pcl/table_scene_lms400.pcd
    - ../.cache/data/pcl/milk_cartoon_all_small_clorox.pcd
    - ../.cache/data/pcl/table_scene_mug_stereo_textured.pcd
  resolution: 0.04
  up: auto
  margin: 2.0
sensor:
  type: depth_camera
  camera:
    width: 640
    height: 480
    fx: 525
    fy: 525
    cx: 319.5
    cy: 239.5
    min_range: 0.5
    max_range: 4.0
    stride: 8
views:
  radius_min: 0.8
  radius_max: 2.0
  height_min: 0.4
  height_max: 1.8
  aim_jitter_deg: 15
eval:
  node_sets: 10
  snapshot_steps: [3, 6, 10]
# travel.cost is pinned to euclidean (straight lines), the travel of the numbers in docs/STUDY3D.md; the
# default for imported scenes is geodesic (through free voxels): --set travel.cost=geodesic.
travel:
  cost: euclidean
