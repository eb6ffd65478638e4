about: >
  Draws the pictures of docs/CONFIG.md ("floor_plan"): four generated floor plans at their default
  45 m x 45 m, 0.05 m grid, the same with SLAM-map artefacts, and the three shared SLAM maps
  (../shared/data/maps2d), at one scale each (`explore world draw`), into docs/worlds2d (--var pictures=DIR); a picture
  that is there is kept (delete it to draw it again).
out: out/worlds2d-pictures
vars:
  pictures: docs/worlds2d
runs:
  - name: floor_plans
    command: {argv: ["{bin}", world, draw, --set, world.generator=floor_plan, --count, "4", --out, "{pictures}/floor_plans.png"],
              creates: "{pictures}/floor_plans.png"}
  - name: floor_plans_slam
    command: {argv: ["{bin}", world, draw, --set, world.generator=floor_plan, --count, "4",
                     --set, world.floor_plan.wall_gap_probability=0.2, --set, world.floor_plan.wall_roughness_probability=0.1,
                     --set, world.floor_plan.door_streaks_max=8, --set, world.floor_plan.window_probability=0.3,
                     --out, "{pictures}/floor_plans_slam.png"],
              creates: "{pictures}/floor_plans_slam.png"}
  - name: shared_maps
    needs: ../shared/data/maps2d/intel.pgm
    command: {argv: ["{bin}", world, draw, --config, configs/real2d_maps.yaml, --out, "{pictures}/shared_maps.png"],
              creates: "{pictures}/shared_maps.png"}
