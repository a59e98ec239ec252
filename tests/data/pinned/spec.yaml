# The runs whose results `tests/test_results_pinned.py` pins (tests/data/pinned/rows.json): the
# default suite's scenarios with its reproducible planners, one seed, every post-planning stage on.
name: pinned
scenarios: [paper_2dof, paper_6dof, harvest_approach, harvest_retreat]
planners:
  - rrt_connect
  - bit_star
  - rrt_connect_native
  - {planner: rrt_connect, label: rrt_connect_smoothed, smooth: true}
  - {planner: rrt_connect_native, label: native_smoothed, smooth: true}
runs: 1
seed: 3
time_limit_s: 5.0
simplify_s: 0.5
