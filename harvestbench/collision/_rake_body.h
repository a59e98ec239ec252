/* One variant of the C block kernel, included by `_rake.c` once per instruction set with
 *   VW      the lanes of one vector (8 for AVX-512, 4 for AVX2, 2 for SSE2 and the rest),
 *   K(name) the variant's name of each function (`name_VW`).
 * A block of LANES states is checked as LANES / VW vectors of lanes, one after the other: each
 * lane's verdict is its own, so the verdicts (and a motion's) do not depend on VW. A vector is GCC's
 * vector extension of exactly the hardware's width: wider ones are split by the compiler, and their
 * comparisons then fall back to scalar code (measured: 5x slower on AVX2). */

typedef double K(vd) __attribute__((vector_size(VW * sizeof(double))));
typedef int64_t K(vl) __attribute__((vector_size(VW * sizeof(int64_t))));
typedef double K(vdu) __attribute__((vector_size(VW * sizeof(double)), aligned(sizeof(double))));  /* unaligned */
#define vd K(vd)
#define vl K(vl)
#define vdu K(vdu)

/* A mask of lanes: AVX-512's mask register (bit l: lane l), else a vector of all-ones or all-zeros
 * lanes. Made by comparisons (`vle`, `vge`: false where a side is NaN), combined with & and `vmandnot`. */
#if defined(X86_VARIANTS) && VW == 8
typedef __mmask8 K(vm);
#define vm K(vm)
INLINE vm K(vle)(vd a, vd b) { return _mm512_cmp_pd_mask((__m512d)a, (__m512d)b, _CMP_LE_OQ); }
INLINE vm K(vge)(vd a, vd b) { return _mm512_cmp_pd_mask((__m512d)a, (__m512d)b, _CMP_GE_OQ); }
/* the lanes of `live` where a <= b (one masked comparison) */
INLINE vm K(vle_in)(vm live, vd a, vd b) { return _mm512_mask_cmp_pd_mask(live, (__m512d)a, (__m512d)b, _CMP_LE_OQ); }
INLINE vm K(vmandnot)(vm a, vm b) { return a & (vm)~b; }  /* a and not b */
INLINE vm K(vfirst)(int64_t lanes) { return (vm)((1u << lanes) - 1u); }  /* lanes 0 .. lanes - 1 */
INLINE int K(vlane)(vm m, int l) { return (m >> l) & 1; }
INLINE vd K(vselect)(vm m, vd a, vd b) { return (vd)_mm512_mask_blend_pd(m, (__m512d)b, (__m512d)a); }
#else
typedef vl K(vm);
#define vm K(vm)
INLINE vm K(vle)(vd a, vd b) { return a <= b; }
INLINE vm K(vge)(vd a, vd b) { return a >= b; }
INLINE vm K(vle_in)(vm live, vd a, vd b) { return live & (a <= b); }
INLINE vm K(vmandnot)(vm a, vm b) { return a & ~b; }
INLINE vm K(vfirst)(int64_t lanes) {
    vm m;
    for (int l = 0; l < VW; l++) m[l] = l < lanes ? -1 : 0;
    return m;
}
INLINE int K(vlane)(vm m, int l) { return m[l] != 0; }
INLINE vd K(vselect)(vm m, vd a, vd b) { return (vd)(((vl)a & m) | ((vl)b & ~m)); }
#endif

INLINE vd K(vabs)(vd x) { return (vd)((vl)x & INT64_C(0x7fffffffffffffff)); }
/* the lanes set in the mask m (lanes all ones or all zeros), whether any is, the minimum and maximum of
 * x over its lanes: one instruction (or AVX-512's short reduction) where the instruction set has one,
 * else a loop over the lanes (min and max on AVX2 and SSE2) */
INLINE unsigned K(vbits)(vm m) {  /* bit l: lane l set */
#if defined(X86_VARIANTS) && VW == 8
    return m;
#elif defined(X86_VARIANTS) && VW == 4
    return (unsigned)_mm256_movemask_pd((__m256d)m);
#elif defined(__SSE2__) && VW == 2
    return (unsigned)_mm_movemask_pd((__m128d)m);
#else
    unsigned bits = 0;
    for (int l = 0; l < VW; l++) bits |= (m[l] != 0) << l;
    return bits;
#endif
}
INLINE int K(vany)(vm m) {
#if defined(X86_VARIANTS) && VW == 4
    return !_mm256_testz_si256((__m256i)m, (__m256i)m);
#else
    return K(vbits)(m) != 0;
#endif
}
INLINE double K(vmin)(vd x) {
#if defined(X86_VARIANTS) && VW == 8
    return _mm512_reduce_min_pd((__m512d)x);
#else
    double v = x[0];
    for (int l = 1; l < VW; l++) v = x[l] < v ? x[l] : v;
    return v;
#endif
}
INLINE double K(vmax)(vd x) {
#if defined(X86_VARIANTS) && VW == 8
    return _mm512_reduce_max_pd((__m512d)x);
#else
    double v = x[0];
    for (int l = 1; l < VW; l++) v = x[l] > v ? x[l] : v;
    return v;
#endif
}

/* the larger of a and b, lane by lane */
INLINE vd K(vmax2)(vd a, vd b) {
#if defined(X86_VARIANTS) && VW == 8
    return (vd)_mm512_max_pd((__m512d)a, (__m512d)b);
#elif defined(X86_VARIANTS) && VW == 4
    return (vd)_mm256_max_pd((__m256d)a, (__m256d)b);
#elif defined(__SSE2__) && VW == 2
    return (vd)_mm_max_pd((__m128d)a, (__m128d)b);
#else
    return K(vselect)(K(vge)(a, b), a, b);
#endif
}

/* max(x, 0) lane by lane: +0 where x <= 0 or NaN, as the scalar `x > 0 ? x : 0` (the instruction's max
 * answers its second operand, +0, where both are zeros or one is NaN) */
INLINE vd K(vpos)(vd x) { return K(vmax2)(x, (vd){0}); }

/* the square root of every lane, correctly rounded (IEEE 754), as the scalar sqrt */
INLINE vd K(vsqrt)(vd x) {
#if defined(X86_VARIANTS) && VW == 8
    return (vd)_mm512_sqrt_pd((__m512d)x);
#elif defined(X86_VARIANTS) && VW == 4
    return (vd)_mm256_sqrt_pd((__m256d)x);
#elif defined(__SSE2__) && VW == 2
    return (vd)_mm_sqrt_pd((__m128d)x);
#else
    vd root;
    for (int l = 0; l < VW; l++) root[l] = sqrt(x[l]);
    return root;
#endif
}

/* sin and cos of every lane of x: x reduced to [-pi, pi] by the nearest multiple of 2 pi (rounded by
 * adding and removing 1.5 * 2^52; subtracted in two parts, Cody and Waite: about 1e-16 rad of error per
 * turn removed; joint limits are within +-100 rad), then Taylor series of degree 21 and 22 at x / 2
 * (|x / 2| <= pi / 2: the series' error is below 1e-16) and the double-angle formulas. */
INLINE void K(sincos_lanes)(vd x, vd *s, vd *c) {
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

/* Forward kinematics of the lanes Qv (Qv[i]: joint value i of every lane) into T. A placement's entries
 * 0, 1 and -1 (URDF rotations by multiples of 90 degrees) skip their product: adding x * 0 or
 * multiplying by 1 changes no value (the sign of a zero aside, which no later test reads), so the sums
 * are the numba kernels', term for term, in their order. */
INLINE void K(block_fk)(const World *w, const vd *restrict Qv, vd *restrict T) {
    for (int e = 0; e < 12; e++) T[e] = (vd){0} + w->base[e];
    for (int64_t j = 1; j < w->J; j++) {
        const double *restrict B = w->placements + 12 * j;
        const vd *restrict A = T + 12 * w->parents[j];   /* the parent's frame: never joint j's own */
        vd *restrict C = T + 12 * j;
        /* column by column, each entry of B read once for the three rows */
        for (int col = 0; col < 4; col++) {
            vd acc0 = {0}, acc1 = {0}, acc2 = {0};
            for (int k = 0; k < 3; k++) {
                const double b = B[4 * k + col];
                if (b == 0.0) continue;
                if (b == 1.0) { acc0 += A[k]; acc1 += A[4 + k]; acc2 += A[8 + k]; }
                else if (b == -1.0) { acc0 -= A[k]; acc1 -= A[4 + k]; acc2 -= A[8 + k]; }
                else { acc0 += A[k] * b; acc1 += A[4 + k] * b; acc2 += A[8 + k] * b; }
            }
            if (col == 3) { acc0 += A[3]; acc1 += A[7]; acc2 += A[11]; }
            C[col] = acc0; C[4 + col] = acc1; C[8 + col] = acc2;
        }
        const vd value = w->q_offset[j] + w->q_scale[j] * Qv[w->qidx[j]];
        const double ax = w->axes[3 * j], ay = w->axes[3 * j + 1], az = w->axes[3 * j + 2];
        if (w->kinds[j] == PRISMATIC) {
            for (int i = 0; i < 3; i++)
                C[4 * i + 3] += value * (C[4 * i] * ax + C[4 * i + 1] * ay + C[4 * i + 2] * az);
            continue;
        }
        vd s, c;
        K(sincos_lanes)(value, &s, &c);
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
INLINE void K(place_point)(const vd *restrict T, int64_t j, const double *restrict p, vd *restrict out) {
    const vd *restrict R = T + 12 * j;
    for (int i = 0; i < 3; i++) out[i] = R[4 * i] * p[0] + R[4 * i + 1] * p[1] + R[4 * i + 2] * p[2] + R[4 * i + 3];
}

/* the lanes of `live` where the sphere (X, r) touches static s */
INLINE vm K(sphere_touches_static)(const World *w, int64_t s, const vd *restrict X, double r, vm live) {
    const double *P = w->s_pose + 12 * s, *D = w->s_dims + 3 * s;
    const int64_t kind = w->s_kind[s];
    const vd dx = X[0] - P[3], dy = X[1] - P[7], dz = X[2] - P[11];
    const vd x = dx * P[0] + dy * P[4] + dz * P[8];
    const vd y = dx * P[1] + dy * P[5] + dz * P[9];
    const vd z = dx * P[2] + dy * P[6] + dz * P[10];
    vd d2;
    double lim;
    if (kind == BOX) {
        const vd ex = K(vpos)(K(vabs)(x) - D[0]), ey = K(vpos)(K(vabs)(y) - D[1]), ez = K(vpos)(K(vabs)(z) - D[2]);
        d2 = ex * ex + ey * ey + ez * ez;
        lim = r * r;
    } else if (kind == SPHERE) {
        d2 = x * x + y * y + z * z;
        lim = (r + D[0]) * (r + D[0]);
    } else if (kind == CAPSULE) {
        const vd ez = K(vpos)(K(vabs)(z) - D[1]);
        d2 = x * x + y * y + ez * ez;
        lim = (r + D[0]) * (r + D[0]);
    } else {
        const vd q = x * x + y * y;
        const vd root = K(vsqrt)(q);
        const vd er = K(vpos)(root - D[0]), ez = K(vpos)(K(vabs)(z) - D[1]);
        d2 = er * er + ez * ez;
        lim = r * r;
    }
    return K(vle_in)(live, d2, (vd){0} + lim);
}

/* the value of the distance field `field` at the cell of each lane's point X; its cap outside it */
INLINE vd K(field_at)(const Field *field, const vd *restrict X) {
    const double *f = field->at;
    const double per_cell = 1.0 / f[3];
    const int64_t nx = field->dims[0], ny = field->dims[1], nz = field->dims[2];
    const vd fx = (X[0] - f[0]) * per_cell, fy = (X[1] - f[1]) * per_cell, fz = (X[2] - f[2]) * per_cell;
    vd out;
    for (int l = 0; l < VW; l++) {
        if (fx[l] >= 0.0 && fx[l] < (double)nx && fy[l] >= 0.0 && fy[l] < (double)ny && fz[l] >= 0.0
            && fz[l] < (double)nz)
            out[l] = (double)field->d[((int64_t)fx[l] * ny + (int64_t)fy[l]) * nz + (int64_t)fz[l]];
        else
            out[l] = f[5];
    }
    return out;
}

/* The lanes of `lanes` whose sphere (X, r) touches a static that the near grid lists for the cell of
 * its centre (every static such a sphere can reach) leave `alive`; each candidate once, culled by its box
 * first. seen (S bits, all clear) and candidates (S) are work space, left clear. Returns 0 at a contact
 * where `first_contact`, else 1. */
INLINE int K(sphere_meets_near_statics)(const World *w, const vd *restrict X, double r, vm lanes, vm *alive,
                                        uint64_t *seen, int64_t *candidates, int first_contact) {
    const double *grid = w->near_grid;
    const int64_t *dims = w->near_grid_dims;
    int64_t found = 0;
    for (int l = 0; l < VW; l++) {
        if (!K(vlane)(lanes, l)) continue;
        const double fx = (X[0][l] - grid[0]) / grid[3], fy = (X[1][l] - grid[1]) / grid[3],
                     fz = (X[2][l] - grid[2]) / grid[3];
        if (!(fx >= 0.0 && fx < (double)dims[0] && fy >= 0.0 && fy < (double)dims[1] && fz >= 0.0
              && fz < (double)dims[2]))
            continue;  /* outside the grid: no static within reach */
        const int64_t cell = ((int64_t)fx * dims[1] + (int64_t)fy) * dims[2] + (int64_t)fz;
        for (int64_t e = w->near_start[cell]; e < w->near_start[cell + 1]; e++) {
            const int64_t s = w->near_items[e];
            if (!((seen[s >> 6] >> (s & 63)) & 1)) {
                seen[s >> 6] |= (uint64_t)1 << (s & 63);
                candidates[found++] = s;
            }
        }
    }
    int verdict = 1;
    for (int64_t k = 0; k < found; k++) {
        const int64_t s = candidates[k];
        seen[s >> 6] = 0;
        if (!verdict || !K(vany)(lanes)) continue;
        const double *mid = w->s_mid + 3 * s, *half = w->s_half + 3 * s;
        const vd beyond = K(vmax2)(K(vmax2)(K(vabs)(X[0] - mid[0]) - half[0], K(vabs)(X[1] - mid[1]) - half[1]),
                                   K(vabs)(X[2] - mid[2]) - half[2]);
        vm near = K(vle_in)(lanes, beyond, (vd){0} + r);
        if (!K(vany)(near)) continue;
        const vm hit = K(sphere_touches_static)(w, s, X, r, near);
        if (first_contact && K(vany)(hit)) verdict = 0;
        *alive = K(vmandnot)(*alive, hit);
        lanes = K(vmandnot)(lanes, hit);
    }
    return verdict;
}

/* the spheres of group g placed in every lane (once per vector of lanes) */
INLINE void K(place_group)(const World *w, const vd *T, vd *SC, unsigned char *placed, int64_t g) {
    if (placed[g]) return;
    for (int64_t m = w->group_start[g]; m < w->group_start[g + 1]; m++)
        K(place_point)(T, w->m_joint[m], w->m_center + 3 * m, SC + 3 * m);
    placed[g] = 1;
}

/* the lanes of `live` where sphere (X, r) and sphere (Y, q) overlap */
INLINE vm K(spheres_meet)(const vd *restrict X, double r, const vd *restrict Y, double q, vm live) {
    const vd dx = X[0] - Y[0], dy = X[1] - Y[1], dz = X[2] - Y[2];
    return K(vle_in)(live, dx * dx + dy * dy + dz * dz, (vd){0} + (r + q) * (r + q));
}

/* Group g (its bounding sphere X, rg in every lane) against static s: the lanes whose sphere meets the
 * static's box (its half sizes widened by `_rake.CULL_MARGIN_M`: the largest of the distances beyond
 * the half sizes), then the exact test, then the group's spheres; the lanes with a contact leave
 * `alive`. Returns 0 at a contact where `first_contact` (a motion's verdict needs no more), else 1. */
INLINE int K(group_meets_static)(const World *w, int64_t g, int64_t s, const vd *X, double rg, vm *alive,
                                 const vd *T, vd *SC, unsigned char *placed, int first_contact) {
    const double *mid = w->s_mid + 3 * s, *half = w->s_half + 3 * s;
    const vd beyond = K(vmax2)(K(vmax2)(K(vabs)(X[0] - mid[0]) - half[0], K(vabs)(X[1] - mid[1]) - half[1]),
                               K(vabs)(X[2] - mid[2]) - half[2]);
    vm near = K(vle_in)(*alive, beyond, (vd){0} + rg);
    if (!K(vany)(near)) return 1;
    near = K(sphere_touches_static)(w, s, X, rg, near);
    if (!K(vany)(near)) return 1;
    K(place_group)(w, T, SC, placed, g);
    for (int64_t m = w->group_start[g]; m < w->group_start[g + 1]; m++) {
        const vm hit = K(sphere_touches_static)(w, s, SC + 3 * m, w->m_radius[m], near);
        if (first_contact && K(vany)(hit)) return 0;
        *alive = K(vmandnot)(*alive, hit);
        near = K(vmandnot)(near, hit);
    }
    return 1;
}

/* Validity of VW states Qv (Qv[i]: joint i of every lane; lanes past `lanes` are ignored) into `alive`
 * (-1 valid, 0 not); returns 1 when every one of the `lanes` states is valid. With `first_contact`,
 * returns 0 at the first contact found in any lane, `alive` then incomplete (a motion's verdict needs
 * no more). work: at least hb_work_size doubles. */
INLINE int64_t K(lanes_validity)(const World *wp, vd *restrict Qv, int64_t lanes, vm *alive_out, double *work,
                                 int first_contact) {
    const World w = *wp;
    vd *T = (vd *)aligned_work(work);                  /* J x 12: each joint's frame */
    vd *GC = T + w.J * 12;                             /* G x 3: each group's bounding-sphere centre */
    vd *SC = GC + w.G * 3;                             /* M x 3: each sphere's centre (placed on demand) */
    unsigned char *placed = (unsigned char *)(SC + w.M * 3);        /* G */
    int64_t *list_a = (int64_t *)(placed + ((w.G + 7) / 8) * 8);   /* the largest group */
    int64_t *list_b = list_a + w.M;
    uint64_t *seen = (uint64_t *)(list_b + w.M);         /* S bits: statics already a candidate of a sphere */
    int64_t *candidates = (int64_t *)(seen + (w.S + 63) / 64);  /* S */
    if (w.field.dims[0] > 0)
        for (int64_t k = 0; k < (w.S + 63) / 64; k++) seen[k] = 0;  /* kept clear by each use */
    vm alive = K(vfirst)(lanes);
    for (int64_t i = 0; i < w.dof; i++)  /* NaN: outside */
        alive &= K(vge)(Qv[i], (vd){0} + w.lower[i]) & K(vle)(Qv[i], (vd){0} + w.upper[i]);
    if (K(vany)(alive)) {
        /* lanes out of their limits (or unused) get valid values so that their arithmetic is harmless */
        for (int64_t i = 0; i < w.dof; i++) Qv[i] = K(vselect)(alive, Qv[i], (vd){0} + w.lower[i]);
        K(block_fk)(&w, Qv, T);
        for (int64_t g = 0; g < w.G; g++) {
            K(place_point)(T, w.g_joint[g], w.g_center + 3 * g, GC + 3 * g);
            placed[g] = 0;
        }
        /* each group against each static: bounding sphere (box, then exact), then its spheres */
        for (int64_t g = 0; g < w.G; g++) {
            const vd *X = GC + 3 * g;
            const double rg = w.g_radius[g];
            if (w.field.dims[0] > 0) {
                /* the group field decides the group's lanes far from every static, then the field each
                 * sphere's lanes surely in contact or surely not; the rest against the statics of the near
                 * grid */
                vm need = K(vle_in)(alive, K(field_at)(&w.group_field, X) - w.group_field.at[4],
                                    (vd){0} + (rg + FIELD_EPS));
                if (!K(vany)(need)) continue;
                K(place_group)(&w, T, SC, placed, g);
                for (int64_t m = w.group_start[g]; m < w.group_start[g + 1]; m++) {
                    const double r = w.m_radius[m];
                    const vd d = K(field_at)(&w.field, SC + 3 * m), hd = (vd){0} + w.field.at[4];
                    const vm hit = K(vle_in)(need, d + hd, (vd){0} + (r - FIELD_EPS));
                    if (first_contact && K(vany)(hit)) return 0;
                    alive = K(vmandnot)(alive, hit);
                    need = K(vmandnot)(need, hit);
                    const vm unsure = K(vle_in)(need, d - hd, (vd){0} + (r + FIELD_EPS));
                    if (K(vany)(unsure)) {
                        if (!K(sphere_meets_near_statics)(&w, SC + 3 * m, r, unsure, &alive, seen, candidates,
                                                          first_contact))
                            return 0;
                        need &= alive;
                    }
                    if (!K(vany)(need)) break;
                }
            } else {
                /* the box of the group's sphere over the live lanes: a static outside it meets no lane;
                 * VW statics tested at a time (their corners axis by axis, padded with statics that meet
                 * nothing) */
                vd box_lo[3], box_hi[3];
                for (int i = 0; i < 3; i++) {
                    box_lo[i] = (vd){0} + (K(vmin)(K(vselect)(alive, X[i], (vd){0} + INFINITY)) - rg);
                    box_hi[i] = (vd){0} + (K(vmax)(K(vselect)(alive, X[i], (vd){0} - INFINITY)) + rg);
                }
                for (int64_t s0 = 0; s0 < w.S; s0 += VW) {
                    vm overlap = K(vfirst)(VW);
                    for (int i = 0; i < 3; i++)
                        overlap &= K(vle)(box_lo[i], *(const vdu *)(w.s_hi + i * w.S8 + s0))
                                   & K(vge)(box_hi[i], *(const vdu *)(w.s_lo + i * w.S8 + s0));
                    for (unsigned bits = K(vbits)(overlap); bits; bits &= bits - 1)
                        if (!K(group_meets_static)(&w, g, s0 + __builtin_ctz(bits), X, rg, &alive, T, SC, placed,
                                                   first_contact))
                            return 0;
                }
            }
            if (!K(vany)(alive)) break;
        }
        /* the checked pairs of groups: bounding spheres, then the spheres of each near the other's */
        for (int64_t k = 0; k < w.P && K(vany)(alive); k++) {
            const int64_t ga = w.pairs[2 * k], gb = w.pairs[2 * k + 1];
            const vd *A = GC + 3 * ga, *B = GC + 3 * gb;
            vm meet = K(spheres_meet)(A, w.g_radius[ga], B, w.g_radius[gb], alive);
            if (!K(vany)(meet)) continue;
            K(place_group)(&w, T, SC, placed, ga);
            int64_t na = 0, nb = 0;
            for (int64_t a = w.group_start[ga]; a < w.group_start[ga + 1]; a++)
                if (K(vany)(K(spheres_meet)(SC + 3 * a, w.m_radius[a], B, w.g_radius[gb], meet))) list_a[na++] = a;
            if (na == 0) continue;  /* (the wrist's pairs mostly end here: gb's spheres are then not placed) */
            K(place_group)(&w, T, SC, placed, gb);
            for (int64_t b = w.group_start[gb]; b < w.group_start[gb + 1]; b++)
                if (K(vany)(K(spheres_meet)(SC + 3 * b, w.m_radius[b], A, w.g_radius[ga], meet))) list_b[nb++] = b;
            for (int64_t ka = 0; ka < na; ka++) {
                const int64_t a = list_a[ka];
                for (int64_t kb = 0; kb < nb; kb++) {
                    const int64_t b = list_b[kb];
                    const vm hit = K(spheres_meet)(SC + 3 * a, w.m_radius[a], SC + 3 * b, w.m_radius[b], meet);
                    if (first_contact && K(vany)(hit)) return 0;
                    alive = K(vmandnot)(alive, hit);
                    meet = K(vmandnot)(meet, hit);
                }
            }
        }
    }
    *alive_out = alive;
    int64_t every = 1;
    for (int l = 0; l < lanes; l++) every &= K(vlane)(alive, l);
    return every;
}

/* the validity of the n states Q (n x dof, row-major) into out (1 valid, 0 not), VW at a time; the
 * count of valid ones */
static int64_t K(states)(const World *w, const double *Q, int64_t n, unsigned char *out, double *work) {
    const int64_t dof = w->dof;
    int64_t valid = 0;
    vd Qv[MAX_DOF];
    vm alive;
    for (int64_t b = 0; b < n; b += VW) {
        const int64_t lanes = n - b < VW ? n - b : VW;
        for (int64_t i = 0; i < dof; i++)
            for (int l = 0; l < VW; l++) Qv[i][l] = Q[(b + (l < lanes ? l : 0)) * dof + i];
        K(lanes_validity)(w, Qv, lanes, &alive, work, 0);
        for (int64_t l = 0; l < lanes; l++) {
            out[b + l] = (unsigned char)K(vlane)(alive, (int)l);
            valid += out[b + l];
        }
    }
    return valid;
}

/* whether the `lanes` (<= LANES) states a + t[l] (b - a) are all valid, VW at a time, to the first
 * contact */
static int64_t K(interpolated_valid)(const World *w, const double *a, const double *b, const double *t,
                                     int64_t lanes, double *work) {
    vd Qv[MAX_DOF];
    vm alive;
    for (int64_t first = 0; first < lanes; first += VW) {
        const int64_t used = lanes - first < VW ? lanes - first : VW;
        vd tv;
        for (int l = 0; l < VW; l++) tv[l] = t[first + (l < used ? l : 0)];
        for (int64_t i = 0; i < w->dof; i++) Qv[i] = a[i] + tv * (b[i] - a[i]);
        if (!K(lanes_validity)(w, Qv, used, &alive, work, 1)) return 0;
    }
    return 1;
}

#undef vd
#undef vl
#undef vm
#undef vdu
