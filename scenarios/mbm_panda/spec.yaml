# MotionBenchMaker's Panda problems (Chamzas et al., RA-L 2022), all 700 (7 scenes x 100), as VAMP ships
# them (Apache-2.0: LICENSE-vamp.txt; README.md in this folder). Robot panda_mbm: the meshes on python-fcl,
# the spherized model on the fast backend. No padding, as MoveIt and VAMP plan them; every returned path is
# re-validated at 4x the resolution, and rrt_connect_native plans again (another seed) where a path grazes
# an obstacle between its checked states. For a quick run, lower each family's count (problems per scene).
#   harvestbench bench scenarios/mbm_panda/spec.yaml --workers 2
name: mbm_panda
families:
  - {type: moveit, dir: bookshelf_small_panda, robot: panda_mbm, padding_m: 0, count: 100}
  - {type: moveit, dir: bookshelf_tall_panda, robot: panda_mbm, padding_m: 0, count: 100}
  - {type: moveit, dir: bookshelf_thin_panda, robot: panda_mbm, padding_m: 0, count: 100}
  - {type: moveit, dir: box_panda, robot: panda_mbm, padding_m: 0, count: 100}
  - {type: moveit, dir: cage_panda, robot: panda_mbm, padding_m: 0, count: 100}
  - {type: moveit, dir: table_pick_panda, robot: panda_mbm, padding_m: 0, count: 100}
  - {type: moveit, dir: table_under_pick_panda, robot: panda_mbm, padding_m: 0, count: 100}
planners: [rrt_connect_native]
runs: 1
time_limit_s: 1.0
trajectory: false
