"""Time limits of the tests. No test outcome may depend on the machine's speed or load: a test that
needs a planner to solve gives it `GENEROUS_LIMIT_S`, far above what it needs (the planners stop at
their first solution, so the limit costs nothing where they are fast). BIT* on `panda_shelf` with the
python-fcl backend took 0.2 s median but 18 s at worst in 40 runs of one process on the 2-core machine;
a 5 s limit failed one CI run."""

GENEROUS_LIMIT_S = 300.0

#: seconds a fresh process took to import harvestbench and load its compiled kernels, measured by the
#: session fixture `conftest.compiled_kernels` before the first test (None: not measured yet)
measured_start_s: float | None = None


def subprocess_timeout_s(work_s: float = 60.0) -> float:
    """The bound of a test's subprocess [s]: 20 times a measured fresh start (import and kernels, under
    this session's load) plus `work_s` of its own work, and at least 120 s. It is a guard against a
    hang, never a performance check."""
    start = measured_start_s if measured_start_s is not None else 10.0
    return max(120.0, 20.0 * start + work_s)
