# The shipped models of models/ and their presets, sourced by scripts/train-models.sh and
# scripts/models-subset.sh (one list for both).
# name -> "training config | test config | extra eval --set arguments | extra train --set arguments"
# (--set arguments space separated). real2d is the paper's ExpLOre (labels from the oracle's roll-outs);
# real2d_learner_rollouts the same preset labelled by the learner's own roll-outs (ExpLOre-API), its row
# beside it on the same test instances (docs/learning/label_source.md chose between them on dev).
declare -A shipped_presets=(
  [paper2d_parallel_lines]="configs/paper2d_parallel_lines.yaml|configs/paper2d_parallel_lines.yaml|"
  [paper2d_periphery_blocks]="configs/paper2d_periphery_blocks.yaml|configs/paper2d_periphery_blocks.yaml|"
  [paper2d_poisson_disks]="configs/paper2d_poisson_disks.yaml|configs/paper2d_poisson_disks.yaml|"
  [paper2d_block_world]="configs/paper2d_block_world.yaml|configs/paper2d_block_world.yaml|"
  [real2d]="configs/real2d_train.yaml|configs/real2d_maps.yaml|travel.cost=geodesic travel.known=truth|"
  [real2d_learner_rollouts]="configs/real2d_train.yaml|configs/real2d_maps.yaml|travel.cost=geodesic travel.known=truth|train.rollout=learner"
  [paper3d_office_desk]="configs/paper3d_office_desk.yaml|configs/paper3d_office_desk.yaml|"
)
# The order of models/README.md.
shipped_order=(paper2d_parallel_lines paper2d_periphery_blocks paper2d_poisson_disks paper2d_block_world real2d
               real2d_learner_rollouts paper3d_office_desk)
