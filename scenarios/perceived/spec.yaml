# Plan on what the robot sees, execute in the true scene (issue 29): the paper's Fig. 7 problem
# (paper_2dof: reach a cucumber behind the stems) planned on a depth camera's cloud of the stems at
# four noise levels and four paddings, five noise seeds each, and every plan re-checked in the true
# scene. Two views: from the robot's side of the row ("front": it sees every stem's near face) and
# along the row ("side": the first stem hides the others).
#   harvestbench bench scenarios/perceived/spec.yaml --workers 2
name: perceived
families:
  - type: perceived
    base: paper_2dof
    name: paper_2dof-front
    cameras: [{eye: [0.1, -1.0, 0.4], target: [0.1, 0.55, 0.0], width_px: 240, height_px: 180}]
    noise_m: [0.0, 0.005, 0.01, 0.02]
    padding_m: [0.0, 0.005, 0.01, 0.02]
    noise_seeds: 5
  - type: perceived
    base: paper_2dof
    name: paper_2dof-side
    cameras: [{eye: [-1.5, 0.55, 0.3], target: [0.5, 0.55, 0.0], width_px: 240, height_px: 180}]
    noise_m: [0.0, 0.005, 0.01, 0.02]
    padding_m: [0.0, 0.005, 0.01, 0.02]
    noise_seeds: 5
planners: [astar, rrt_connect_native, rrt_connect]
runs: 3
time_limit_s: 5
