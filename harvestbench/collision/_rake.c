/* The block kernel of sphere-model robots in C, as VAMP's "rake": a motion's states in blocks of LANES, each
 * block checked one vector of lanes (2, 4 or 8 configurations) at a time.
 *
 * Same verdicts as the numba kernels (`_kernels.validity_into`, `_block.block_validity`) for worlds
 * whose moving shapes are all spheres (`_block.sphere_world`): joint limits, each link's spheres
 * against the static boxes, spheres, capsules and cylinders (all of them culled a vector at a time, or,
 * in a world with a distance field (`_rake.FIELD_STATICS`: a scene of many statics, as a point cloud's
 * boxes), decided by the field where its bounds decide and otherwise against the statics its near grid
 * lists for the sphere's cell), and the checked pairs of links. The kernel itself is `_rake_body.h`, compiled here once per instruction set with vectors of that set's
 * width (AVX-512: 8 lanes, AVX2: 4, otherwise 2); the variant is chosen once when the library loads
 * (`hb_vector_lanes` says which).
 *
 * Exactness: float64 throughout, no fast-math; contraction into FMA is off so that the arithmetic is
 * the numba kernels' (sums and products in the same order); sine and cosine come from a polynomial
 * (`sincos_lanes`, within 2e-16 of libm on the joints' ranges), so a state within about 1e-15 m of
 * touching may be judged otherwise than by the numba kernels (the tests compare 100,000 states per
 * scene, state for state).
 *
 * The world arrives as one float64 array F and one int64 array I, laid out by
 * `_rake.pack_sphere_world` (`SPHERE_WORLD` there is the one table of the layout): I[0:NFIELDS] are
 * the offsets of the fields in the order of `enum field`, then the sizes.
 */

#include <math.h>
#include <stdint.h>

#ifdef __FAST_MATH__
#error "_rake.c must not be built with -ffast-math: the joint-limit test relies on NaN comparisons"
#endif

#define LANES 8
/* bump with every change of the layout (enum field, enum size) or of the functions' signatures;
 * `_rake.LAYOUT_VERSION` must match, else the library is not used */
#define LAYOUT_VERSION 5

enum field {
    /* float fields (offsets into F) */
    F_LOWER, F_UPPER, F_PLACEMENTS, F_AXES, F_BASE, F_Q_SCALE, F_Q_OFFSET, F_G_CENTER, F_G_RADIUS, F_M_CENTER,
    F_M_RADIUS, F_S_DIMS, F_S_POSE, F_S_LO, F_S_HI, F_S_MID, F_S_HALF, F_FIELD, F_FIELD_D, F_GROUP_FIELD, F_GROUP_FIELD_D,
    F_NEAR_GRID,
    /* int fields (offsets into I) */
    I_PARENTS, I_KINDS, I_QIDX, I_G_JOINT, I_GROUP_START, I_M_JOINT, I_S_KIND, I_PAIRS, I_FIELD_DIMS,
    I_GROUP_FIELD_DIMS, I_NEAR_GRID_DIMS, I_NEAR_START, I_NEAR_ITEMS,
    NFIELDS
};
enum size { S_DOF = NFIELDS, S_JOINTS, S_GROUPS, S_SPHERES, S_STATICS, S_PAIRS, NHEADER };

enum { BOX = 0, SPHERE = 1, CAPSULE = 2, CYLINDER = 3 };
enum { REVOLUTE = 1, PRISMATIC = 2 };

/* [m] the margin of the distance field's decisions: far above its float32 rounding (about 1e-8 m at its
 * cap) and the kernel's own (about 1e-15 m), so that a decision by the field is the exact tests' */
#define FIELD_EPS 1e-6

/* the most joints of a configuration (`_rake.MAX_C_DOF`) */
#define MAX_DOF 64
#define INLINE static inline __attribute__((always_inline))

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define X86_VARIANTS 1
#endif
#if defined(__x86_64__) || defined(__SSE2__)
#include <immintrin.h>
#endif

/* A distance field (`_rake.distance_field`): at = origin xyz, cell edge h, half its diagonal, cap [m];
 * cell (i, j, k) (index (i * dims[1] + j) * dims[2] + k) holds, as float32, the distance from its centre
 * to the nearest static (0 inside one), or the cap where none is nearer; dims[0] == 0: none. */
typedef struct {
    const double *at;
    float *d;  /* written only by hb_fill_field */
    const int64_t *dims;
} Field;

typedef struct {
    int64_t dof, J, G, M, S, P;
    int64_t S8;  /* S rounded up to a multiple of 8: the row length of s_lo and s_hi (3 x S8, axis by axis) */
    const double *lower, *upper, *placements, *axes, *base, *q_scale, *q_offset, *g_center, *g_radius, *m_center,
        *m_radius, *s_dims, *s_pose, *s_lo, *s_hi, *s_mid, *s_half;
    /* the distance fields for the spheres and for the groups' bounding spheres (`Field`) */
    Field field, group_field;
    /* the near grid (`_fast.static_grid` for the largest sphere): origin xyz, cell edge; each cell's statics */
    const double *near_grid;
    const int64_t *parents, *kinds, *qidx, *g_joint, *group_start, *m_joint, *s_kind, *pairs;
    const int64_t *near_grid_dims, *near_start, *near_items;
} World;

static void unpack(const double *F, const int64_t *I, World *w) {
    w->dof = I[S_DOF]; w->J = I[S_JOINTS]; w->G = I[S_GROUPS]; w->M = I[S_SPHERES]; w->S = I[S_STATICS];
    w->P = I[S_PAIRS];
    w->S8 = (w->S + 7) / 8 * 8;
    w->lower = F + I[F_LOWER]; w->upper = F + I[F_UPPER]; w->placements = F + I[F_PLACEMENTS];
    w->axes = F + I[F_AXES]; w->base = F + I[F_BASE]; w->q_scale = F + I[F_Q_SCALE]; w->q_offset = F + I[F_Q_OFFSET];
    w->g_center = F + I[F_G_CENTER]; w->g_radius = F + I[F_G_RADIUS]; w->m_center = F + I[F_M_CENTER];
    w->m_radius = F + I[F_M_RADIUS]; w->s_dims = F + I[F_S_DIMS]; w->s_pose = F + I[F_S_POSE];
    w->s_lo = F + I[F_S_LO]; w->s_hi = F + I[F_S_HI]; w->s_mid = F + I[F_S_MID];
    w->s_half = F + I[F_S_HALF]; w->near_grid = F + I[F_NEAR_GRID];
    w->field = (Field){F + I[F_FIELD], (float *)(F + I[F_FIELD_D]), I + I[I_FIELD_DIMS]};
    w->group_field = (Field){F + I[F_GROUP_FIELD], (float *)(F + I[F_GROUP_FIELD_D]), I + I[I_GROUP_FIELD_DIMS]};
    w->parents = I + I[I_PARENTS]; w->kinds = I + I[I_KINDS]; w->qidx = I + I[I_QIDX]; w->g_joint = I + I[I_G_JOINT];
    w->group_start = I + I[I_GROUP_START]; w->m_joint = I + I[I_M_JOINT]; w->s_kind = I + I[I_S_KIND];
    w->pairs = I + I[I_PAIRS]; w->near_grid_dims = I + I[I_NEAR_GRID_DIMS];
    w->near_start = I + I[I_NEAR_START]; w->near_items = I + I[I_NEAR_ITEMS];
}

/* the distance [m] from the point p (world) to static s (0 inside it): the quantity whose comparison
 * with a sphere's radius is `sphere_touches_static`'s test, for every kind */
static double static_distance(const World *w, int64_t s, const double *p) {
    const double *P = w->s_pose + 12 * s, *D = w->s_dims + 3 * s;
    const double dx = p[0] - P[3], dy = p[1] - P[7], dz = p[2] - P[11];
    const double x = dx * P[0] + dy * P[4] + dz * P[8];
    const double y = dx * P[1] + dy * P[5] + dz * P[9];
    const double z = dx * P[2] + dy * P[6] + dz * P[10];
    double d;
    switch (w->s_kind[s]) {
    case BOX: {
        const double ex = fmax(fabs(x) - D[0], 0.0), ey = fmax(fabs(y) - D[1], 0.0), ez = fmax(fabs(z) - D[2], 0.0);
        d = sqrt(ex * ex + ey * ey + ez * ez);
        break;
    }
    case SPHERE: d = sqrt(x * x + y * y + z * z) - D[0]; break;
    case CAPSULE: {
        const double ez = fmax(fabs(z) - D[1], 0.0);
        d = sqrt(x * x + y * y + ez * ez) - D[0];
        break;
    }
    default: {
        const double er = fmax(sqrt(x * x + y * y) - D[0], 0.0), ez = fmax(fabs(z) - D[1], 0.0);
        d = sqrt(er * er + ez * ez);
    }
    }
    return d > 0.0 ? d : 0.0;
}

/* Fill the field f of world w: each cell centre's distance to the nearest static, the cap where none is
 * within it. Each static visits the cells within the cap of its box (s_mid, s_half); an axis-aligned
 * box's distance is separable (per-axis excesses, summed in squares). */
static void fill_field(const World *w, const Field *f) {
    const int64_t dims[3] = {f->dims[0], f->dims[1], f->dims[2]};
    const double h = f->at[3], cap = f->at[5];
    const int64_t cells = dims[0] * dims[1] * dims[2];
    for (int64_t c = 0; c < cells; c++) f->d[c] = (float)cap;
    for (int64_t s = 0; s < w->S; s++) {
        int64_t first[3], last[3];
        for (int i = 0; i < 3; i++) {
            const double lo = w->s_mid[3 * s + i] - w->s_half[3 * s + i] - cap;
            const double hi = w->s_mid[3 * s + i] + w->s_half[3 * s + i] + cap;
            first[i] = (int64_t)floor((lo - f->at[i]) / h - 0.5);
            last[i] = (int64_t)ceil((hi - f->at[i]) / h - 0.5);
            if (first[i] < 0) first[i] = 0;
            if (last[i] > dims[i] - 1) last[i] = dims[i] - 1;
        }
        const double *P = w->s_pose + 12 * s;
        const int aligned = w->s_kind[s] == BOX && P[0] == 1.0 && P[5] == 1.0 && P[10] == 1.0 && P[1] == 0.0
                            && P[2] == 0.0 && P[4] == 0.0 && P[6] == 0.0 && P[8] == 0.0 && P[9] == 0.0;
        if (aligned) {
            const double *D = w->s_dims + 3 * s;
            for (int64_t i = first[0]; i <= last[0]; i++) {
                const double ex = fmax(fabs(f->at[0] + ((double)i + 0.5) * h - P[3]) - D[0], 0.0);
                for (int64_t j = first[1]; j <= last[1]; j++) {
                    const double ey = fmax(fabs(f->at[1] + ((double)j + 0.5) * h - P[7]) - D[1], 0.0);
                    const double exy = ex * ex + ey * ey;
                    if (exy >= cap * cap) continue;
                    float *row = f->d + (i * dims[1] + j) * dims[2];
                    for (int64_t k = first[2]; k <= last[2]; k++) {
                        const double ez = fmax(fabs(f->at[2] + ((double)k + 0.5) * h - P[11]) - D[2], 0.0);
                        const double d2 = exy + ez * ez, now = (double)row[k];
                        if (d2 < now * now) row[k] = (float)sqrt(d2);
                    }
                }
            }
            continue;
        }
        double p[3];
        for (int64_t i = first[0]; i <= last[0]; i++) {
            p[0] = f->at[0] + ((double)i + 0.5) * h;
            for (int64_t j = first[1]; j <= last[1]; j++) {
                p[1] = f->at[1] + ((double)j + 0.5) * h;
                float *row = f->d + (i * dims[1] + j) * dims[2];
                for (int64_t k = first[2]; k <= last[2]; k++) {
                    p[2] = f->at[2] + ((double)k + 0.5) * h;
                    const double d = static_distance(w, s, p);
                    if (d < (double)row[k]) row[k] = (float)d;
                }
            }
        }
    }
}

/* Fill the world's distance fields (F's field_d and group_field_d, written in place). Returns 0, -1
 * where the world has none. */
int64_t hb_fill_field(double *F, const int64_t *I) {
    World w;
    unpack(F, I, &w);
    if (w.field.dims[0] <= 0 || w.group_field.dims[0] <= 0) return -1;
    fill_field(&w, &w.field);
    fill_field(&w, &w.group_field);
    return 0;
}

/* the work array's vectors, aligned to the widest vector */
static inline double *aligned_work(double *work) {
    return (double *)(((uintptr_t)work + 8 * sizeof(double) - 1) & ~(uintptr_t)(8 * sizeof(double) - 1));
}

#define CAT_(a, b) a##_##b
#define CAT(a, b) CAT_(a, b)
#define K(name) CAT(name, VW)

#define VW 2
#include "_rake_body.h"
#undef VW

#ifdef X86_VARIANTS
#pragma GCC push_options
#pragma GCC target("avx2")
#define VW 4
#include "_rake_body.h"
#undef VW
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw")
#define VW 8
#include "_rake_body.h"
#undef VW
#pragma GCC pop_options
#endif

/* the variant in use: chosen once, when the library loads */
static int64_t (*states_impl)(const World *, const double *, int64_t, unsigned char *, double *) = states_2;
static int64_t (*interpolated_impl)(const World *, const double *, const double *, const double *, int64_t,
                                    double *) = interpolated_valid_2;
static int64_t lanes_impl = 2;

/* Use the variant of `lanes` lanes (8, 4 or 2) where this machine runs it, else the widest it runs
 * (lanes <= 0: the widest); returns the lanes of the variant now in use. Not thread-safe: called when
 * the library loads, and by tests that compare the variants. */
static int64_t use_lanes(int64_t lanes) {
    int64_t widest = 2;
#ifdef X86_VARIANTS
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl")
        && __builtin_cpu_supports("avx512bw"))
        widest = 8;
    else if (__builtin_cpu_supports("avx2"))
        widest = 4;
#endif
    const int64_t chosen = lanes <= 0 || lanes > widest ? widest : lanes >= 8 ? 8 : lanes >= 4 ? 4 : 2;
    states_impl = states_2; interpolated_impl = interpolated_valid_2;
#ifdef X86_VARIANTS
    if (chosen == 8) { states_impl = states_8; interpolated_impl = interpolated_valid_8; }
    if (chosen == 4) { states_impl = states_4; interpolated_impl = interpolated_valid_4; }
#endif
    lanes_impl = chosen;
    return chosen;
}

int64_t hb_use_lanes(int64_t lanes) { return use_lanes(lanes); }

/* (the library's own use_lanes, not a global symbol that another loaded copy of it would answer) */
__attribute__((constructor)) static void choose_variant(void) { use_lanes(0); }

/* the lanes of one vector in the variant in use (8: AVX-512, 4: AVX2, 2: the rest) */
int64_t hb_vector_lanes(void) { return lanes_impl; }

/* doubles of work array a call needs */
int64_t hb_work_size(const int64_t *I) {
    return 8 + (I[S_JOINTS] * 12 + I[S_GROUPS] * 3 + I[S_SPHERES] * 3) * 8 + (I[S_GROUPS] + 7) / 8 + 1
           + 2 * I[S_SPHERES] + 1 + (I[S_STATICS] + 63) / 64 + I[S_STATICS] + 1;
}

/* validity of the n states Q (n x dof) into out; the count of valid ones */
int64_t hb_states(const double *F, const int64_t *I, const double *Q, int64_t n, unsigned char *out, double *work) {
    World w;
    unpack(F, I, &w);
    return states_impl(&w, Q, n, out, work);
}

/* Whether the n-step motion a -> b is valid: its states i / n for i = 1..n (without n when skip_end)
 * dealt into LANES stripes from the end backward, block k checking the k-th state of every stripe, to
 * the first block with a contact (the order of `_block.motion_valid_block`; within a block, to its
 * first contact). counts[0] += states evaluated (whole blocks), counts[1] += 1. */
static int64_t motion_steps(const double *F, const int64_t *I, const double *a, const double *b, int64_t n,
                            int64_t skip_end, int64_t *counts, double *work) {
    World w;
    unpack(F, I, &w);
    const int64_t m = skip_end ? n - 1 : n;
    counts[1] += 1;
    if (m <= 0) return 1;
    const int64_t stride = (m + LANES - 1) / LANES;
    double t[LANES];
    for (int64_t k = 0; k < stride; k++) {
        int64_t lanes = 0;
        for (int64_t l = 0; l < LANES; l++) {
            const int64_t p = l * stride + k;
            if (p >= m) break;
            t[lanes++] = (double)(m - p) / (double)n;
        }
        counts[0] += lanes;
        if (!interpolated_impl(&w, a, b, t, lanes, work)) return 0;
    }
    return 1;
}

int64_t hb_motion_steps(const double *F, const int64_t *I, const double *a, const double *b, int64_t n,
                        int64_t skip_end, int64_t *counts, double *work) {
    return motion_steps(F, I, a, b, n, skip_end, counts, work);
}

/* The motion a -> b at joint steps `step`: n = max(1, ceil(max_i |b_i - a_i| / step_i - 1e-9)) steps
 * (`_kernels.motion_steps`), checked as hb_motion_steps. */
int64_t hb_motion(const double *F, const int64_t *I, const double *a, const double *b, const double *step,
                  int64_t skip_end, int64_t *counts, double *work) {
    const int64_t dof = I[S_DOF];
    double ratio = 0.0;
    for (int64_t i = 0; i < dof; i++) {
        double r = fabs(b[i] - a[i]) / step[i];
        if (r > ratio) ratio = r;
    }
    int64_t n = (int64_t)ceil(ratio - 1e-9);
    if (n < 1) n = 1;
    return motion_steps(F, I, a, b, n, skip_end, counts, work);
}

/* the layout this library reads (`_rake.LAYOUT_VERSION`) */
int64_t hb_layout_version(void) { return LAYOUT_VERSION; }
