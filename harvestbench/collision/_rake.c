/* The block kernel of sphere-model robots in C: LANES configurations at once, as VAMP's "rake".
 *
 * Same verdicts as the numba kernels (`_kernels.validity_into`, `_block.block_validity`) for worlds
 * whose moving shapes are all spheres (`_block.sphere_world`): joint limits, each link's spheres
 * against the static boxes, spheres, capsules and cylinders, and the checked pairs of links. Every
 * loop over the lanes is a plain loop over arrays of LANES doubles, which the compiler turns into
 * vector instructions (built for AVX2 and AVX-512 with a plain fallback, chosen at run time).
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
#include <string.h>

#ifdef __FAST_MATH__
#error "_rake.c must not be built with -ffast-math: the joint-limit test relies on NaN comparisons"
#endif

#define LANES 8
/* bump with every change of the layout (enum field, enum size) or of the functions' signatures;
 * `_rake.LAYOUT_VERSION` must match, else the library is not used */
#define LAYOUT_VERSION 1

enum field {
    /* float fields (offsets into F) */
    F_LOWER, F_UPPER, F_PLACEMENTS, F_AXES, F_BASE, F_Q_SCALE, F_Q_OFFSET, F_G_CENTER, F_G_RADIUS, F_M_CENTER,
    F_M_RADIUS, F_S_DIMS, F_S_POSE, F_S_LO, F_S_HI,
    /* int fields (offsets into I) */
    I_PARENTS, I_KINDS, I_QIDX, I_G_JOINT, I_GROUP_START, I_M_JOINT, I_S_KIND, I_PAIRS,
    NFIELDS
};
enum size { S_DOF = NFIELDS, S_JOINTS, S_GROUPS, S_SPHERES, S_STATICS, S_PAIRS, NHEADER };

enum { BOX = 0, SPHERE = 1, CAPSULE = 2, CYLINDER = 3 };
enum { REVOLUTE = 1, PRISMATIC = 2 };

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define VECTOR_CLONES
#endif

typedef struct {
    int64_t dof, J, G, M, S, P;
    const double *lower, *upper, *placements, *axes, *base, *q_scale, *q_offset, *g_center, *g_radius, *m_center,
        *m_radius, *s_dims, *s_pose, *s_lo, *s_hi;
    const int64_t *parents, *kinds, *qidx, *g_joint, *group_start, *m_joint, *s_kind, *pairs;
} World;

static void unpack(const double *F, const int64_t *I, World *w) {
    w->dof = I[S_DOF]; w->J = I[S_JOINTS]; w->G = I[S_GROUPS]; w->M = I[S_SPHERES]; w->S = I[S_STATICS];
    w->P = I[S_PAIRS];
    w->lower = F + I[F_LOWER]; w->upper = F + I[F_UPPER]; w->placements = F + I[F_PLACEMENTS];
    w->axes = F + I[F_AXES]; w->base = F + I[F_BASE]; w->q_scale = F + I[F_Q_SCALE]; w->q_offset = F + I[F_Q_OFFSET];
    w->g_center = F + I[F_G_CENTER]; w->g_radius = F + I[F_G_RADIUS]; w->m_center = F + I[F_M_CENTER];
    w->m_radius = F + I[F_M_RADIUS]; w->s_dims = F + I[F_S_DIMS]; w->s_pose = F + I[F_S_POSE];
    w->s_lo = F + I[F_S_LO]; w->s_hi = F + I[F_S_HI];
    w->parents = I + I[I_PARENTS]; w->kinds = I + I[I_KINDS]; w->qidx = I + I[I_QIDX]; w->g_joint = I + I[I_G_JOINT];
    w->group_start = I + I[I_GROUP_START]; w->m_joint = I + I[I_M_JOINT]; w->s_kind = I + I[I_S_KIND];
    w->pairs = I + I[I_PAIRS];
}

/* LANES doubles (or 64-bit lane masks: -1 true, 0 false) in one value: GCC's vector extension, which
 * every target clone turns into its own vector instructions (8 lanes: one AVX-512 register, two AVX2
 * ones, four SSE2 ones). The arithmetic is lane-wise IEEE arithmetic, as the scalar code's. */
typedef double vd __attribute__((vector_size(LANES * sizeof(double))));
typedef int64_t vl __attribute__((vector_size(LANES * sizeof(int64_t))));

#define INLINE static inline __attribute__((always_inline))

INLINE vd vabs(vd x) { return (vd)((vl)x & INT64_C(0x7fffffffffffffff)); }
/* max(x, 0) lane by lane (+0 where x <= 0, as the scalar `x > 0 ? x : 0`) */
INLINE vd vpos(vd x) { return (vd)((vl)x & (x > 0.0)); }
INLINE vd vselect(vl m, vd a, vd b) { return (vd)(((vl)a & m) | ((vl)b & ~m)); }
INLINE int vany(vl m) {
    int64_t any = 0;
    for (int l = 0; l < LANES; l++) any |= m[l];
    return any != 0;
}

/* sin and cos of every lane of x: x reduced to [-pi, pi] by the nearest multiple of 2 pi (rounded by
 * adding and removing 1.5 * 2^52; subtracted in two parts, Cody and Waite: about 1e-16 rad of error per
 * turn removed; joint limits are within +-100 rad), then Taylor series of degree 21 and 22 at x / 2
 * (|x / 2| <= pi / 2: the series' error is below 1e-16) and the double-angle formulas. */
INLINE void sincos_lanes(vd x, vd *s, vd *c) {
    const double inv_two_pi = 0.15915494309189535, two_pi_hi = 6.283185307179586, two_pi_lo = 2.4492935982947064e-16;
    const double round = 6755399441055744.0;  /* 1.5 * 2^52 */
    vd k = (x * inv_two_pi + round) - round;
    vd r = (x - k * two_pi_hi) - k * two_pi_lo;
    vd h = 0.5 * r, h2 = h * h, m = -h2;
    vd ps = m * (1.0 / 51090942171709440000.0) + 1.0 / 121645100408832000.0;   /* 1/21!, 1/19! */
    ps = ps * m + 1.0 / 355687428096000.0;                                      /* 1/17! */
    ps = ps * m + 1.0 / 1307674368000.0;                                        /* 1/15! */
    ps = ps * m + 1.0 / 6227020800.0;                                           /* 1/13! */
    ps = ps * m + 1.0 / 39916800.0;                                             /* 1/11! */
    ps = ps * m + 1.0 / 362880.0;                                               /* 1/9! */
    ps = ps * m + 1.0 / 5040.0;                                                 /* 1/7! */
    ps = ps * m + 1.0 / 120.0;                                                  /* 1/5! */
    ps = ps * m + 1.0 / 6.0;                                                    /* 1/3! */
    vd sh = h - h * h2 * ps;
    vd pc = m * (1.0 / 1124000727777607680000.0) + 1.0 / 2432902008176640000.0; /* 1/22!, 1/20! */
    pc = pc * m + 1.0 / 6402373705728000.0;                                     /* 1/18! */
    pc = pc * m + 1.0 / 20922789888000.0;                                       /* 1/16! */
    pc = pc * m + 1.0 / 87178291200.0;                                          /* 1/14! */
    pc = pc * m + 1.0 / 479001600.0;                                            /* 1/12! */
    pc = pc * m + 1.0 / 3628800.0;                                              /* 1/10! */
    pc = pc * m + 1.0 / 40320.0;                                                /* 1/8! */
    pc = pc * m + 1.0 / 720.0;                                                  /* 1/6! */
    pc = pc * m + 1.0 / 24.0;                                                   /* 1/4! */
    pc = pc * m + 0.5;                                                          /* 1/2! */
    vd ch = 1.0 - h2 * pc;
    *s = 2.0 * sh * ch;
    *c = (ch - sh) * (ch + sh);
}

/* T[12 j + e]: entry e = 4 * row + column of joint j's world frame [R | t], every lane. */

/* Forward kinematics of the block Qv (Qv[i]: joint value i of every lane) into T. A placement's entries
 * 0, 1 and -1 (URDF rotations by multiples of 90 degrees) skip their product: adding x * 0 or
 * multiplying by 1 changes no value (the sign of a zero aside, which no later test reads), so the sums
 * are the numba kernels', term for term, in their order. */
INLINE void block_fk(const World *w, const vd *restrict Qv, vd *restrict T) {
    for (int e = 0; e < 12; e++) T[e] = (vd){0} + w->base[e];
    for (int64_t j = 1; j < w->J; j++) {
        const double *restrict B = w->placements + 12 * j;
        const vd *restrict A = T + 12 * w->parents[j];   /* the parent's frame: never joint j's own */
        vd *restrict C = T + 12 * j;
        for (int i = 0; i < 3; i++)
            for (int col = 0; col < 4; col++) {
                vd acc = {0};
                for (int k = 0; k < 3; k++) {
                    const double b = B[4 * k + col];
                    if (b == 0.0) continue;
                    if (b == 1.0) acc += A[4 * i + k];
                    else if (b == -1.0) acc -= A[4 * i + k];
                    else acc += A[4 * i + k] * b;
                }
                if (col == 3) acc += A[4 * i + 3];
                C[4 * i + col] = acc;
            }
        const vd value = w->q_offset[j] + w->q_scale[j] * Qv[w->qidx[j]];
        const double ax = w->axes[3 * j], ay = w->axes[3 * j + 1], az = w->axes[3 * j + 2];
        if (w->kinds[j] == PRISMATIC) {
            for (int i = 0; i < 3; i++)
                C[4 * i + 3] += value * (C[4 * i] * ax + C[4 * i + 1] * ay + C[4 * i + 2] * az);
            continue;
        }
        vd s, c;
        sincos_lanes(value, &s, &c);
        /* the frame's columns turn: R <- R * Rot(axis, value) */
        int u_col = -1, v_col = -1;
        double sign = 1.0;
        if (ax == 0.0 && ay == 0.0) { u_col = 0; v_col = 1; sign = az > 0.0 ? 1.0 : -1.0; }
        else if (ay == 0.0 && az == 0.0) { u_col = 1; v_col = 2; sign = ax > 0.0 ? 1.0 : -1.0; }
        else if (ax == 0.0 && az == 0.0) { u_col = 2; v_col = 0; sign = ay > 0.0 ? 1.0 : -1.0; }
        if (u_col >= 0) {
            const vd sn = sign * s;
            for (int i = 0; i < 3; i++) {
                const vd u = C[4 * i + u_col], v = C[4 * i + v_col];
                C[4 * i + u_col] = c * u + sn * v;
                C[4 * i + v_col] = c * v - sn * u;
            }
        } else {
            const vd t = 1.0 - c;
            const vd r00 = t * ax * ax + c, r01 = t * ax * ay - s * az, r02 = t * ax * az + s * ay;
            const vd r10 = t * ax * ay + s * az, r11 = t * ay * ay + c, r12 = t * ay * az - s * ax;
            const vd r20 = t * ax * az - s * ay, r21 = t * ay * az + s * ax, r22 = t * az * az + c;
            for (int i = 0; i < 3; i++) {
                const vd p0 = C[4 * i], p1 = C[4 * i + 1], p2 = C[4 * i + 2];
                C[4 * i] = p0 * r00 + p1 * r10 + p2 * r20;
                C[4 * i + 1] = p0 * r01 + p1 * r11 + p2 * r21;
                C[4 * i + 2] = p0 * r02 + p1 * r12 + p2 * r22;
            }
        }
    }
}

/* the point p (local, in joint j's frame) in the world, every lane, into out[3] */
INLINE void place_point(const vd *restrict T, int64_t j, const double *restrict p, vd *restrict out) {
    const vd *restrict R = T + 12 * j;
    for (int i = 0; i < 3; i++) out[i] = R[4 * i] * p[0] + R[4 * i + 1] * p[1] + R[4 * i + 2] * p[2] + R[4 * i + 3];
}

/* the lanes of `live` where the sphere (X, r) touches static s */
INLINE vl sphere_touches_static(const World *w, int64_t s, const vd *restrict X, double r, vl live) {
    const double *P = w->s_pose + 12 * s, *D = w->s_dims + 3 * s;
    const int64_t kind = w->s_kind[s];
    const vd dx = X[0] - P[3], dy = X[1] - P[7], dz = X[2] - P[11];
    const vd x = dx * P[0] + dy * P[4] + dz * P[8];
    const vd y = dx * P[1] + dy * P[5] + dz * P[9];
    const vd z = dx * P[2] + dy * P[6] + dz * P[10];
    vd d2;
    double lim;
    if (kind == BOX) {
        const vd ex = vpos(vabs(x) - D[0]), ey = vpos(vabs(y) - D[1]), ez = vpos(vabs(z) - D[2]);
        d2 = ex * ex + ey * ey + ez * ez;
        lim = r * r;
    } else if (kind == SPHERE) {
        d2 = x * x + y * y + z * z;
        lim = (r + D[0]) * (r + D[0]);
    } else if (kind == CAPSULE) {
        const vd ez = vpos(vabs(z) - D[1]);
        d2 = x * x + y * y + ez * ez;
        lim = (r + D[0]) * (r + D[0]);
    } else {
        const vd q = x * x + y * y;
        vd root;
        for (int l = 0; l < LANES; l++) root[l] = sqrt(q[l]);
        const vd er = vpos(root - D[0]), ez = vpos(vabs(z) - D[1]);
        d2 = er * er + ez * ez;
        lim = r * r;
    }
    return live & (d2 <= lim);
}

/* the spheres of group g placed in every lane (once per block) */
INLINE void place_group(const World *w, const vd *T, vd *SC, unsigned char *placed, int64_t g) {
    if (placed[g]) return;
    for (int64_t m = w->group_start[g]; m < w->group_start[g + 1]; m++)
        place_point(T, w->m_joint[m], w->m_center + 3 * m, SC + 3 * m);
    placed[g] = 1;
}

/* the lanes of `live` where sphere (X, r) and sphere (Y, q) overlap */
INLINE vl spheres_meet(const vd *restrict X, double r, const vd *restrict Y, double q, vl live) {
    const vd dx = X[0] - Y[0], dy = X[1] - Y[1], dz = X[2] - Y[2];
    return live & (dx * dx + dy * dy + dz * dz <= (r + q) * (r + q));
}

/* the work array's vectors, aligned to their size */
INLINE vd *aligned_work(double *work) {
    return (vd *)(((uintptr_t)work + sizeof(vd) - 1) & ~(uintptr_t)(sizeof(vd) - 1));
}

/* Validity of the block Qv (Qv[i]: joint i of every lane; lanes past `lanes` are ignored) into `alive`
 * (-1 valid, 0 not); returns 1 when every one of the `lanes` states is valid. With `first_contact`,
 * returns 0 at the first contact found in any lane, `alive` then incomplete (a motion's verdict needs
 * no more). work: at least hb_work_size doubles. */
INLINE int64_t block_validity(const World *wp, vd *restrict Qv, int64_t lanes, vl *alive_out, double *work,
                              int first_contact) {
    const World w = *wp;
    vd *T = aligned_work(work);                        /* J x 12: each joint's frame */
    vd *GC = T + w.J * 12;                             /* G x 3: each group's bounding-sphere centre */
    vd *SC = GC + w.G * 3;                             /* M x 3: each sphere's centre (placed on demand) */
    unsigned char *placed = (unsigned char *)(SC + w.M * 3);        /* G */
    int64_t *list_a = (int64_t *)(placed + ((w.G + 7) / 8) * 8);   /* the largest group */
    int64_t *list_b = list_a + w.M;
    vl used, alive;
    for (int l = 0; l < LANES; l++) used[l] = l < lanes ? -1 : 0;
    alive = used;
    for (int64_t i = 0; i < w.dof; i++) alive &= (Qv[i] >= w.lower[i]) & (Qv[i] <= w.upper[i]);  /* NaN: outside */
    if (vany(alive)) {
        /* lanes out of their limits (or unused) get valid values so that their arithmetic is harmless */
        for (int64_t i = 0; i < w.dof; i++) Qv[i] = vselect(alive, Qv[i], (vd){0} + w.lower[i]);
        block_fk(&w, Qv, T);
        for (int64_t g = 0; g < w.G; g++) {
            place_point(T, w.g_joint[g], w.g_center + 3 * g, GC + 3 * g);
            placed[g] = 0;
        }
        /* each group against each static: bounding sphere (box, then exact), then its spheres */
        for (int64_t g = 0; g < w.G; g++) {
            const vd *X = GC + 3 * g;
            const double rg = w.g_radius[g];
            /* the box of the group's sphere over the live lanes: a static outside it meets no lane */
            double box_lo[3], box_hi[3];
            for (int i = 0; i < 3; i++) {
                const vd lo = vselect(alive, X[i], (vd){0} + INFINITY), hi = vselect(alive, X[i], (vd){0} - INFINITY);
                box_lo[i] = lo[0];
                box_hi[i] = hi[0];
                for (int l = 1; l < LANES; l++) {
                    box_lo[i] = lo[l] < box_lo[i] ? lo[l] : box_lo[i];
                    box_hi[i] = hi[l] > box_hi[i] ? hi[l] : box_hi[i];
                }
            }
            for (int64_t s = 0; s < w.S; s++) {
                const double *lo = w.s_lo + 3 * s, *hi = w.s_hi + 3 * s;
                if (box_lo[0] - rg > hi[0] || box_hi[0] + rg < lo[0] || box_lo[1] - rg > hi[1] ||
                    box_hi[1] + rg < lo[1] || box_lo[2] - rg > hi[2] || box_hi[2] + rg < lo[2])
                    continue;
                vl near = alive & (X[0] - rg <= hi[0]) & (X[0] + rg >= lo[0]) & (X[1] - rg <= hi[1])
                          & (X[1] + rg >= lo[1]) & (X[2] - rg <= hi[2]) & (X[2] + rg >= lo[2]);
                if (!vany(near)) continue;
                near = sphere_touches_static(&w, s, X, rg, near);
                if (!vany(near)) continue;
                place_group(&w, T, SC, placed, g);
                for (int64_t m = w.group_start[g]; m < w.group_start[g + 1]; m++) {
                    const vl hit = sphere_touches_static(&w, s, SC + 3 * m, w.m_radius[m], near);
                    if (first_contact && vany(hit)) return 0;
                    alive &= ~hit;
                    near &= ~hit;
                }
            }
            if (!vany(alive)) break;
        }
        /* the checked pairs of groups: bounding spheres, then the spheres of each near the other's */
        for (int64_t k = 0; k < w.P && vany(alive); k++) {
            const int64_t ga = w.pairs[2 * k], gb = w.pairs[2 * k + 1];
            const vd *A = GC + 3 * ga, *B = GC + 3 * gb;
            vl meet = spheres_meet(A, w.g_radius[ga], B, w.g_radius[gb], alive);
            if (!vany(meet)) continue;
            place_group(&w, T, SC, placed, ga);
            place_group(&w, T, SC, placed, gb);
            int64_t na = 0, nb = 0;
            for (int64_t a = w.group_start[ga]; a < w.group_start[ga + 1]; a++)
                if (vany(spheres_meet(SC + 3 * a, w.m_radius[a], B, w.g_radius[gb], meet))) list_a[na++] = a;
            if (na == 0) continue;
            for (int64_t b = w.group_start[gb]; b < w.group_start[gb + 1]; b++)
                if (vany(spheres_meet(SC + 3 * b, w.m_radius[b], A, w.g_radius[ga], meet))) list_b[nb++] = b;
            for (int64_t ka = 0; ka < na; ka++) {
                const int64_t a = list_a[ka];
                for (int64_t kb = 0; kb < nb; kb++) {
                    const int64_t b = list_b[kb];
                    const vl hit = spheres_meet(SC + 3 * a, w.m_radius[a], SC + 3 * b, w.m_radius[b], meet);
                    if (first_contact && vany(hit)) return 0;
                    alive &= ~hit;
                    meet &= ~hit;
                }
            }
        }
    }
    *alive_out = alive;
    int64_t every = 1;
    for (int l = 0; l < lanes; l++) every &= alive[l] != 0;
    return every;
}

/* the block's `lanes` states Q (lanes x dof, row-major) as joint vectors into Qv (unused lanes: lane 0's) */
INLINE void block_columns(const double *Q, int64_t lanes, int64_t dof, vd *Qv) {
    for (int64_t i = 0; i < dof; i++)
        for (int l = 0; l < LANES; l++) Qv[i][l] = Q[(l < lanes ? l : 0) * dof + i];
}

/* Validity of the block's `lanes` states Q (LANES x dof, row-major; rows past `lanes` are ignored)
 * into out; returns 1 when every one of them is valid. work: at least hb_work_size doubles. */
VECTOR_CLONES
int64_t hb_block_validity(const double *F, const int64_t *I, const double *Q, int64_t lanes, unsigned char *out,
                          double *work) {
    World w;
    unpack(F, I, &w);
    vd Qv[64];
    vl alive;
    block_columns(Q, lanes, w.dof, Qv);
    int64_t every = block_validity(&w, Qv, lanes, &alive, work, 0);
    for (int l = 0; l < lanes; l++) out[l] = alive[l] != 0;
    return every;
}

/* doubles of work array hb_block_validity needs */
int64_t hb_work_size(const int64_t *I) {
    const int64_t vec = sizeof(vd) / sizeof(double);
    return vec + (I[S_JOINTS] * 12 + I[S_GROUPS] * 3 + I[S_SPHERES] * 3) * vec + (I[S_GROUPS] + 7) / 8 + 1
           + 2 * I[S_SPHERES] + 1;
}

/* validity of the n states Q (n x dof) into out, a block at a time */
VECTOR_CLONES
int64_t hb_states(const double *F, const int64_t *I, const double *Q, int64_t n, unsigned char *out, double *work) {
    World w;
    unpack(F, I, &w);
    const int64_t dof = w.dof;
    int64_t valid = 0;
    vd Qv[64];
    vl alive;
    for (int64_t b = 0; b < n; b += LANES) {
        int64_t lanes = n - b < LANES ? n - b : LANES;
        block_columns(Q + b * dof, lanes, dof, Qv);
        block_validity(&w, Qv, lanes, &alive, work, 0);
        for (int64_t l = 0; l < lanes; l++) {
            out[b + l] = alive[l] != 0;
            valid += out[b + l];
        }
    }
    return valid;
}

/* Whether the n-step motion a -> b is valid: its states i / n for i = 1..n (without n when skip_end)
 * dealt into LANES stripes from the end backward, block k checking the k-th state of every stripe, to
 * the first block with a contact (the order of `_block.motion_valid_block`; within a block, to its
 * first contact). counts[0] += states evaluated (whole blocks), counts[1] += 1. */
VECTOR_CLONES
int64_t hb_motion_steps(const double *F, const int64_t *I, const double *a, const double *b, int64_t n,
                        int64_t skip_end, int64_t *counts, double *work) {
    World w;
    unpack(F, I, &w);
    const int64_t dof = w.dof;
    const int64_t m = skip_end ? n - 1 : n;
    counts[1] += 1;
    if (m <= 0) return 1;
    const int64_t stride = (m + LANES - 1) / LANES;
    vd Qv[64];
    vl alive;
    for (int64_t k = 0; k < stride; k++) {
        int64_t lanes = 0;
        vd t;
        for (int64_t l = 0; l < LANES; l++) {
            int64_t p = l * stride + k;
            if (p < m) lanes++;
            else p = k;  /* an unused lane: lane 0's state */
            t[l] = (double)(m - p) / (double)n;
        }
        for (int64_t i = 0; i < dof; i++) Qv[i] = a[i] + t * (b[i] - a[i]);
        counts[0] += lanes;
        if (!block_validity(&w, Qv, lanes, &alive, work, 1)) return 0;
    }
    return 1;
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
    return hb_motion_steps(F, I, a, b, n, skip_end, counts, work);
}

/* the layout this library reads (`_rake.LAYOUT_VERSION`) */
int64_t hb_layout_version(void) { return LAYOUT_VERSION; }
