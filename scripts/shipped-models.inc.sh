# The shipped models of models/ and their presets, sourced by scripts/train-models.sh and
# scripts/models-subset.sh (one list for both).
# name -> "training config | test config | extra eval --set arguments (space separated)"
declare -A shipped_presets=(
  [paper2d_parallel_lines]="configs/paper2d_parallel_lines.yaml|configs/paper2d_parallel_lines.yaml|"
  [paper2d_periphery_blocks]="configs/paper2d_periphery_blocks.yaml|configs/paper2d_periphery_blocks.yaml|"
  [paper2d_poisson_disks]="configs/paper2d_poisson_disks.yaml|configs/paper2d_poisson_disks.yaml|"
  [paper2d_block_world]="configs/paper2d_block_world.yaml|configs/paper2d_block_world.yaml|"
  [real2d]="configs/real2d_train.yaml|configs/real2d_maps.yaml|travel.cost=geodesic"
  [paper3d_office_desk]="configs/paper3d_office_desk.yaml|configs/paper3d_office_desk.yaml|"
)
# The order of models/README.md.
shipped_order=(paper2d_parallel_lines paper2d_periphery_blocks paper2d_poisson_disks paper2d_block_world real2d
               paper3d_office_desk)
