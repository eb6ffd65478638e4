world:
  tum: [seq]
  frame_step: 2
  depth_scale: 5000
  max_time_difference: 0.02
  interpolate: false
  camera: {width: 8, height: 6, fx: 8, fy: 8, cx: 3.5, cy: 2.5}
sensor:
  camera: {stride: 2, min_range: 0.2, max_range: 5}
train: {regressor: xgboost_boosted, boost: {rounds: 5, learning_rate: 0.3, max_depth: 3, subsample: 0.5}}
