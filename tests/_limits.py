"""Time limits of the tests. No test outcome may depend on the machine's speed or load: a test that
needs a planner to solve gives it `GENEROUS_LIMIT_S`, far above what it needs (the planners stop at
their first solution, so the limit costs nothing where they are fast). BIT* on `panda_shelf` with the
python-fcl backend took 0.2 s median but 18 s at worst in 40 runs of one process on the 2-core machine;
a 5 s limit failed one CI run."""

GENEROUS_LIMIT_S = 300.0
