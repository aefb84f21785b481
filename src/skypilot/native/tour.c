/* Open-tour search for the grounded planner (the C twin of skypilot/planners/tour.py).
 *
 * A covering walk is an order of cells; its length is the sum of shortest-path (closure)
 * distances between consecutive cells. Node 0 is the drone's cell and stays first; node n-1 is
 * a dummy at distance 0 from all, which stays last, so the walk may end anywhere.
 *
 * Search: randomised Warnsdorff greedy constructions, each descended with 2-opt and Or-opt
 * moves, then iterated local search on the best (segment-swap, reversal and ruin-and-recreate
 * kicks, sideways moves accepted: grid distances have wide plateaus). Pruning that loses
 * nothing: added edges between cells cost >= 1, so an improving move must remove a "transit"
 * (an edge longer than 1, or the free end); good walks have few, so each scan is cheap.
 *
 * Exported: sp_tour_search (see its comment). Pure C11, no Python API: loaded with ctypes.
 */
#include "sp_time.h"
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define MAX_SEG 12   /* longest segment next to a transit moved as one piece */
#define SHORT_SEG 3  /* segments of any position moved into a transit */

typedef struct {
    int n;            /* nodes incl. the dummy */
    const int32_t *D; /* n x n */
    int32_t *P, *pos, *tmp;
    int K;
    int32_t *cand; /* n x K nearest other real nodes (-1 padded) */
    uint64_t rng;
} Ctx;


static uint64_t next_u64(uint64_t *s) { /* splitmix64 */
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
static double rand01(uint64_t *s) { return (double)(next_u64(s) >> 11) * (1.0 / 9007199254740992.0); }
static int rand_int(uint64_t *s, int lo, int hi) { /* [lo, hi) */
    return lo + (int)(next_u64(s) % (uint64_t)(hi - lo));
}

#define DD(a, b) (c->D[(size_t)(a) * (size_t)c->n + (size_t)(b)])

static long tour_len(const Ctx *c, const int32_t *P) {
    long L = 0;
    for (int i = 0; i + 1 < c->n; i++) L += DD(P[i], P[i + 1]);
    return L;
}

static void index_pos(Ctx *c) {
    for (int i = 0; i < c->n; i++) c->pos[c->P[i]] = i;
}

static void do_reverse(int32_t *P, int i, int j) {
    while (i < j) {
        int32_t t = P[i];
        P[i++] = P[j];
        P[j--] = t;
    }
}

/* Move P[s..e] to sit between P[q] and P[q+1] (q < s-1 or q > e), reversed if rev. */
static void do_move(Ctx *c, int s, int e, int q, int rev) {
    int n = c->n, len = e - s + 1, w = 0;
    int32_t *P = c->P, *T = c->tmp;
    for (int i = 0; i < n; i++) {
        if (i >= s && i <= e) continue;
        T[w++] = P[i];
        if (i == q) {
            for (int k = 0; k < len; k++) T[w++] = rev ? P[e - k] : P[s + k];
        }
    }
    memcpy(P, T, sizeof(int32_t) * (size_t)n);
}

/* 2-opt removing edges k and l (either order): the improvement, applied if any. */
static int try_2opt(Ctx *c, int k, int l) {
    int32_t *P = c->P;
    int n = c->n, a = P[k], b = P[k + 1], L = DD(a, b);
    if (l >= k + 2 && l <= n - 2) {
        if (DD(a, P[l]) + DD(b, P[l + 1]) - L - DD(P[l], P[l + 1]) < 0) { do_reverse(P, k + 1, l); return 1; }
    } else if (l >= 0 && l + 2 <= k) {
        if (DD(P[l], a) + DD(P[l + 1], b) - DD(P[l], P[l + 1]) - L < 0) { do_reverse(P, l + 1, k); return 1; }
    }
    return 0;
}

/* Or-opt (b): P[s..e] (1..SHORT_SEG cells, anywhere) into transit k, either way round. */
static int try_into_transit(Ctx *c, int k, int s, int e) {
    int32_t *P = c->P;
    int n = c->n;
    if (s < 1 || e > n - 2 || e < s || e - s >= SHORT_SEG || (k >= s - 1 && k <= e)) return 0;
    int a = P[k], b = P[k + 1], L = DD(a, b);
    int ps = P[s], pe = P[e], pre = P[s - 1], post = P[e + 1];
    int gain = DD(pre, ps) + DD(pe, post) - DD(pre, post);
    if (DD(a, ps) + DD(pe, b) - L - gain < 0) { do_move(c, s, e, k, 0); return 1; }
    if (DD(a, pe) + DD(ps, b) - L - gain < 0) { do_move(c, s, e, k, 1); return 1; }
    return 0;
}

/* Or-opt (a): a segment right after / before transit k moves next to a near cell of one of
 * its ends (either side of it, either way round); applied if it improves. */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline int oropt_beside(Ctx *c, int k) {
    int n = c->n;
    int32_t *P = c->P, *pos = c->pos;
    for (int side = 0; side < 2; side++) {
        for (int len = 1; len <= MAX_SEG; len++) {
            int s, e;
            if (side == 0) { s = k + 1; e = s + len - 1; }
            else { e = k; s = e - len + 1; }
            if (s < 1 || e > n - 2) break;
            int ps = P[s], pe = P[e], pre = P[s - 1], post = P[e + 1];
            int gain = DD(pre, ps) + DD(pe, post) - DD(pre, post);
            if (gain <= 1) continue; /* re-inserting costs at least 1 */
            for (int endi = 0; endi < 2; endi++) {
                int end = endi ? pe : ps, other = endi ? ps : pe;
                const int32_t *cl = c->cand + (size_t)end * (size_t)c->K;
                for (int ci = 0; ci < c->K && cl[ci] >= 0; ci++) {
                    int cc = cl[ci], q = pos[cc];
                    if (q >= s - 1 && q <= e) continue;
                    int dce = DD(cc, end);
                    /* cc precedes: cc, end .. other, P[q+1] */
                    if (q <= n - 2) {
                        int nx = P[q + 1];
                        if (dce + DD(other, nx) - DD(cc, nx) - gain < 0) {
                            do_move(c, s, e, q, end != ps);
                            return 1;
                        }
                    }
                    /* cc follows: P[q-1], other .. end, cc */
                    if (q >= 1 && (q - 1 < s - 1 || q - 1 > e)) {
                        int pv = P[q - 1];
                        if (DD(pv, other) + dce - DD(pv, cc) - gain < 0) {
                            do_move(c, s, e, q - 1, end != pe);
                            return 1;
                        }
                    }
                }
            }
        }
    }
    return 0;
}

/* Big fields: one improving move that removes the transit edge k, applied (first
 * improvement); 0 if none. Only moves that add an edge to a near neighbour of the transit's
 * ends (the candidate lists), plus the tail reversal (the walk may end anywhere), so one scan
 * stays cheap however long the walk is. */
static int improve_near(Ctx *c, int k) {
    int n = c->n;
    int32_t *P = c->P, *pos = c->pos;
    int a = P[k], b = P[k + 1];
    int L = DD(a, b);
    if (L == 1) return 0;
    /* 2-opt: remove (k, k+1) and (l, l+1); reverse the part between */
    if (try_2opt(c, k, n - 2)) return 1;
    for (int ci = 0; ci < c->K; ci++) {
        int ca = c->cand[(size_t)a * (size_t)c->K + (size_t)ci];
        int cb = c->cand[(size_t)b * (size_t)c->K + (size_t)ci];
        /* new edge (a, ca): ca = P[l], on either side of the transit */
        if (ca >= 0 && DD(a, ca) < L && try_2opt(c, k, pos[ca])) return 1;
        /* new edge (b, cb): cb = P[l + 1] */
        if (cb >= 0 && b != n - 1 && DD(b, cb) < L && try_2opt(c, k, pos[cb] - 1)) return 1;
    }
    if (oropt_beside(c, k)) return 1;
    /* Or-opt (b): a short segment with a near neighbour of a or b at one end goes into the
     * transit, either way round */
    for (int ci = 0; ci < c->K; ci++) {
        for (int which = 0; which < 2; which++) {
            int x = c->cand[(size_t)(which ? b : a) * (size_t)c->K + (size_t)ci];
            if (x < 0 || (which && b == n - 1)) continue;
            int j = pos[x];
            for (int len = 1; len <= SHORT_SEG; len++)
                if (try_into_transit(c, k, j, j + len - 1) || try_into_transit(c, k, j - len + 1, j)) return 1;
        }
    }
    return 0;
}

/* Small fields: one improving move around any transit, checked against every position
 * (first improvement); 0 if none. Written out in full: this loop is most of the search time. */
static int improve_once(Ctx *c) {
    int n = c->n;
    int32_t *P = c->P;
    for (int k = 0; k + 1 < n; k++) {
        int a = P[k], b = P[k + 1];
        int L = DD(a, b);
        if (L == 1) continue;
        /* 2-opt: remove (k, k+1) and (l, l+1); reverse the part between */
        for (int l = 0; l + 1 < n; l++) {
            int d;
            if (l >= k + 2) {
                d = DD(a, P[l]) + DD(b, P[l + 1]) - L - DD(P[l], P[l + 1]);
                if (d < 0) { do_reverse(P, k + 1, l); return 1; }
            } else if (l + 2 <= k) {
                d = DD(P[l], P[k]) + DD(P[l + 1], b) - DD(P[l], P[l + 1]) - L;
                if (d < 0) { do_reverse(P, l + 1, k); return 1; }
            }
        }
        if (oropt_beside(c, k)) return 1;
        /* Or-opt (b): any short segment goes into the transit, either way round */
        for (int s = 1; s <= n - 2; s++) {
            for (int len = 1; len <= SHORT_SEG; len++) {
                int e = s + len - 1;
                if (e > n - 2) break;
                if (k >= s - 1 && k <= e) continue;
                int ps = P[s], pe = P[e], pre = P[s - 1], post = P[e + 1];
                int gain = DD(pre, ps) + DD(pe, post) - DD(pre, post);
                int fwd = DD(a, ps) + DD(pe, b), rv = DD(a, pe) + DD(ps, b);
                if (fwd - L - gain < 0) { do_move(c, s, e, k, 0); return 1; }
                if (rv - L - gain < 0) { do_move(c, s, e, k, 1); return 1; }
            }
        }
    }
    return 0;
}

#define FULL_SCAN_MAX 200 /* nodes up to which moves are checked against every position */

static void descend(Ctx *c, double deadline) {
    int n = c->n, it = 0;
    if (n <= FULL_SCAN_MAX) { /* first improvement from the walk's start, again and again */
        for (;;) {
            index_pos(c);
            if (!improve_once(c)) return;
            if ((++it & 7) == 0 && sp_now() > deadline) return;
        }
    }
    /* big fields: sweep the walk once round and on, until a whole lap finds nothing */
    index_pos(c);
    for (int k = 0, idle = 0; idle < n - 1; k = (k + 1) % (n - 1)) {
        if (improve_near(c, k)) {
            index_pos(c);
            idle = 0;
        } else {
            idle++;
        }
        if ((++it & 255) == 0 && sp_now() > deadline) return;
    }
}

/* Randomised Warnsdorff walk: among unvisited 4-neighbours the one with fewest unvisited
 * neighbours (ties at random); when stuck, the nearest unvisited cell (fewest unvisited
 * neighbours first). jitter = 0: deterministic. */
static void greedy(Ctx *c, int32_t *deg, uint8_t *left, double jitter) {
    int n = c->n, m = n - 1;
    for (int i = 0; i < m; i++) {
        deg[i] = 0;
        left[i] = 1;
    }
    for (int i = 0; i < m; i++)
        for (int j = 0; j < m; j++)
            if (DD(i, j) == 1) deg[i]++;
    int cur = 0;
    left[0] = 0;
    for (int j = 0; j < m; j++)
        if (DD(0, j) == 1) deg[j]--;
    c->P[0] = 0;
    for (int t = 1; t < m; t++) {
        int best = -1;
        double bk = 1e18;
        for (int j = 0; j < m; j++) {
            if (!left[j] || DD(cur, j) != 1) continue;
            double key = deg[j] + jitter * 0.5 * rand01(&c->rng);
            if (key < bk) { bk = key; best = j; }
        }
        if (best < 0) {
            for (int j = 0; j < m; j++) {
                if (!left[j]) continue;
                double key = 8.0 * DD(cur, j) + deg[j] + jitter * 0.5 * rand01(&c->rng);
                if (key < bk) { bk = key; best = j; }
            }
        }
        left[best] = 0;
        for (int j = 0; j < m; j++)
            if (DD(best, j) == 1) deg[j]--;
        c->P[t] = best;
        cur = best;
    }
    c->P[m] = m;
}

/* Kicks: segment swap (double bridge), segment reversal, or ruin-and-recreate of an area. */
static void perturb(Ctx *c, int32_t *out_buf, uint8_t *mark) {
    int n = c->n, m = n - 1;
    int32_t *P = c->P;
    if (m < 6) return;
    double r = rand01(&c->rng);
    if (r < 0.35) {
        int a = rand_int(&c->rng, 1, n - 1), b = rand_int(&c->rng, 1, n - 1), d = rand_int(&c->rng, 1, n - 1);
        int lo = a < b ? (a < d ? a : d) : (b < d ? b : d);
        int hi = a > b ? (a > d ? a : d) : (b > d ? b : d);
        int mid = a + b + d - lo - hi;
        if (lo == mid || mid == hi) return;
        /* P[:lo] + P[mid:hi] + P[lo:mid] + P[hi:] */
        int w = 0;
        for (int i = 0; i < lo; i++) c->tmp[w++] = P[i];
        for (int i = mid; i < hi; i++) c->tmp[w++] = P[i];
        for (int i = lo; i < mid; i++) c->tmp[w++] = P[i];
        for (int i = hi; i < n; i++) c->tmp[w++] = P[i];
        memcpy(P, c->tmp, sizeof(int32_t) * (size_t)n);
    } else if (r < 0.5) {
        int i = rand_int(&c->rng, 1, n - 1), j = rand_int(&c->rng, 1, n - 1);
        if (i > j) { int t = i; i = j; j = t; }
        do_reverse(P, i, j);
    } else {
        /* ruin: the k cells nearest a random centre (by closure distance), then re-insert each
         * where it lengthens the walk least (ties at random) */
        int centre = rand_int(&c->rng, 1, m);
        int kmax = m - 2 < 16 ? m - 2 : 16;
        int k = rand_int(&c->rng, 3, kmax > 3 ? kmax : 4);
        memset(mark, 0, (size_t)n);
        int taken = 0;
        for (int dist = 0; taken < k && dist < 1 << 20; dist++) {
            int any_further = 0;
            for (int j = 1; j < m && taken < k; j++) {
                int dj = DD(centre, j);
                if (dj == dist && !mark[j]) { mark[j] = 1; out_buf[taken++] = j; }
                if (dj > dist) any_further = 1;
            }
            if (!any_further) break;
        }
        int w = 0;
        for (int i = 0; i < n; i++)
            if (!mark[P[i]]) c->tmp[w++] = P[i];
        memcpy(P, c->tmp, sizeof(int32_t) * (size_t)w);
        for (int t = taken - 1; t > 0; t--) { /* shuffle the re-insertion order */
            int u = rand_int(&c->rng, 0, t + 1);
            int32_t x = out_buf[t];
            out_buf[t] = out_buf[u];
            out_buf[u] = x;
        }
        for (int t = 0; t < taken; t++) {
            int x = out_buf[t], bi = 0;
            double bc = 1e18;
            for (int i = 0; i + 1 < w; i++) {
                double cost = DD(P[i], x) + DD(x, P[i + 1]) - DD(P[i], P[i + 1]) + 0.5 * rand01(&c->rng);
                if (cost < bc) { bc = cost; bi = i; }
            }
            memmove(P + bi + 2, P + bi + 1, sizeof(int32_t) * (size_t)(w - bi - 1));
            P[bi + 1] = x;
            w++;
        }
    }
}

/* The K nearest other real nodes of every node (ties to the lower id; -1 pads short rows,
 * the dummy's row is all -1): the candidate lists of the moves. */
static void nearest_lists(const Ctx *c, int K, int32_t *out) {
    int n = c->n, m = n - 1;
    for (int i = 0; i < n; i++) {
        int32_t *row = out + (size_t)i * (size_t)K;
        int have = 0;
        for (int t = 0; t < K; t++) row[t] = -1;
        if (i == m) continue;
        for (int j = 0; j < m; j++) {
            if (j == i) continue;
            int dj = DD(i, j);
            if (have == K && dj >= DD(i, row[K - 1])) continue; /* the common case: not near */
            int t = have < K ? have++ : K - 1;
            while (t > 0 && DD(i, row[t - 1]) > dj) { row[t] = row[t - 1]; t--; }
            row[t] = j;
        }
    }
}

/* Best open tour found before the budget ends.
 *   n        nodes incl. the dummy (node n-1); D: n x n distances (int32, row-major)
 *   K, cand  n x K near neighbours per node (-1 = none); cand NULL: the K nearest by D
 *   warm     an order to descend first (length n, node 0 first, dummy last) or NULL
 *   restarts greedy constructions descended (the first one without jitter)
 *   kicks    iterated-local-search kicks after the restarts
 *   budget_s seconds of search; seed: random stream
 *   out      the best order (length n)
 * Returns its length, or -1 on bad input. Stats (if not NULL): [descents, kicks done]. */
long sp_tour_search(int n, const int32_t *D, int K, const int32_t *cand, const int64_t *warm, int restarts, int kicks, double budget_s, uint64_t seed,
                    int64_t *out, int64_t *stats) {
    if (n < 2 || D == NULL || out == NULL) return -1;
    double deadline = sp_now() + budget_s;
    Ctx c = {.n = n, .D = D, .K = K, .rng = seed};
    int32_t *cand_own = NULL;
    c.P = malloc(sizeof(int32_t) * (size_t)n);
    c.pos = malloc(sizeof(int32_t) * (size_t)n);
    c.tmp = malloc(sizeof(int32_t) * (size_t)n);
    int32_t *best = malloc(sizeof(int32_t) * (size_t)n);
    int32_t *cur = malloc(sizeof(int32_t) * (size_t)n);
    int32_t *deg = malloc(sizeof(int32_t) * (size_t)n);
    int32_t *buf = malloc(sizeof(int32_t) * (size_t)n);
    uint8_t *left = malloc((size_t)n);
    if (K > 0) {
        cand_own = malloc(sizeof(int32_t) * (size_t)n * (size_t)K);
        if (cand_own && cand != NULL) memcpy(cand_own, cand, sizeof(int32_t) * (size_t)n * (size_t)K);
        else if (cand_own) nearest_lists(&c, K, cand_own);
    }
    long best_len = -1;
    int64_t descents = 0, kicked = 0;
    if (!c.P || !c.pos || !c.tmp || !best || !cur || !deg || !buf || !left || (K > 0 && !cand_own)) goto done;
    c.cand = cand_own;
    if (cand_own == NULL) c.K = 0;
    int m = n - 1;
    if (m <= 2) {
        for (int i = 0; i < n; i++) best[i] = i;
        best_len = tour_len(&c, best);
        goto done;
    }
    long floor_len = m - 1; /* a Hamiltonian path: nothing shorter exists */
    int starts = restarts + (warm != NULL);
    for (int r = 0; r < starts; r++) {
        if (r > 0 && sp_now() > deadline) break;
        if (warm != NULL && r == 0) {
            for (int i = 0; i < n; i++) c.P[i] = (int32_t)warm[i];
        } else {
            greedy(&c, deg, left, (warm != NULL ? r - 1 : r) > 0 ? 1.0 : 0.0);
        }
        descend(&c, deadline);
        descents++;
        long L = tour_len(&c, c.P);
        if (best_len < 0 || L < best_len) {
            best_len = L;
            memcpy(best, c.P, sizeof(int32_t) * (size_t)n);
        }
        if (best_len == floor_len) goto done;
    }
    memcpy(cur, best, sizeof(int32_t) * (size_t)n);
    long cur_len = best_len;
    for (int t = 0; t < kicks; t++) {
        if (sp_now() > deadline) break;
        memcpy(c.P, cur, sizeof(int32_t) * (size_t)n);
        perturb(&c, buf, left);
        descend(&c, deadline);
        kicked++;
        long L = tour_len(&c, c.P);
        if (L <= cur_len) { /* sideways moves walk the plateaus */
            cur_len = L;
            memcpy(cur, c.P, sizeof(int32_t) * (size_t)n);
            if (L < best_len) {
                best_len = L;
                memcpy(best, cur, sizeof(int32_t) * (size_t)n);
                if (best_len == floor_len) break;
            }
        }
    }
done:
    if (best_len >= 0)
        for (int i = 0; i < n; i++) out[i] = best[i];
    if (stats) {
        stats[0] = descents;
        stats[1] = kicked;
    }
    free(c.P);
    free(c.pos);
    free(c.tmp);
    free(best);
    free(cur);
    free(deg);
    free(buf);
    free(left);
    free(cand_own);
    return best_len;
}
