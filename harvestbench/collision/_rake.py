"""The C block kernel of sphere-model robots (`_rake.c`): its world layout, the library and its calls.

`SPHERE_WORLD` is the one table of the layout the C kernel reads: `pack_sphere_world` writes it (the
offsets of the fields first, so that the C side only names the fields in the table's order) and
`unpack_sphere_world` reads it back (tested: a round trip gives every array back).

The library is built with the package (a C extension without Python API, `_rake_c*.so`); numba code
calls it by symbol name (`hb_motion`, `hb_states`), so that compiled planners keep their disk cache.
Where the library is missing (a build without a compiler), the symbols are bound to stubs that
answer -1 and the callers use the numba block kernel (`_block`), with the same verdicts.
"""

from __future__ import annotations

import ctypes
import importlib.machinery
import logging
from pathlib import Path

import numpy as np
from llvmlite import binding
from numba import cfunc, njit, types

log = logging.getLogger(__name__)

#: (name, array: 'F' float64 / 'I' int64): the fields in the order of `enum field` in `_rake.c`
SPHERE_WORLD = (
    ("lower", "F"), ("upper", "F"), ("placements", "F"), ("axes", "F"), ("base", "F"), ("q_scale", "F"),
    ("q_offset", "F"), ("g_center", "F"), ("g_radius", "F"), ("m_center", "F"), ("m_radius", "F"), ("s_dims", "F"),
    ("s_pose", "F"), ("s_lo", "F"), ("s_hi", "F"), ("s_mid", "F"), ("s_half", "F"), ("field", "F"),
    ("field_d", "F"), ("group_field", "F"), ("group_field_d", "F"), ("near_grid", "F"),
    ("parents", "I"), ("kinds", "I"), ("qidx", "I"), ("g_joint", "I"), ("group_start", "I"), ("m_joint", "I"),
    ("s_kind", "I"), ("pairs", "I"), ("field_dims", "I"), ("group_field_dims", "I"), ("near_grid_dims", "I"),
    ("near_start", "I"), ("near_items", "I"),
)
#: `LAYOUT_VERSION` of `_rake.c`: a library built from another layout is not used
LAYOUT_VERSION = 5
#: statics above which the C world has distance fields and a near grid (at most this many, the kernel
#: culls every static a vector at a time)
FIELD_STATICS = 64
#: the spheres' distance field: cells of at least this edge [m], at most this many (float32: 16 MiB);
#: the groups' field has cells `GROUP_FIELD_CELLS` times as large
FIELD_MIN_CELL_M = 0.008
MAX_FIELD_CELLS = 1 << 22
GROUP_FIELD_CELLS = 3.0
#: [m] the statics' boxes widened by this in the kernel's culling tests: any sphere the exact test could
#: find in contact passes the culls whatever their rounding (about 1e-15 m here)
CULL_MARGIN_M = 1e-9
#: the sizes after the offsets, in the order of `enum size` in `_rake.c`
SIZES = ("dof", "joints", "groups", "spheres", "statics", "pairs")
#: the most joints of a configuration the C kernel holds on its stack
MAX_C_DOF = 64


def by_axis(corners: np.ndarray, pad: float) -> np.ndarray:
    """The statics' box corners (S x 3) axis by axis, each axis padded with `pad` to a multiple of 8
    statics (3 x S8): the kernel tests a vector of statics at once, and a padded one meets nothing."""
    padded = np.full((3, -(-len(corners) // 8) * 8), pad)
    padded[:, :len(corners)] = np.asarray(corners, dtype=float).reshape(-1, 3).T
    return padded


def distance_field(lo: np.ndarray, hi: np.ndarray, reach: float, cell_m: float) -> tuple[np.ndarray, np.ndarray]:
    """The layout of a distance field of statics with boxes lo, hi (S, 3) for spheres of radius at most
    `reach` [m]: (field (6,) = origin xyz, cell edge h, half the cell's diagonal, cap [m]; cells per
    axis (3,)). The cap is `reach` + a cell's diagonal + 1 mm, so that a sphere centred anywhere in a
    cell whose value is the cap (no static nearer) is free; the grid spans the boxes grown by the cap
    and a cell. Cells are `cell_m`, coarser where there would be more than `MAX_FIELD_CELLS`. The values
    are filled by the library (`hb_fill_field`): each cell only by the statics within the cap, so a small
    cap (the spheres' radius, not the groups') is what keeps the fill fast."""
    h = cell_m
    while True:
        half_diagonal = h * np.sqrt(3.0) / 2
        cap = reach + 2 * half_diagonal + 1e-3
        origin, top = lo.min(axis=0) - cap - h, hi.max(axis=0) + cap + h
        dims = np.maximum(np.ceil((top - origin) / h).astype(np.int64), 1)
        if np.prod(dims) <= MAX_FIELD_CELLS:
            if h > cell_m:
                log.info("distance field of %d statics over %.1f x %.1f x %.1f m: cells of %.1f mm, not %.1f (at most "
                         "%d cells; a wider band goes to the exact tests)", len(lo), *(top - origin), 1000 * h,
                         1000 * cell_m, MAX_FIELD_CELLS)
            return np.array([*origin, h, half_diagonal, cap]), dims
        h *= 1.1


def sphere_world_fields(arrays: dict) -> dict[str, np.ndarray]:
    """The C kernel's fields from a fast world's arrays (`_fast.FastWorld.arrays`, a sphere world); a
    world of more than `FIELD_STATICS` statics gets the layout of two distance fields (`distance_field`:
    the spheres', the groups'; zeros, filled by `SphereWorldC`) and a near grid (`_fast.static_grid` for
    the largest sphere)."""
    from ._fast import static_grid

    lo, hi = arrays["s_lo"], arrays["s_hi"]
    none = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0]), np.zeros(3, dtype=np.int64), np.zeros(0)
    fields = {}
    if len(lo) > FIELD_STATICS:
        radius = float(arrays["m_dims"][:, 0].max())
        for name, reach, cell in (("field", radius, FIELD_MIN_CELL_M),
                                  ("group_field", float(arrays["g_radius"].max()), GROUP_FIELD_CELLS * FIELD_MIN_CELL_M)):
            layout, dims = distance_field(lo, hi, reach, cell)
            # float32 values, two to a float64
            fields.update({name: layout, f"{name}_dims": dims, f"{name}_d": np.zeros(-(-int(np.prod(dims)) // 2))})
        near = static_grid(lo, hi, radius)
    else:
        for name in ("field", "group_field"):
            fields.update({name: none[0], f"{name}_dims": none[1], f"{name}_d": none[2]})
        near = np.array([0.0, 0.0, 0.0, 1.0]), np.zeros(3, dtype=np.int64), np.zeros(1, dtype=np.int64), \
            np.zeros(0, dtype=np.int64)
    return {
        "lower": arrays["lower"], "upper": arrays["upper"], "placements": arrays["placements"], "axes": arrays["axes"],
        "base": arrays["base"], "q_scale": arrays["q_scale"], "q_offset": arrays["q_offset"],
        "g_center": arrays["g_center"], "g_radius": arrays["g_radius"], "m_center": arrays["m_local"][:, :, 3],
        "m_radius": arrays["m_dims"][:, 0], "s_dims": arrays["s_dims"], "s_pose": arrays["s_pose"],
        "s_lo": by_axis(arrays["s_lo"] - CULL_MARGIN_M, np.inf),
        "s_hi": by_axis(arrays["s_hi"] + CULL_MARGIN_M, -np.inf),
        "s_mid": (arrays["s_lo"] + arrays["s_hi"]) / 2, "s_half": (arrays["s_hi"] - arrays["s_lo"]) / 2 + CULL_MARGIN_M,
        "parents": arrays["parents"], "kinds": arrays["kinds"], "qidx": arrays["qidx"],
        "g_joint": arrays["g_joint"], "group_start": arrays["group_start"], "m_joint": arrays["m_joint"],
        "s_kind": arrays["s_kind"], "pairs": arrays["pairs"], **fields, "near_grid": near[0], "near_grid_dims": near[1],
        "near_start": near[2], "near_items": near[3],
    }


def pack_fields(table, arrays: dict, sizes: list[int], sizes_first: bool) -> tuple[np.ndarray, np.ndarray]:
    """(F float64, I int64) of the fields of `table` ((name, 'F' | 'I', ...) in order) from `arrays`:
    F holds the float fields one after the other, I a header of each field's offset (into F or I) and
    the `sizes` (before the offsets where `sizes_first`), then the int fields. The packing of both
    compiled worlds (this module's C world, `_fast.pack_world`'s numba world)."""
    header = len(table) + len(sizes)
    offsets, parts, at = [], {"F": [], "I": []}, {"F": 0, "I": header}
    for name, kind, *_ in table:
        flat = np.ascontiguousarray(arrays[name], dtype=float if kind == "F" else np.int64).ravel()
        offsets.append(at[kind])
        parts[kind].append(flat)
        at[kind] += flat.size
    head = sizes + offsets if sizes_first else offsets + sizes
    I = np.concatenate([np.array(head, dtype=np.int64)] + parts["I"])
    F = np.concatenate(parts["F"]) if parts["F"] else np.zeros(0)
    return np.ascontiguousarray(F), np.ascontiguousarray(I)


def pack_sphere_world(fields: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """(F float64, I int64) in the layout of `SPHERE_WORLD`: I begins with each field's offset (into F
    or I), then `SIZES`, then the int fields; F holds the float fields."""
    sizes = [len(fields["lower"]), len(fields["parents"]), len(fields["group_start"]) - 1, len(fields["m_joint"]),
             len(fields["s_kind"]), len(fields["pairs"])]
    return pack_fields(SPHERE_WORLD, fields, sizes, sizes_first=False)


def unpack_sphere_world(F: np.ndarray, I: np.ndarray) -> tuple[dict[str, np.ndarray], dict[str, int]]:
    """The packed sphere world back: ({field: its values, flattened}, {size name: value})."""
    n = len(SPHERE_WORLD)
    fields: dict[str, np.ndarray] = {}
    for kind, flat in (("F", F), ("I", I)):
        mine = [(int(I[k]), name) for k, (name, k_kind) in enumerate(SPHERE_WORLD) if k_kind == kind]
        for (start, name), following in zip(mine, mine[1:] + [(len(flat), "")]):
            fields[name] = flat[start:following[0]].copy()
    return fields, {name: int(I[n + k]) for k, name in enumerate(SIZES)}


# --------------------------------------------------------------------------- the library
def _library_path() -> Path | None:
    here = Path(__file__).parent
    for suffix in importlib.machinery.EXTENSION_SUFFIXES:
        path = here / f"_rake_c{suffix}"
        if path.is_file():
            return path
    return None


_MOTION_SIG = types.int64(types.uintp, types.uintp, types.uintp, types.uintp, types.uintp, types.int64, types.uintp,
                          types.uintp)
_STATES_SIG = types.int64(types.uintp, types.uintp, types.uintp, types.int64, types.uintp, types.uintp)
_WORK_SIG = types.int64(types.uintp)


@cfunc(_MOTION_SIG, cache=False)
def _motion_stub(F, I, a, b, step, skip_end, counts, work):
    return -1


@cfunc(_STATES_SIG, cache=False)
def _states_stub(F, I, Q, n, out, work):
    return -1


@cfunc(_WORK_SIG, cache=False)
def _work_stub(I):
    return -1


def _bind() -> ctypes.CDLL | None:
    """Make the symbols hb_motion, hb_states and hb_work_size resolvable by numba: the library's, or
    the stubs' (answering -1) where it cannot be loaded."""
    path = _library_path()
    library = None
    if path is not None:
        try:
            library = ctypes.CDLL(str(path))
            library.hb_layout_version.restype = ctypes.c_int64
            found = int(library.hb_layout_version())
            if found != LAYOUT_VERSION:
                log.warning("the C block kernel %s was built for layout %d, this code reads layout %d (rebuild it: "
                            "pip install -e .): the numba block kernel is used", path, found, LAYOUT_VERSION)
                library = None
            else:
                binding.load_library_permanently(str(path))
        except (OSError, AttributeError) as exc:
            log.warning("the C block kernel %s cannot be loaded (%s): the numba block kernel is used", path, exc)
            library = None
    if library is None:
        log.info("no C block kernel: sphere-model robots use the numba block kernel")
        binding.add_symbol("hb_motion", _motion_stub.address)
        binding.add_symbol("hb_states", _states_stub.address)
        binding.add_symbol("hb_work_size", _work_stub.address)
        return None
    for name in ("hb_motion", "hb_states", "hb_work_size"):
        binding.add_symbol(name, ctypes.cast(getattr(library, name), ctypes.c_void_p).value)
    vp = ctypes.c_void_p  # the entry points Python calls itself (`SphereWorldC.path`, the variant's choice)
    library.hb_motion_steps.argtypes = [vp, vp, vp, vp, ctypes.c_int64, ctypes.c_int64, vp, vp]
    library.hb_motion_steps.restype = ctypes.c_int64
    library.hb_use_lanes.argtypes = [ctypes.c_int64]
    library.hb_use_lanes.restype = ctypes.c_int64
    library.hb_vector_lanes.restype = ctypes.c_int64
    library.hb_fill_field.argtypes = [vp, vp]
    library.hb_fill_field.restype = ctypes.c_int64
    library.hb_use_lanes(0)  # the widest variant this machine runs (its constructor does so too, where it runs)
    return library


LIBRARY = _bind()
#: whether the C kernel is in use
AVAILABLE = LIBRARY is not None



def vector_lanes() -> int:
    """The lanes of one vector in the C kernel's variant in use (8: AVX-512, 4: AVX2, 2: any other
    machine; 0 without the library). Every variant gives the same verdicts."""
    return int(LIBRARY.hb_vector_lanes()) if LIBRARY is not None else 0


def use_vector_lanes(lanes: int) -> int:
    """Use the C kernel's variant of `lanes` lanes (8, 4 or 2) where this machine runs it, else the
    widest it runs (0: the widest, as when the library loads); returns the lanes now in use (0 without
    the library). For tests and measurements that compare the variants: not while another thread
    checks states."""
    return int(LIBRARY.hb_use_lanes(int(lanes))) if LIBRARY is not None else 0


hb_motion = types.ExternalFunction("hb_motion", _MOTION_SIG)
hb_states = types.ExternalFunction("hb_states", _STATES_SIG)
hb_work_size = types.ExternalFunction("hb_work_size", _WORK_SIG)


@njit(cache=True)
def work_size(I):
    """Doubles of work array the C kernel needs for the world I (-1 without the library)."""
    return hb_work_size(I.ctypes.data)


@njit(cache=True)
def motion_c(F, I, a, b, step, skip_end, counts, work):
    """`_rake.c`'s hb_motion: 1 valid, 0 invalid, -1 without the library (counts (2+,) int64 added to)."""
    return hb_motion(F.ctypes.data, I.ctypes.data, a.ctypes.data, b.ctypes.data, step.ctypes.data, skip_end,
                     counts.ctypes.data, work.ctypes.data)


@njit(cache=True)
def states_c(F, I, Q, out, work):
    """`_rake.c`'s hb_states: validity of Q (N, dof) into out (N,) uint8; the count of valid states, -1
    without the library."""
    return hb_states(F.ctypes.data, I.ctypes.data, Q.ctypes.data, Q.shape[0], out.ctypes.data, work.ctypes.data)


@njit(cache=True)
def motions_c(F, I, A, B, step, counts, work):
    """`motion_c` for each motion A[k] -> B[k] (A, B (N, dof), C-contiguous float64: the rows are
    passed by address) in one compiled loop: how many are valid (counts (2+,) int64 added to; -1
    without the library)."""
    valid = 0
    for k in range(A.shape[0]):
        v = motion_c(F, I, A[k], B[k], step, 0, counts, work)
        if v < 0:
            return -1
        valid += v
    return valid


class SphereWorldC:
    """The C kernel's packed world of one fast world; `work` is the size of work array a call needs
    (each call or thread takes its own: `np.empty_like(work)`)."""

    def __init__(self, arrays: dict):
        self.F, self.I = pack_sphere_world(sphere_world_fields(arrays))
        if LIBRARY is not None:
            LIBRARY.hb_fill_field(self.F.ctypes.data, self.I.ctypes.data)
        size = int(work_size(self.I))
        #: whether the library is there (else the calls answer -1 and callers use the numba block kernel)
        self.available = size >= 0
        self.work = np.zeros(max(size, 1))

    def states(self, Q: np.ndarray) -> np.ndarray:
        """Validity (N,) bool of Q (N, dof)."""
        Q = np.ascontiguousarray(Q, dtype=float)
        out = np.zeros(len(Q), dtype=np.uint8)
        states_c(self.F, self.I, Q, out, np.empty_like(self.work))
        return out.astype(bool)

    def path(self, path: np.ndarray, steps: np.ndarray) -> tuple[int, int]:
        """`_kernels.check_path`'s answer for path (N, dof) with steps[k] steps on segment k, by blocks:
        (-1 if valid, -2 for an invalid first state, else the first invalid segment; states evaluated)."""
        path = np.ascontiguousarray(path, dtype=float)
        if not self.states(path[:1])[0]:
            return -2, 1
        counts = np.zeros(2, dtype=np.int64)
        motion = LIBRARY.hb_motion_steps
        work = np.empty_like(self.work)  # each call its own: a context may be used from several threads
        F, I, w, c = self.F.ctypes.data, self.I.ctypes.data, work.ctypes.data, counts.ctypes.data
        for k in range(len(path) - 1):
            if motion(F, I, path[k].ctypes.data, path[k + 1].ctypes.data, int(steps[k]), 0, c, w) != 1:
                return k, 1 + int(counts[0])
        return -1, 1 + int(counts[0])

    def motion(self, a: np.ndarray, b: np.ndarray, step: np.ndarray, skip_end: bool = False) -> tuple[bool, int]:
        """(valid, states evaluated) of the motion a -> b at joint steps `step`."""
        counts = np.zeros(2, dtype=np.int64)
        valid = motion_c(self.F, self.I, np.ascontiguousarray(a, dtype=float), np.ascontiguousarray(b, dtype=float),
                         np.ascontiguousarray(step, dtype=float), int(skip_end), counts, np.empty_like(self.work))
        return bool(valid == 1), int(counts[0])
