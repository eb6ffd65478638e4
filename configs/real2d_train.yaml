# The real-map preset: train ExpLOre for real building maps (SLAM occupancy grids at 0.05-0.1 m per
# cell, such as ../shared/data/maps2d or a ROS map_server map) on generated buildings only, and test it
# on the real maps with configs/real2d_maps.yaml (or any world.maps). Every choice below was made on the
# dev stream of generated buildings (docs/LEARNING.md, docs/learning/learner.md), never on a real map.
#  - worlds: world.generator floor_plan (rooms, corridors, doors, furniture, Outside beyond the envelope)
#    on a 45 m x 45 m grid whose cell size is drawn per world from 0.05, 0.075 and 0.1 m, so that the
#    model sees the resolutions real maps come in;
#  - travel: geodesic (around walls, through doors), the default for imported maps, so that training
#    sees the travel costs the robot has on a real map;
#  - problem: an 8 m, 90-degree laser with 64 rays, T = 30 views, B = 150 m, |A| = 300 candidate nodes;
#  - features: the 15 of the paper's set plus unknown_visible_frac (the unknown share of the fan), all
#    ratios that mean the same at any resolution (docs/LEARNING.md, "Features");
#  - labels: 8 random feasible actions per sampled state, each valued by rolling out the clairvoyant
#    oracle after it (train.rollout: oracle, the paper's ExpLOre), fitted as their order within the
#    state (train.boost.objective: pairwise). On dev, with the oracle of docs/ORACLE.md, the oracle's
#    roll-outs matched or beat the learner's own (train.rollout: learner, shipped as
#    models/real2d_learner_rollouts.bin) with truth travel and were level with belief travel
#    (docs/learning/label_source.md). With GCB alone as the oracle it was the other way round: the
#    learner spent its whole budget by about step 20 and ended below average_entropy
#    (docs/learning/learner.md).
#    Training time on 2 cores: models/README.md (measured, generated).
seed: 1
budget: 150
horizon: 30
nodes: 300
world:
  generator: floor_plan
  width: 900
  height: 900
  resolution: 0.05
  resolutions: [0.05, 0.075, 0.1]
travel:
  cost: geodesic
  known: truth  # the shipped models were trained and tested on the true floor plan (belief is the default here)
sensor:
  fov_deg: 90
  rays: 64
  range: 8
eval:
  worlds: 10
  node_sets: 4
train:
  iterations: 30
  points_per_iteration: 100
  worlds: 10
  node_sets: 10
  query_all_actions: false
  actions_per_state: 8
  rollout: oracle
  boost:
    objective: pairwise
  features: [ig_average_entropy, ig_occlusion_aware, ig_unobserved_voxel, ig_rear_side_voxel,
             ig_rear_side_entropy, ig_proximity_count, distance_rel_max, distance_rel_budget, bearing_cos,
             bearing_sin, heading_change_cos, heading_change_sin, travelled, remaining_budget, time,
             unknown_visible_frac]

# lambdas: each heuristic's λ, chosen on dev by studies/tune-lambda.yaml
# on real2d_train's dev split (docs/baselines/lambda_real2d_train.md).
lambdas:
  average_entropy: 0.03
  occlusion_aware: 10
  unobserved_voxel: 0.03
  rear_side_voxel: 10
  rear_side_entropy: 10
  proximity_count: 10

# frontier: frontier_cost's gain_scale and goal, chosen on dev by studies/tune-frontier.yaml
# on real2d_train's dev split (docs/baselines/frontier_real2d_train.md); potential_scale stays at its
# default: only the ratio of the two scales matters.
frontier:
  gain_scale: 0.3
  goal: centroid
