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

/* sin and cos of x[l]: x reduced to [-pi, pi] by the nearest multiple of 2 pi (in two parts, Cody and
 * Waite: about 1e-16 rad of error per turn removed; joint limits are within +-100 rad), then Taylor
 * series of degree 21 and 22 at x / 2 (|x / 2| <= pi / 2: the series' error is below 1e-16) and the
 * double-angle formulas. */
static inline __attribute__((always_inline)) void sincos_lanes(const double *x, double *s, double *c) {
    const double inv_two_pi = 0.15915494309189535, two_pi_hi = 6.283185307179586, two_pi_lo = 2.4492935982947064e-16;
    for (int l = 0; l < LANES; l++) {
        double k = floor(x[l] * inv_two_pi + 0.5);
        double r = (x[l] - k * two_pi_hi) - k * two_pi_lo;
        double h = 0.5 * r, h2 = h * h;
        double ps = 1.0 / 51090942171709440000.0;          /* 1/21! */
        ps = ps * (-h2) + 1.0 / 121645100408832000.0;       /* 1/19! */
        ps = ps * (-h2) + 1.0 / 355687428096000.0;          /* 1/17! */
        ps = ps * (-h2) + 1.0 / 1307674368000.0;            /* 1/15! */
        ps = ps * (-h2) + 1.0 / 6227020800.0;               /* 1/13! */
        ps = ps * (-h2) + 1.0 / 39916800.0;                 /* 1/11! */
        ps = ps * (-h2) + 1.0 / 362880.0;                   /* 1/9! */
        ps = ps * (-h2) + 1.0 / 5040.0;                     /* 1/7! */
        ps = ps * (-h2) + 1.0 / 120.0;                      /* 1/5! */
        ps = ps * (-h2) + 1.0 / 6.0;                        /* 1/3! */
        double sh = h - h * h2 * ps;
        double pc = 1.0 / 1124000727777607680000.0;         /* 1/22! */
        pc = pc * (-h2) + 1.0 / 2432902008176640000.0;      /* 1/20! */
        pc = pc * (-h2) + 1.0 / 6402373705728000.0;         /* 1/18! */
        pc = pc * (-h2) + 1.0 / 20922789888000.0;           /* 1/16! */
        pc = pc * (-h2) + 1.0 / 87178291200.0;              /* 1/14! */
        pc = pc * (-h2) + 1.0 / 479001600.0;                /* 1/12! */
        pc = pc * (-h2) + 1.0 / 3628800.0;                  /* 1/10! */
        pc = pc * (-h2) + 1.0 / 40320.0;                    /* 1/8! */
        pc = pc * (-h2) + 1.0 / 720.0;                      /* 1/6! */
        pc = pc * (-h2) + 1.0 / 24.0;                       /* 1/4! */
        pc = pc * (-h2) + 0.5;                              /* 1/2! */
        double ch = 1.0 - h2 * pc;
        s[l] = 2.0 * sh * ch;
        c[l] = (ch - sh) * (ch + sh);
    }
}

/* T[j][e][l]: entry e = 4 * row + column of joint j's world frame [R | t], lane l. */
#define TF(j, e) (T + ((j) * 12 + (e)) * LANES)

static inline __attribute__((always_inline)) void block_fk(const World *w, const double *Q, double *T) {
    for (int e = 0; e < 12; e++)
        for (int l = 0; l < LANES; l++) TF(0, e)[l] = w->base[e];
    double value[LANES], s[LANES], c[LANES];
    for (int64_t j = 1; j < w->J; j++) {
        const double *restrict B = w->placements + 12 * j;
        const double *restrict A = TF(w->parents[j], 0);   /* the parent's frame: never joint j's own */
        double *restrict C = TF(j, 0);
        for (int i = 0; i < 3; i++) {
            const double *a0 = A + (4 * i) * LANES, *a1 = A + (4 * i + 1) * LANES, *a2 = A + (4 * i + 2) * LANES,
                         *a3 = A + (4 * i + 3) * LANES;
            double *c0 = C + (4 * i) * LANES, *c1 = C + (4 * i + 1) * LANES, *c2 = C + (4 * i + 2) * LANES,
                   *c3 = C + (4 * i + 3) * LANES;
            for (int l = 0; l < LANES; l++) {
                double x0 = a0[l], x1 = a1[l], x2 = a2[l], x3 = a3[l];
                c0[l] = x0 * B[0] + x1 * B[4] + x2 * B[8];
                c1[l] = x0 * B[1] + x1 * B[5] + x2 * B[9];
                c2[l] = x0 * B[2] + x1 * B[6] + x2 * B[10];
                c3[l] = x0 * B[3] + x1 * B[7] + x2 * B[11] + x3;
            }
        }
        const int64_t q = w->qidx[j];
        const double scale = w->q_scale[j], offset = w->q_offset[j];
        for (int l = 0; l < LANES; l++) value[l] = offset + scale * Q[l * w->dof + q];
        const double ax = w->axes[3 * j], ay = w->axes[3 * j + 1], az = w->axes[3 * j + 2];
        if (w->kinds[j] == PRISMATIC) {
            for (int i = 0; i < 3; i++) {
                double *c0 = C + (4 * i) * LANES, *c1 = C + (4 * i + 1) * LANES, *c2 = C + (4 * i + 2) * LANES,
                       *c3 = C + (4 * i + 3) * LANES;
                for (int l = 0; l < LANES; l++) c3[l] += value[l] * (c0[l] * ax + c1[l] * ay + c2[l] * az);
            }
            continue;
        }
        sincos_lanes(value, s, c);
        /* the frame's columns turn: R <- R * Rot(axis, value) */
        if (ax == 0.0 && ay == 0.0) {
            const double sign = az > 0.0 ? 1.0 : -1.0;
            for (int i = 0; i < 3; i++) {
                double *x = C + (4 * i) * LANES, *y = C + (4 * i + 1) * LANES;
                for (int l = 0; l < LANES; l++) {
                    double u = x[l], v = y[l], sn = sign * s[l];
                    x[l] = c[l] * u + sn * v;
                    y[l] = c[l] * v - sn * u;
                }
            }
        } else if (ay == 0.0 && az == 0.0) {
            const double sign = ax > 0.0 ? 1.0 : -1.0;
            for (int i = 0; i < 3; i++) {
                double *y = C + (4 * i + 1) * LANES, *z = C + (4 * i + 2) * LANES;
                for (int l = 0; l < LANES; l++) {
                    double u = y[l], v = z[l], sn = sign * s[l];
                    y[l] = c[l] * u + sn * v;
                    z[l] = c[l] * v - sn * u;
                }
            }
        } else if (ax == 0.0 && az == 0.0) {
            const double sign = ay > 0.0 ? 1.0 : -1.0;
            for (int i = 0; i < 3; i++) {
                double *z = C + (4 * i + 2) * LANES, *x = C + (4 * i) * LANES;
                for (int l = 0; l < LANES; l++) {
                    double u = z[l], v = x[l], sn = sign * s[l];
                    z[l] = c[l] * u + sn * v;
                    x[l] = c[l] * v - sn * u;
                }
            }
        } else {
            for (int l = 0; l < LANES; l++) {
                double cc = c[l], ss = s[l], t = 1.0 - cc;
                double r00 = t * ax * ax + cc, r01 = t * ax * ay - ss * az, r02 = t * ax * az + ss * ay;
                double r10 = t * ax * ay + ss * az, r11 = t * ay * ay + cc, r12 = t * ay * az - ss * ax;
                double r20 = t * ax * az - ss * ay, r21 = t * ay * az + ss * ax, r22 = t * az * az + cc;
                for (int i = 0; i < 3; i++) {
                    double *x = C + (4 * i) * LANES, *y = C + (4 * i + 1) * LANES, *z = C + (4 * i + 2) * LANES;
                    double p0 = x[l], p1 = y[l], p2 = z[l];
                    x[l] = p0 * r00 + p1 * r10 + p2 * r20;
                    y[l] = p0 * r01 + p1 * r11 + p2 * r21;
                    z[l] = p0 * r02 + p1 * r12 + p2 * r22;
                }
            }
        }
    }
}

/* the point p (local, in joint j's frame) in the world, every lane, into out[3][LANES] */
static inline __attribute__((always_inline)) void place_point(const double *restrict T, int64_t j,
                                                              const double *restrict p, double *restrict out) {
    const double *restrict R = TF(j, 0);
    const double p0 = p[0], p1 = p[1], p2 = p[2];
    for (int i = 0; i < 3; i++) {
        double *restrict o = out + i * LANES;
        for (int l = 0; l < LANES; l++)
            o[l] = R[(4 * i) * LANES + l] * p0 + R[(4 * i + 1) * LANES + l] * p1 + R[(4 * i + 2) * LANES + l] * p2
                   + R[(4 * i + 3) * LANES + l];
    }
}

static inline __attribute__((always_inline)) double pos(double v) { return v > 0.0 ? v : 0.0; }

static inline __attribute__((always_inline)) void spheres_touch_static(const World *w, int64_t s, const double *restrict X, const double *restrict r,
                                        const int64_t *live, int64_t *hit) {
    const double *P = w->s_pose + 12 * s, *D = w->s_dims + 3 * s;
    const int64_t kind = w->s_kind[s];
    double d2[LANES], lim[LANES], x[LANES], y[LANES], z[LANES];
    for (int l = 0; l < LANES; l++) {
        double dx = X[l] - P[3], dy = X[LANES + l] - P[7], dz = X[2 * LANES + l] - P[11];
        x[l] = dx * P[0] + dy * P[4] + dz * P[8];
        y[l] = dx * P[1] + dy * P[5] + dz * P[9];
        z[l] = dx * P[2] + dy * P[6] + dz * P[10];
    }
    if (kind == BOX) {
        for (int l = 0; l < LANES; l++) {
            double ex = pos(fabs(x[l]) - D[0]), ey = pos(fabs(y[l]) - D[1]), ez = pos(fabs(z[l]) - D[2]);
            d2[l] = ex * ex + ey * ey + ez * ez;
            lim[l] = r[l] * r[l];
        }
    } else if (kind == SPHERE) {
        for (int l = 0; l < LANES; l++) {
            d2[l] = x[l] * x[l] + y[l] * y[l] + z[l] * z[l];
            lim[l] = (r[l] + D[0]) * (r[l] + D[0]);
        }
    } else if (kind == CAPSULE) {
        for (int l = 0; l < LANES; l++) {
            double ez = pos(fabs(z[l]) - D[1]);
            d2[l] = x[l] * x[l] + y[l] * y[l] + ez * ez;
            lim[l] = (r[l] + D[0]) * (r[l] + D[0]);
        }
    } else {
        for (int l = 0; l < LANES; l++) {
            double er = pos(sqrt(x[l] * x[l] + y[l] * y[l]) - D[0]), ez = pos(fabs(z[l]) - D[1]);
            d2[l] = er * er + ez * ez;
            lim[l] = r[l] * r[l];
        }
    }
    for (int l = 0; l < LANES; l++) hit[l] = live[l] & (int64_t)(d2[l] <= lim[l]);
}

static inline __attribute__((always_inline)) int any_lane(const int64_t *m) {
    int64_t any = 0;
    for (int l = 0; l < LANES; l++) any |= m[l];
    return any != 0;
}

/* the spheres of group g placed in every lane (once per block) */
static inline void place_group(const World *w, const double *T, double *SC, unsigned char *placed, int64_t g) {
    if (placed[g]) return;
    for (int64_t m = w->group_start[g]; m < w->group_start[g + 1]; m++)
        place_point(T, w->m_joint[m], w->m_center + 3 * m, SC + m * 3 * LANES);
    placed[g] = 1;
}

/* the lanes (of `live`) where sphere (X, r) and sphere (Y, q) overlap, into out; whether any */
static inline __attribute__((always_inline)) int spheres_meet(const double *restrict X, double r, const double *restrict Y, double q,
                               const int64_t *live, int64_t *out) {
    const double rr = (r + q) * (r + q);
    int64_t any = 0;
    for (int l = 0; l < LANES; l++) {
        double dx = X[l] - Y[l], dy = X[LANES + l] - Y[LANES + l], dz = X[2 * LANES + l] - Y[2 * LANES + l];
        int64_t m = live[l] & (int64_t)(dx * dx + dy * dy + dz * dz <= rr);
        out[l] = m;
        any |= m;
    }
    return any != 0;
}

/* Validity of the block's `lanes` states Q (LANES x dof, row-major; rows past `lanes` are ignored)
 * into out; returns 1 when every one of them is valid. work: at least hb_work_size doubles. */
static inline __attribute__((always_inline)) int64_t block_validity(const World *wp, const double *Q, int64_t lanes, unsigned char *out, double *work) {
    const World w = *wp;
    double *T = work;                                  /* J x 12 x LANES */
    double *GC = T + w.J * 12 * LANES;                 /* G x 3 x LANES: each group's bounding-sphere centre */
    double *SC = GC + w.G * 3 * LANES;                 /* M x 3 x LANES: each sphere's centre (placed on demand) */
    unsigned char *placed = (unsigned char *)(SC + w.M * 3 * LANES);   /* G */
    int64_t *list_a = (int64_t *)(placed + ((w.G + 7) / 8) * 8);      /* the largest group */
    int64_t *list_b = list_a + w.M;
    double Qs[LANES * 64];
    int64_t alive[LANES], near[LANES], hit[LANES], meet[LANES];
    for (int l = 0; l < LANES; l++) {
        int ok = l < lanes;
        for (int64_t i = 0; ok && i < w.dof; i++) {
            double v = Q[l * w.dof + i];
            if (!(w.lower[i] <= v && v <= w.upper[i])) ok = 0;  /* NaN is outside too */
        }
        alive[l] = ok;
        for (int64_t i = 0; i < w.dof; i++) Qs[l * w.dof + i] = ok ? Q[l * w.dof + i] : w.lower[i];
    }
    if (any_lane(alive)) {
        block_fk(&w, Qs, T);
        for (int64_t g = 0; g < w.G; g++) {
            place_point(T, w.g_joint[g], w.g_center + 3 * g, GC + g * 3 * LANES);
            placed[g] = 0;
        }
        double radius[LANES];
        /* each group against each static: bounding sphere (box, then exact), then its spheres */
        for (int64_t g = 0; g < w.G; g++) {
            const double *X = GC + g * 3 * LANES;
            const double rg = w.g_radius[g];
            for (int l = 0; l < LANES; l++) radius[l] = rg;
            /* the box of the group's sphere over the live lanes: a static outside it meets no lane */
            double box_lo[3] = {INFINITY, INFINITY, INFINITY}, box_hi[3] = {-INFINITY, -INFINITY, -INFINITY};
            for (int i = 0; i < 3; i++)
                for (int l = 0; l < LANES; l++) {
                    double v = X[i * LANES + l];
                    box_lo[i] = alive[l] && v < box_lo[i] ? v : box_lo[i];
                    box_hi[i] = alive[l] && v > box_hi[i] ? v : box_hi[i];
                }
            for (int64_t s = 0; s < w.S; s++) {
                const double *lo = w.s_lo + 3 * s, *hi = w.s_hi + 3 * s;
                if (box_lo[0] - rg > hi[0] || box_hi[0] + rg < lo[0] || box_lo[1] - rg > hi[1] ||
                    box_hi[1] + rg < lo[1] || box_lo[2] - rg > hi[2] || box_hi[2] + rg < lo[2])
                    continue;
                for (int l = 0; l < LANES; l++) {
                    double x = X[l], y = X[LANES + l], z = X[2 * LANES + l];
                    near[l] = alive[l] & (int64_t)((x - rg <= hi[0]) & (x + rg >= lo[0]) & (y - rg <= hi[1])
                                                   & (y + rg >= lo[1]) & (z - rg <= hi[2]) & (z + rg >= lo[2]));
                }
                if (!any_lane(near)) continue;
                spheres_touch_static(&w, s, X, radius, near, near);
                if (!any_lane(near)) continue;
                place_group(&w, T, SC, placed, g);
                for (int64_t m = w.group_start[g]; m < w.group_start[g + 1]; m++) {
                    double rm[LANES];
                    for (int l = 0; l < LANES; l++) rm[l] = w.m_radius[m];
                    spheres_touch_static(&w, s, SC + m * 3 * LANES, rm, near, hit);
                    for (int l = 0; l < LANES; l++) {
                        alive[l] &= !hit[l];
                        near[l] &= !hit[l];
                    }
                }
            }
            if (!any_lane(alive)) break;
        }
        /* the checked pairs of groups: bounding spheres, then the spheres of each near the other's */
        for (int64_t k = 0; k < w.P && any_lane(alive); k++) {
            const int64_t ga = w.pairs[2 * k], gb = w.pairs[2 * k + 1];
            const double *A = GC + ga * 3 * LANES, *B = GC + gb * 3 * LANES;
            if (!spheres_meet(A, w.g_radius[ga], B, w.g_radius[gb], alive, meet)) continue;
            place_group(&w, T, SC, placed, ga);
            place_group(&w, T, SC, placed, gb);
            int64_t na = 0, nb = 0;
            for (int64_t a = w.group_start[ga]; a < w.group_start[ga + 1]; a++)
                if (spheres_meet(SC + a * 3 * LANES, w.m_radius[a], B, w.g_radius[gb], meet, near)) list_a[na++] = a;
            if (na == 0) continue;
            for (int64_t b = w.group_start[gb]; b < w.group_start[gb + 1]; b++)
                if (spheres_meet(SC + b * 3 * LANES, w.m_radius[b], A, w.g_radius[ga], meet, near)) list_b[nb++] = b;
            for (int64_t ka = 0; ka < na; ka++) {
                const int64_t a = list_a[ka];
                for (int64_t kb = 0; kb < nb; kb++) {
                    const int64_t b = list_b[kb];
                    if (!spheres_meet(SC + a * 3 * LANES, w.m_radius[a], SC + b * 3 * LANES, w.m_radius[b], meet, hit))
                        continue;
                    for (int l = 0; l < LANES; l++) {
                        alive[l] &= !hit[l];
                        meet[l] &= !hit[l];
                    }
                }
            }
        }
    }
    int every = 1;
    for (int l = 0; l < lanes; l++) {
        out[l] = (unsigned char)alive[l];
        every &= alive[l];
    }
    return every;
}

VECTOR_CLONES
int64_t hb_block_validity(const double *F, const int64_t *I, const double *Q, int64_t lanes, unsigned char *out,
                          double *work) {
    World w;
    unpack(F, I, &w);
    return block_validity(&w, Q, lanes, out, work);
}

/* doubles of work array hb_block_validity needs */
int64_t hb_work_size(const int64_t *I) {
    return I[S_JOINTS] * 12 * LANES + I[S_GROUPS] * 3 * LANES + I[S_SPHERES] * 3 * LANES + (I[S_GROUPS] + 7) / 8 + 1
           + 2 * I[S_SPHERES] + 1;
}

/* validity of the n states Q (n x dof) into out, a block at a time */
VECTOR_CLONES
int64_t hb_states(const double *F, const int64_t *I, const double *Q, int64_t n, unsigned char *out, double *work) {
    World w;
    unpack(F, I, &w);
    const int64_t dof = w.dof;
    int64_t valid = 0;
    for (int64_t b = 0; b < n; b += LANES) {
        int64_t lanes = n - b < LANES ? n - b : LANES;
        block_validity(&w, Q + b * dof, lanes, out + b, work);
        for (int64_t l = 0; l < lanes; l++) valid += out[b + l];
    }
    return valid;
}

/* Whether the n-step motion a -> b is valid: its states i / n for i = 1..n (without n when skip_end)
 * dealt into LANES stripes from the end backward, block k checking the k-th state of every stripe, to
 * the first block with a contact (the order of `_block.motion_valid_block`). counts[0] += states
 * evaluated, counts[1] += 1. */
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
    double Qb[LANES * 64];
    unsigned char verdict[LANES];
    for (int64_t k = 0; k < stride; k++) {
        int64_t lanes = 0;
        for (int64_t l = 0; l < LANES; l++) {
            int64_t p = l * stride + k;
            if (p >= m) break;
            double t = (double)(m - p) / (double)n;
            for (int64_t i = 0; i < dof; i++) Qb[lanes * dof + i] = a[i] + t * (b[i] - a[i]);
            lanes++;
        }
        counts[0] += lanes;
        if (!block_validity(&w, Qb, lanes, verdict, work)) return 0;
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
