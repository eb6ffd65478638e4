# The paper's real-data test (Sec. V-B): the TUM RGB-D "freiburg1_desk" recording, with the problem of
# configs/paper3d_office_desk.yaml (T = 10, B = 12 m, |A| = 50). The world's object voxels are the fused
# point clouds of all frames; each node set is 50 recorded frames drawn at random, and a node's
# measurement is its real depth image at its ground-truth pose. Download and unpack the sequence first
# (https://vision.in.tum.de/data/datasets/rgbd-dataset/download, rgbd_dataset_freiburg1_desk.tgz) into
# data/rgbd_dataset_freiburg1_desk, or point world.tum at it: --set "world.tum=[/path/to/it]".
seed: 1
budget: 12
horizon: 10
nodes: 50
world:
  tum: [../data/rgbd_dataset_freiburg1_desk]
  resolution: 0.04
  margin: 0.5
  camera:  # Freiburg 1 (the defaults, given here for clarity)
    width: 640
    height: 480
    fx: 517.3
    fy: 516.5
    cx: 318.6
    cy: 255.3
sensor:
  type: depth_camera
  camera:
    min_range: 0.5
    max_range: 4.0
    stride: 8
eval:
  node_sets: 20
  snapshot_steps: [3, 6, 10]
