"""The physically sensible range of every input, in one place.

Values outside these ranges are refused by name before any geometry library, planner or allocation
sees them (`scenarios/README.md` and the README's "What harvestbench refuses" list them).
"""

import math

# ------------------------------------------------------------------ geometry [m, rad]
#: Smallest and largest dimension of a shape (box side, radius, length) [m]: the same in an input file
#: and in code (`Box`, `Sphere`, `Cylinder`, `Capsule`; the pipes of a generated 100 m row, grown by
#: padding, are just over 100 m).
MIN_SIZE_M, MAX_SIZE_M = 1e-4, 1000.0
#: Largest |x|, |y|, |z| of a position (an obstacle, a base pose, a fruit) [m].
MAX_COORDINATE_M = 1000.0
#: Largest |roll|, |pitch|, |yaw| of a pose [rad] (two turns).
MAX_ANGLE_RAD = 4 * math.pi
#: Largest obstacle padding and shortcut clearance [m].
MAX_PADDING_M = 0.5
#: The largest number of obstacles in one scene.
MAX_OBSTACLES = 10_000

# ------------------------------------------------------------------ robots
#: Largest |limit| of a revolute joint [rad] and of a prismatic joint [m].
MAX_REVOLUTE_LIMIT_RAD, MAX_PRISMATIC_LIMIT_M = 100.0, MAX_COORDINATE_M
#: Range of a joint's velocity [rad/s | m/s] and acceleration [rad/s^2 | m/s^2] limits.
MIN_VELOCITY, MAX_VELOCITY = 1e-3, 1e3
MIN_ACCELERATION, MAX_ACCELERATION = 1e-3, 1e5
#: The most degrees of freedom, and the most primitive collision shapes, a robot may have.
MAX_DOF, MAX_GEOMETRIES = 64, 256
#: The most vertices and triangles of one collision mesh (a link's; simplified meshes have thousands).
MAX_MESH_VERTICES, MAX_MESH_TRIANGLES = 200_000, 200_000
#: The most pieces a sphere fit cuts a mesh into (the Panda's links: 4,000-41,000): a larger mesh is cut
#: into coarser pieces (larger, still covering spheres) so that a fit's cost stays bounded (a mesh of
#: more triangles than this is not cut: one piece each).
MAX_FIT_PIECES = 60_000
#: The smallest fraction of the velocity and acceleration limits a trajectory may run at.
MIN_SPEED_SCALE = 0.01

# ------------------------------------------------------------------ motion checking
#: Range of the motion resolution's revolute step [rad] and prismatic step [m].
MIN_ANGLE_STEP_RAD, MAX_ANGLE_STEP_RAD = 1e-4, 0.2
MIN_DISTANCE_STEP_M, MAX_DISTANCE_STEP_M = 1e-5, 0.1
#: The most states one straight motion may be split into (a longer one is an error, not 1e8 steps).
MAX_MOTION_STEPS = 1_000_000
#: Re-validation may refine the resolution at most this much (so a resolution object may be that much
#: finer than what a scenario file may ask for).
MAX_REFINEMENT = 16.0

# ------------------------------------------------------------------ files
#: Largest YAML or URDF file [bytes].
MAX_FILE_BYTES = 10 * 2 ** 20
#: Deepest nesting of lists and mappings in a YAML file.
MAX_NESTING = 50
#: Most YAML nodes a file may expand to once its aliases are followed.
MAX_YAML_NODES = 1_000_000
#: Longest name (robot, scenario, obstacle, planner label) and longest free text [characters].
MAX_NAME_CHARS, MAX_TEXT_CHARS = 200, 20_000

# ------------------------------------------------------------------ benchmark
#: Most seeds per scenario x planner, trials per run and parallel workers.
MAX_RUNS, MAX_TRIALS, MAX_WORKERS = 10_000, 100_000, 256
#: Largest seed (OMPL takes seed + 1 as a 32-bit unsigned integer).
MAX_SEED = 2 ** 32 - 2
#: Longest planning budget of a trial, and of a simplification [s].
MAX_TIME_LIMIT_S = 86_400.0
#: Longest generated greenhouse row [m].
MAX_ROW_LENGTH_M = 100.0
#: Memory (address-space) limit of one trial process [MB]: its range and its default (a trial process
#: starts at about 0.7 GB of address space: the libraries it has loaded).
MIN_MEMORY_MB, MAX_MEMORY_MB, DEFAULT_MEMORY_MB = 1024, 2 ** 20, 8192


def _bound_text(x: float) -> str:
    """A range bound in a message: an integer one in full (4,294,967,294), others as %g."""
    return f"{int(x):,}" if float(x).is_integer() and abs(x) >= 1e4 else f"{x:g}"


def number_problem(value, low: float | None = None, high: float | None = None, *, positive: bool = False,
                   integer: bool = False, unit: str = "", whole_floats: bool = True) -> str:
    """What is wrong with `value` as a number in its range, '' where nothing is: the one check of every
    number, whether it comes from the Python API (`require`), a YAML field (`_fields.Fields`) or a
    planner option (`planners._options.Declared`). An `integer` may be a whole float (3.0, as YAML
    writes it) unless `whole_floats` is False (a count given as 2.0 is then refused)."""
    u = f" {unit}" if unit else ""
    kind = "an integer" if integer else "a number"
    if isinstance(value, bool) or not isinstance(value, (int, float)) or (
            integer and isinstance(value, float)
            and not (whole_floats and math.isfinite(value) and value.is_integer())):
        return f"expected {kind}"
    try:
        number = float(value)
    except OverflowError:  # an integer beyond any float
        return f"expected {kind}" + (f" of at most {high:g}{u}" if high is not None else "")
    if not math.isfinite(number):
        return "expected a finite number"
    out_of_range = (low is not None and number < low) or (high is not None and number > high)
    if positive and number <= 0:
        return "expected a positive number" + (f" of at most {_bound_text(high)}{u}" if high is not None else "")
    if out_of_range and low is not None and high is not None:
        return f"expected at least {_bound_text(low)}{u} and at most {_bound_text(high)}{u}"  # the whole range
    if out_of_range and low is not None:
        return f"expected at least {_bound_text(low)}{u}"
    if out_of_range:
        return f"expected at most {_bound_text(high)}{u}"
    return ""


def require(name: str, value, low: float | None = None, high: float | None = None, *, positive: bool = False,
            integer: bool = False, unit: str = "", error: type | None = None, whole_floats: bool = True) -> float:
    """`value` if it is a finite number (an integer when `integer`, returned as an int) within [low, high]
    (and > 0 when `positive`), else an `error` (`InputError` or a subclass) that names `name` and the
    range (`number_problem`). For arguments of the Python API."""
    from ._errors import InputError

    problem = number_problem(value, low, high, positive=positive, integer=integer, unit=unit,
                             whole_floats=whole_floats)
    if problem:
        raise (error or InputError)(f"{name}: {problem}, got {value!r}"[:200])
    return int(value) if integer else value
