/* Covering walks on large grids without the all-pairs closure (C11, no Python API).
 *
 * The walk is an open tour over the cells still to cover (node 0 = the drone's cell, fixed
 * first; a dummy node at distance 0 from all, fixed last, so the walk may end anywhere); its
 * length is the sum of shortest-path distances between consecutive cells. On a grid almost
 * every edge of a good walk is a 4-step, so nothing needs the n^2 closure:
 *
 *  - distances between near cells come from a per-cell window table (BFS inside the
 *    (2R+1)^2 window around the cell, built once per map: exact whenever <= R, since such a
 *    path cannot leave the window); moves only ADD edges of that kind;
 *  - the few long edges of the walk (transits) are measured by a global BFS once and cached;
 *  - candidate lists (the K nearest cells to cover of each) come from the same windows.
 *
 * Search: a randomised Warnsdorff construction (BFS to the nearest cell left when stuck),
 * descended with 2-opt, Or-opt, sequential 3-opt and Lin-Kernighan chains of 2-opt moves
 * (Lin and Kernighan's greedy step rule: each step removes the longest edge it can) that
 * remove a transit (an edge longer than 1: nothing else can improve, every added edge costs
 * >= 1), driven by a work queue; then iterated local search with LOCAL kicks (segment swap and
 * reversal among near cells, ruin-and-recreate of a small area), each followed by a queue
 * descent (LK chains included) of what it touched, kept when not longer (grid distances have
 * wide plateaus) and otherwise undone over the changed range only; so a kick costs tens of
 * microseconds whatever the field's size. The kicks run in rounds; between rounds the walk is flown and re-seeded with
 * its first visits (a transit flies over cells the order visits later: free to drop there).
 *
 * Exported: sp_grid_new / sp_grid_free (per map: the window table, read-only after it is built:
 * concurrent sp_grid_plan calls on one handle are safe, each has its own scratch), sp_grid_plan (see its
 * comment). Loaded with ctypes by skypilot/planners/grid_tour.py.
 */
#include "sp_time.h"
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define R 7                 /* window radius: exact near distances up to R */
#define S (2 * R + 1)       /* window side */
#define SS (S * S)
#define DIA (2 * R * (R + 1) + 1) /* cells of the window within Manhattan distance R: the only ones a distance <= R can reach */
#ifndef GT_K
#define GT_K 12
#endif
#define K GT_K              /* candidates per node: every cell within distance 2, and more */
#define MAX_SEG 12          /* longest segment beside a transit moved as one piece */
#define SHORT_SEG 3         /* segments of any position moved into a transit */
/* Tuned at a fixed number of kicks on the bench's 64 x 64 and 100 x 100 fields (-D overrides
 * them for such experiments): LK chains (greedy step rule, below) in every descent, the
 * constructions' and every kick's (4 x fewer kicks in the same time, walks 0.4-1.1 % shorter
 * on 64 x 64 at equal CPU), and ROUNDS re-seeds (below). */
#ifndef LK_DESC
#define LK_DESC 1
#endif
#ifndef LK_KICKS
#define LK_KICKS 1
#endif
#ifndef ROUNDS
#define ROUNDS 20
#endif
/* kicks from here on are no count: the clock ends the search (an anytime plan's budget) */
#define KICKS_UNBOUNDED (1L << 40)
#ifndef P_RUIN
#define P_RUIN 0.4
#define P_SWAP 0.75
#endif
#ifndef RUIN_MIN
#define RUIN_MIN 3          /* cells a ruin takes out: RUIN_MIN .. RUIN_MAX - 1 */
#endif
#ifndef RUIN_MAX
#define RUIN_MAX 11
#endif
#define INF (1 << 20)       /* "not a near pair": never added by a move */
#define NEAR_NONE 255
#define KC 24               /* near cells kept per cell in the map handle (candidates are drawn from them) */

typedef struct {
    int W, H, N;
    uint8_t *pass; /* N: flyable */
    uint8_t *win;  /* N x DIA: BFS distances to the cells within Manhattan distance R (NEAR_NONE: not within R) */
    int dbase[S];  /* row dy + R of a diamond starts at dbase[dy + R] - (R - |dy|): entry dbase[dy + R] + dx */
    int32_t *ccand; /* N x KC: nearest flyable cells by window distance (-1 padded) */
    uint8_t *ccd;   /* N x KC: their window distances */
    /* global BFS scratch: each sp_grid_plan call has its own (a private copy of the handle's
     * struct, the tables above shared read-only), so plans on one handle may run concurrently;
     * NULL in the handle itself */
    int32_t *stamp, *queue, *parent;
    int32_t tick;
} Grid;

/* A node's edges that the current LK chain (id) added and removed: at most 2 of each (an added
 * edge stays in the walk, a removed one was in it before the chain: the closing edge (t1, t2) is
 * never removed), -1 for none. */
struct LkMark {
    uint32_t id;
    int32_t add[2], rem[2];
};

typedef struct { /* one far-distance cache entry (open addressing) */
    uint64_t key;
    int32_t val;
} Slot;

typedef struct {
    Grid *g;
    int n, m, dummy;          /* n = m + 1 nodes incl. the dummy */
    int32_t *cell;            /* node -> cell (dummy: -1) */
    int32_t *nx, *ny;         /* node -> x, y (no division in the hot distance calls) */
    int32_t *node_of;         /* cell -> node or -1 */
    int32_t *cand;            /* n x K, -1 padded */
    int32_t *cd;              /* n x K: DN(node, its candidate) (the hot loops read it, not the windows) */
    int32_t *P, *pos, *tmp;   /* the walk, positions, scratch */
    int32_t *bP;              /* backup of P at the last kept state (for undo) */
    int32_t *queue;           /* work queue of nodes */
    uint8_t *inq, *mark;
    int qh, qt;
    int lo, hi;               /* positions changed since the last keep/undo */
    int touched[8 + 2 * 16], ntouched; /* nodes around the last applied move */
    int lk;                   /* descents also try Lin-Kernighan chains of 2-opt moves */
    Slot *slots;
    uint32_t slot_mask;
    int slot_used;
    long far_bfs;
    int deep;                 /* descents also try sequential 3-opt (the first ones only) */
    struct LkMark *lkm;       /* per node: the current LK chain's added and removed edges at it */
    uint32_t lk_id;
    uint64_t rng;
} Tour;

static uint64_t next_u64(uint64_t *s) { /* splitmix64 */
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
static int rand_int(uint64_t *s, int lo, int hi) { return lo + (int)(next_u64(s) % (uint64_t)(hi - lo)); }
static double rand01(uint64_t *s) { return (double)(next_u64(s) >> 11) * (1.0 / 9007199254740992.0); }

/* ---- distances ---------------------------------------------------------------------------- */

/* Exact BFS distance between two cells over flyable cells (-1: unreachable). With par != 0 the
 * parent array holds the BFS tree (for path expansion). */
static int bfs_dist(Grid *g, int a, int b) {
    if (a == b) return 0;
    int32_t t = ++g->tick;
    if (t == INT32_MAX) { memset(g->stamp, 0, sizeof(int32_t) * (size_t)g->N); g->tick = t = 1; }
    int head = 0, tail = 0, W = g->W, H = g->H;
    g->queue[tail++] = a;
    g->stamp[a] = t;
    g->parent[a] = 0; /* distance in parent[] during the search */
    while (head < tail) {
        int c = g->queue[head++], x = c % W, y = c / W, d = g->parent[c] + 1;
        int nb[4] = {y + 1 < H ? c + W : -1, x + 1 < W ? c + 1 : -1, y > 0 ? c - W : -1, x > 0 ? c - 1 : -1};
        for (int i = 0; i < 4; i++) {
            int v = nb[i];
            if (v < 0 || !g->pass[v] || g->stamp[v] == t) continue;
            if (v == b) return d;
            g->stamp[v] = t;
            g->parent[v] = d;
            g->queue[tail++] = v;
        }
    }
    return -1;
}

static inline int DN(const Tour *t, int a, int b) { /* added edges: exact near distance, else INF */
    if (a == t->dummy || b == t->dummy) return 0;
    int dx = t->nx[b] - t->nx[a], dy = t->ny[b] - t->ny[a], md = abs(dx) + abs(dy);
    if (md > R) return INF;  /* a distance is at least the Manhattan one */
    if (md <= 1) return md;  /* 4-neighbours (most walk edges): no table read */
    int v = t->g->win[(size_t)t->cell[a] * DIA + (size_t)(t->g->dbase[dy + R] + dx)];
    return v <= R ? v : INF;
}

static int DX_far(Tour *t, int a, int b);
static inline int DX(Tour *t, int a, int b) { /* any edge: exact (far ones by BFS, cached) */
    int v = DN(t, a, b);
    return v < INF ? v : DX_far(t, a, b);
}

static int DX_far(Tour *t, int a, int b) {
    if (a == t->dummy || b == t->dummy) return 0;
    int ca = t->cell[a], cb = t->cell[b];
    if (ca > cb) { int x = ca; ca = cb; cb = x; }
    uint64_t key = ((uint64_t)(uint32_t)ca << 32) | (uint32_t)cb;
    uint32_t h = (uint32_t)((key * 0x9E3779B97F4A7C15ull) >> 40) & t->slot_mask;
    while (t->slots[h].key != UINT64_MAX) {
        if (t->slots[h].key == key) return t->slots[h].val;
        h = (h + 1) & t->slot_mask;
    }
    int d = bfs_dist(t->g, ca, cb);
    if (d < 0) d = INF; /* the caller only passes connected cells; keep the sum finite */
    t->far_bfs++;
    if ((uint32_t)t->slot_used * 2 > t->slot_mask) { /* half full: start over (rare) */
        for (uint32_t i = 0; i <= t->slot_mask; i++) t->slots[i].key = UINT64_MAX;
        t->slot_used = 0;
        h = (uint32_t)((key * 0x9E3779B97F4A7C15ull) >> 40) & t->slot_mask;
    }
    t->slots[h].key = key;
    t->slots[h].val = d;
    t->slot_used++;
    return d;
}

/* ---- the map: window tables ----------------------------------------------------------------- */

void sp_grid_free(void *p) {
    Grid *g = p;
    if (!g) return;
    free(g->pass);
    free(g->win);
    free(g->ccand);
    free(g->ccd);
    free(g->stamp);
    free(g->queue);
    free(g->parent);
    free(g);
}

/* The whole window's BFS from cell c into w (distances beyond R too), its cells in BFS order in
 * q; returns how many. For the few cells with fewer than KC cells within R (pockets, corridors):
 * their nearest-cell lists go on into the window (kicks draw from them). */
static int win_bfs_full(const Grid *g, int c, uint8_t *w, int *q) {
    int W = g->W, H = g->H, cx = c % W, cy = c / W, head = 0, tail = 0;
    memset(w, NEAR_NONE, SS);
    w[R * S + R] = 0;
    q[tail++] = R * S + R;
    while (head < tail) {
        int l = q[head++], lx = l % S, ly = l / S, d = w[l];
        static const int mx[4] = {0, 1, 0, -1}, my[4] = {1, 0, -1, 0};
        for (int i = 0; i < 4; i++) {
            int nx = lx + mx[i], ny = ly + my[i];
            if (nx < 0 || nx >= S || ny < 0 || ny >= S) continue;
            int gx = cx + nx - R, gy = cy + ny - R;
            if (gx < 0 || gx >= W || gy < 0 || gy >= H || !g->pass[gy * W + gx]) continue;
            int nl = ny * S + nx;
            if (w[nl] != NEAR_NONE) continue;
            w[nl] = (uint8_t)(d + 1);
            q[tail++] = nl;
        }
    }
    return tail;
}

/* A map handle (NULL: bad input or out of memory): pass = W x H flyable flags, row-major from
 * the south edge (index y * W + x). Builds the window table: one small BFS per flyable cell. */
void *sp_grid_new(int W, int H, const uint8_t *pass) {
    if (W < 1 || H < 1 || pass == NULL || (long)W * (long)H > (1L << 26)) return NULL;
    Grid *g = calloc(1, sizeof(Grid));
    if (!g) return NULL;
    g->W = W, g->H = H, g->N = W * H;
    size_t N = (size_t)g->N;
    g->pass = malloc(N);
    g->win = malloc(N * DIA);
    for (int k = 0, at = 0; k < S; k++) { /* diamond rows: width 2 (R - |dy|) + 1 */
        int h = R - abs(k - R);
        g->dbase[k] = at + h;
        at += 2 * h + 1;
    }
    g->ccand = malloc(N * KC * sizeof(int32_t));
    g->ccd = malloc(N * KC);
    if (!g->pass || !g->win || !g->ccand || !g->ccd) { sp_grid_free(g); return NULL; }
    for (size_t i = 0; i < N; i++) g->pass[i] = pass[i] ? 1 : 0;
    /* the flyable flags with a border of 0 (no bounds checks below); a BFS to depth R never
     * leaves the window (|dx| + |dy| <= R), and entries beyond R are never read as distances */
    int PW = W + 2;
    uint8_t *pad = calloc((size_t)PW * (size_t)(H + 2), 1);
    if (!pad) { sp_grid_free(g); return NULL; }
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) pad[(y + 1) * PW + x + 1] = g->pass[y * W + x];
    int q[SS], qp[SS];
    uint8_t w[SS]; /* one cell's window, then copied into its diamond */
    const int loff[4] = {S, 1, -S, -1}, poff[4] = {PW, 1, -PW, -1};
    for (int c = 0; c < g->N; c++) {
        uint8_t *dia = g->win + (size_t)c * DIA;
        memset(dia, NEAR_NONE, DIA);
        if (!g->pass[c]) continue;
        memset(w, NEAR_NONE, SS);
        int cx = c % W, cy = c / W, head = 0, tail = 0;
        w[R * S + R] = 0;
        q[tail] = R * S + R;
        qp[tail++] = (cy + 1) * PW + cx + 1;
        while (head < tail) {
            int l = q[head], lp = qp[head++], d = w[l];
            if (d == R) break; /* BFS order: the rest are at R too */
            for (int i = 0; i < 4; i++) {
                int nl = l + loff[i], np = lp + poff[i];
                if (!pad[np] || w[nl] != NEAR_NONE) continue;
                w[nl] = (uint8_t)(d + 1);
                q[tail] = nl;
                qp[tail++] = np;
            }
        }
        if (tail < KC + 1) tail = win_bfs_full(g, c, w, q);
        /* BFS order is distance order: the first KC cells reached are the nearest */
        int32_t *cc = g->ccand + (size_t)c * KC;
        uint8_t *ccd = g->ccd + (size_t)c * KC;
        for (int i = 0; i < KC; i++) {
            if (i + 1 < tail) {
                int l = q[i + 1];
                cc[i] = (cy + l / S - R) * W + (cx + l % S - R);
                ccd[i] = w[l];
            } else {
                cc[i] = -1;
                ccd[i] = NEAR_NONE;
            }
        }
        for (int dy = -R; dy <= R; dy++)
            for (int dx = -(R - abs(dy)); dx <= R - abs(dy); dx++) {
                uint8_t v = w[(dy + R) * S + dx + R];
                dia[g->dbase[dy + R] + dx] = v <= R ? v : NEAR_NONE;
            }
    }
    free(pad);
    for (int c = 0; c < g->N; c++)
        if (!g->pass[c])
            for (int i = 0; i < KC; i++) g->ccand[(size_t)c * KC + i] = -1;
    return g;
}

/* ---- walk edits (array representation; every edit records its changed range) ------------- */

static void touch_range(Tour *t, int a, int b) {
    if (a < t->lo) t->lo = a;
    if (b > t->hi) t->hi = b;
}

static void reindex(Tour *t, int a, int b) {
    for (int i = a; i <= b; i++) t->pos[t->P[i]] = i;
}

static void do_reverse(Tour *t, int i, int j) {
    int a = i, b = j;
    int32_t *P = t->P, *pos = t->pos;
    for (; a < b; a++, b--) { /* swap and reindex in one pass */
        int32_t x = P[a], y = P[b];
        P[a] = y;
        pos[y] = a;
        P[b] = x;
        pos[x] = b;
    }
    if (a == b) pos[P[a]] = a;
    touch_range(t, i, j);
}

/* Move P[s..e] to sit between P[q] and P[q+1] (q < s-1 or q > e), reversed if rev. */
static void do_move(Tour *t, int s, int e, int q, int rev) {
    int32_t *P = t->P, *T = t->tmp;
    int len = e - s + 1;
    for (int k = 0; k < len; k++) T[k] = rev ? P[e - k] : P[s + k];
    if (q > e) {
        memmove(P + s, P + e + 1, sizeof(int32_t) * (size_t)(q - e));
        memcpy(P + q - len + 1, T, sizeof(int32_t) * (size_t)len);
        reindex(t, s, q);
        touch_range(t, s, q);
    } else {
        memmove(P + q + 1 + len, P + q + 1, sizeof(int32_t) * (size_t)(s - q - 1));
        memcpy(P + q + 1, T, sizeof(int32_t) * (size_t)len);
        reindex(t, q + 1, e);
        touch_range(t, q + 1, e);
    }
}

static void set_touched(Tour *t, int a, int b, int c, int d, int e, int f) {
    int v[6] = {a, b, c, d, e, f};
    t->ntouched = 0;
    for (int i = 0; i < 6; i++)
        if (v[i] >= 0) t->touched[t->ntouched++] = v[i];
}

/* ---- moves: each returns the (negative) change it applied, or 0 --------------------------- */

/* 2-opt removing edges k and l (either order). */
static int try_2opt(Tour *t, int k, int l) {
    int32_t *P = t->P;
    int n = t->n, a = P[k], b = P[k + 1];
    if (l >= k + 2 && l <= n - 2) {
        int c = P[l], d = P[l + 1];
        int delta = DN(t, a, c) + DN(t, b, d) - DX(t, a, b) - DX(t, c, d);
        if (delta < 0) { do_reverse(t, k + 1, l); set_touched(t, a, b, c, d, -1, -1); return delta; }
    } else if (l >= 0 && l + 2 <= k) {
        int c = P[l], d = P[l + 1];
        int delta = DN(t, c, a) + DN(t, d, b) - DX(t, c, d) - DX(t, a, b);
        if (delta < 0) { do_reverse(t, l + 1, k); set_touched(t, a, b, c, d, -1, -1); return delta; }
    }
    return 0;
}

/* Or-opt (b): P[s..e] (1..SHORT_SEG cells, anywhere) into transit k (of length L), either way round. */
static int try_into_transit(Tour *t, int k, int L, int s, int e) {
    int32_t *P = t->P;
    int n = t->n;
    if (s < 1 || e > n - 2 || e < s || e - s >= SHORT_SEG || (k >= s - 1 && k <= e)) return 0;
    int a = P[k], b = P[k + 1];
    int ps = P[s], pe = P[e], pre = P[s - 1], post = P[e + 1];
    int gain = DX(t, pre, ps) + DX(t, pe, post) - DN(t, pre, post);
    if (gain <= 0) return 0;
    int f = DN(t, a, ps) + DN(t, pe, b) - L - gain;
    if (f < 0) { do_move(t, s, e, k, 0); set_touched(t, a, b, ps, pe, pre, post); return f; }
    int r = DN(t, a, pe) + DN(t, ps, b) - L - gain;
    if (r < 0) { do_move(t, s, e, k, 1); set_touched(t, a, b, ps, pe, pre, post); return r; }
    return 0;
}

/* Or-opt (a): a segment right after / before transit k moves next to a near cell of one of its
 * ends (either side of it, either way round). */
static int oropt_beside(Tour *t, int k) {
    int n = t->n;
    int32_t *P = t->P, *pos = t->pos;
    for (int side = 0; side < 2; side++) {
        for (int len = 1; len <= MAX_SEG; len++) {
            int s, e;
            if (side == 0) { s = k + 1; e = s + len - 1; }
            else { e = k; s = e - len + 1; }
            if (s < 1 || e > n - 2) break;
            int ps = P[s], pe = P[e], pre = P[s - 1], post = P[e + 1];
            int gain = DX(t, pre, ps) + DX(t, pe, post) - DN(t, pre, post);
            if (gain <= 1) continue; /* re-inserting costs at least 1 */
            for (int endi = 0; endi < 2; endi++) {
                int end = endi ? pe : ps, other = endi ? ps : pe;
                const int32_t *cl = t->cand + (size_t)end * K;
                for (int ci = 0; ci < K && cl[ci] >= 0; ci++) {
                    int cc = cl[ci], q = pos[cc];
                    if (q >= s - 1 && q <= e) continue;
                    int dce = t->cd[(size_t)end * K + ci];
                    if (dce >= gain) break; /* sorted lists: nothing nearer follows */
                    if (q <= n - 2) { /* cc precedes: cc, end .. other, P[q+1] */
                        int nx = P[q + 1];
                        int delta = dce + DN(t, other, nx) - DX(t, cc, nx) - gain;
                        if (delta < 0) { do_move(t, s, e, q, end != ps); set_touched(t, cc, nx, ps, pe, pre, post); return delta; }
                    }
                    if (q >= 1 && (q - 1 < s - 1 || q - 1 > e)) { /* cc follows: P[q-1], other .. end, cc */
                        int pv = P[q - 1];
                        int delta = DN(t, pv, other) + dce - DX(t, pv, cc) - gain;
                        if (delta < 0) { do_move(t, s, e, q - 1, end != pe); set_touched(t, pv, cc, ps, pe, pre, post); return delta; }
                    }
                }
            }
        }
    }
    return 0;
}

/* 3-opt on the open walk: remove edges e1 < e2 < e3, put the two middle segments back in
 * either order, either way round (7 reconnections); the best change if improving, applied. */
static int try_3opt_at(Tour *t, int e1, int e2, int e3) {
    int32_t *P = t->P;
    int A = P[e1], s1 = P[e1 + 1], l1 = P[e2], s2 = P[e2 + 1], l2 = P[e3], Z = P[e3 + 1];
    int removed = DX(t, A, s1) + DX(t, l1, s2) + DX(t, l2, Z);
    int best = 0, bt = -1;
    for (int type = 1; type < 8; type++) { /* bit 0: swap order, bit 1: rev first, bit 2: rev second */
        int swap = type & 1, rx = (type >> 1) & 1, ry = (type >> 2) & 1;
        int xf = swap ? s2 : s1, xl = swap ? l2 : l1, yf = swap ? s1 : s2, yl = swap ? l1 : l2;
        if (rx) { int q = xf; xf = xl; xl = q; }
        if (ry) { int q = yf; yf = yl; yl = q; }
        int d = DN(t, A, xf) + DN(t, xl, yf) + DN(t, yl, Z) - removed;
        if (d < best) { best = d; bt = type; }
    }
    if (bt < 0) return 0;
    int swap = bt & 1, rx = (bt >> 1) & 1, ry = (bt >> 2) & 1, w = 0;
    int xs = swap ? e2 + 1 : e1 + 1, xe = swap ? e3 : e2, ys = swap ? e1 + 1 : e2 + 1, ye = swap ? e2 : e3;
    for (int q = 0; q <= xe - xs; q++) t->tmp[w++] = rx ? P[xe - q] : P[xs + q];
    for (int q = 0; q <= ye - ys; q++) t->tmp[w++] = ry ? P[ye - q] : P[ys + q];
    memcpy(P + e1 + 1, t->tmp, sizeof(int32_t) * (size_t)w);
    reindex(t, e1 + 1, e3);
    touch_range(t, e1 + 1, e3);
    set_touched(t, A, s1, l1, s2, l2, Z);
    return best;
}

/* Sequential 3-opt from transit k (Lin-Kernighan's gain rule prunes): the first added edge
 * joins an end of k to a near cell x and is shorter than k; the second joins the free end f of
 * an edge at x to a near cell y and keeps the running gain positive; the edges at y close it. */
static int try_3opt(Tour *t, int k) {
    int32_t *P = t->P, *pos = t->pos;
    int n = t->n, a = P[k], b = P[k + 1], L = DX(t, a, b), d;
    for (int which = 0; which < 2; which++) {
        int end = which ? b : a;
        if (end == t->dummy) continue;
        const int32_t *cl = t->cand + (size_t)end * K;
        for (int ci = 0; ci < K && cl[ci] >= 0; ci++) {
            int x = cl[ci], dx = t->cd[(size_t)end * K + ci];
            if (dx >= L) break; /* lists are sorted by distance */
            for (int e2 = pos[x] - 1; e2 <= pos[x]; e2++) {
                if (e2 < 0 || e2 > n - 2 || e2 == k) continue;
                int u2 = P[e2], v2 = P[e2 + 1], f = u2 == x ? v2 : u2;
                if (f == t->dummy) continue;
                int g = L - dx + DX(t, u2, v2);
                const int32_t *cf = t->cand + (size_t)f * K;
                for (int cj = 0; cj < K && cf[cj] >= 0; cj++) {
                    int y = cf[cj];
                    if (t->cd[(size_t)f * K + cj] >= g) break;
                    for (int e3 = pos[y] - 1; e3 <= pos[y]; e3++) {
                        if (e3 < 0 || e3 > n - 2 || e3 == k || e3 == e2) continue;
                        int p1 = k, p2 = e2, p3 = e3, q;
                        if (p1 > p2) { q = p1; p1 = p2; p2 = q; }
                        if (p2 > p3) { q = p2; p2 = p3; p3 = q; }
                        if (p1 > p2) { q = p1; p1 = p2; p2 = q; }
                        if ((d = try_3opt_at(t, p1, p2, p3)) < 0) return d;
                    }
                }
            }
        }
    }
    return 0;
}


/* ---- Lin-Kernighan chains of 2-opt moves, greedy step rule ------------------------------ */

#ifndef LK_DEPTH
#define LK_DEPTH 40     /* steps of one chain */
#endif
#ifndef LK_MAXREV
#define LK_MAXREV 1000  /* longest reversal a step makes (100 lost most of the gain: measured) */
#endif

/* The walk is a cycle closed by the fixed edge (dummy, start). A chain from t1 (edge (t1, t2)
 * removed, t2 on side o of t1: +1 next, -1 previous; G = removed - added so far): each step
 * adds (t2, t3) for a near t3 with d(t2, t3) < G, removes (t3, t4) (t4 the neighbour of t3 that
 * keeps the walk one piece) by one reversal, and t4 is the next t2. Of all such t3 it takes the
 * one with the largest d(t3, t4) - d(t2, t3) (Lin and Kernighan's rule: the chain goes for the
 * transits it can remove; random ties), never removing an edge it added nor adding one it
 * removed. It goes on while G exceeds the best gain of a closing (t1, t4) seen, then rolls back
 * to that closing (or all the way). Measured against breadth-first chains of nearest t3s
 * (breadth 5 / 3 / 2 / 1, depth 6, reversals up to 100): on 64 x 64 at equal CPU the walks
 * after the kicks are 0.4-1.1 % shorter; they remove long transits through many steps that
 * each add an edge of length 2 or 3. Returns the (negative) change, or 0 (walk unchanged). */
static inline void lk_note(Tour *t, int v, uint32_t id, int other, int removed) {
    struct LkMark *mk = &t->lkm[v];
    if (mk->id != id) { mk->id = id; mk->add[0] = mk->add[1] = mk->rem[0] = mk->rem[1] = -1; }
    int32_t *e = removed ? mk->rem : mk->add;
    e[e[0] >= 0] = other;
}
static inline int lk_is(const Tour *t, int v, uint32_t id, int other, int removed) {
    const struct LkMark *mk = &t->lkm[v];
    if (mk->id != id) return 0;
    const int32_t *e = removed ? mk->rem : mk->add;
    return e[0] == other || e[1] == other;
}

static int lk_chain(Tour *t, int t1, int t2, int o, int G) {
    int32_t *P = t->P;
    int n = t->n, ri[LK_DEPTH], rj[LK_DEPTH], add_a[LK_DEPTH], add_b[LK_DEPTH], rem_a[LK_DEPTH + 1], rem_b[LK_DEPTH + 1];
    int steps = 0, best = 0, bgain = 0;
    rem_a[0] = t1;
    rem_b[0] = t2;
    uint32_t id = ++t->lk_id; /* tabu: the chain's edges at each node, by this id */
    if (id == UINT32_MAX) { memset(t->lkm, 0, sizeof(struct LkMark) * (size_t)t->n); t->lk_id = id = 1; }
    lk_note(t, t1, id, t2, 1);
    lk_note(t, t2, id, t1, 1);
    for (; steps < LK_DEPTH && t2 != t->dummy;) {
        const int32_t *cl = t->cand + (size_t)t2 * K;
        int bs = INT32_MIN, bt3 = -1, bt4 = -1, bi = 0, bj = 0, bno = 0, bd23 = 0, bd34 = 0;
        for (int ci = 0; ci < K + 1; ci++) {
            int t3 = ci < K ? cl[ci] : t->dummy; /* the dummy last: the walk's end is free */
            if (t3 < 0) { ci = K - 1; continue; }
            int d23 = ci < K ? t->cd[(size_t)t2 * K + ci] : 0;
            if (d23 >= G) { if (ci < K) { ci = K - 1; continue; } break; } /* sorted: none nearer follows */
            if (t3 == t1) continue;
            int a = t->pos[t1], c = t->pos[t3], t4, i, j, no;
            if (o > 0) {
                if (c > a + 2) { t4 = P[c - 1]; i = a + 1; j = c - 1; no = 1; }
                else if (c < a && c >= 1) { t4 = P[c - 1]; i = c; j = a; no = -1; }
                else continue;
            } else {
                if (c < a - 2) { t4 = P[c + 1]; i = c + 1; j = a - 1; no = -1; }
                else if (c > a && c <= n - 2) { t4 = P[c + 1]; i = a; j = c; no = 1; }
                else continue;
            }
            if (j - i > LK_MAXREV) continue;
            /* (t3, t4) is not an edge the chain added, (t2, t3) not one it removed */
            if (lk_is(t, t3, id, t4, 0) || lk_is(t, t3, id, t2, 1)) continue;
            int d34 = DX(t, t3, t4), sc = 4 * (d34 - d23) - (j - i > 50) + (int)(next_u64(&t->rng) & 3);
            if (sc > bs) { bs = sc; bt3 = t3; bt4 = t4; bi = i; bj = j; bno = no; bd23 = d23; bd34 = d34; }
        }
        if (bt3 < 0) break;
        do_reverse(t, bi, bj);
        ri[steps] = bi;
        rj[steps] = bj;
        add_a[steps] = t2;
        add_b[steps] = bt3;
        steps++;
        rem_a[steps] = bt3;
        rem_b[steps] = bt4;
        lk_note(t, t2, id, bt3, 0);
        lk_note(t, bt3, id, t2, 0);
        lk_note(t, bt3, id, bt4, 1);
        lk_note(t, bt4, id, bt3, 1);
        G += bd34 - bd23;
        int gain = G - DN(t, t1, bt4);
        if (gain > bgain) { bgain = gain; best = steps; }
        if (G <= bgain) break;
        t2 = bt4;
        o = bno;
    }
    while (steps > best) { steps--; do_reverse(t, ri[steps], rj[steps]); }
    if (best == 0) return 0;
    int cap = (int)(sizeof t->touched / sizeof t->touched[0]);
    t->ntouched = 0;
    t->touched[t->ntouched++] = t1;
    for (int q = 0; q < best && t->ntouched + 4 <= cap; q++) {
        t->touched[t->ntouched++] = add_a[q];
        t->touched[t->ntouched++] = add_b[q];
        t->touched[t->ntouched++] = rem_a[q + 1];
        t->touched[t->ntouched++] = rem_b[q + 1];
    }
    return -bgain;
}

/* An LK chain breaking edge k (both ends tried as t1). */
static int try_lk(Tour *t, int k) {
    int32_t *P = t->P;
    int a = P[k], b = P[k + 1], L = DX(t, a, b), d;
    if (L <= 1) return 0;
    for (int which = 0; which < 2; which++) {
        int t1 = which ? b : a, t2 = which ? a : b;
        if (t1 == t->dummy) continue;
        if ((d = lk_chain(t, t1, t2, which ? -1 : 1, L)) < 0) return d;
    }
    return 0;
}

/* One improving move that removes edge k (a transit, or the free end), applied (first
 * improvement); 0 if none. Only moves adding edges to near neighbours (candidate lists), plus
 * the tail reversal (the walk may end anywhere), so a check costs the same on any field. */
static int improve_near(Tour *t, int k) {
    int n = t->n;
    int32_t *P = t->P, *pos = t->pos;
    int a = P[k], b = P[k + 1];
    int L = DX(t, a, b), d;
    if (L == 1) return 0;
    if ((d = try_2opt(t, k, n - 2)) < 0) return d;
    for (int ci = 0; ci < K; ci++) { /* new edge (a, ca): ca = P[l] (sorted lists: the near ones) */
        int ca = t->cand[(size_t)a * K + ci];
        if (ca < 0 || t->cd[(size_t)a * K + ci] >= L) break;
        if ((d = try_2opt(t, k, pos[ca])) < 0) return d;
    }
    for (int ci = 0; ci < K && b != t->dummy; ci++) { /* new edge (b, cb): cb = P[l + 1] */
        int cb = t->cand[(size_t)b * K + ci];
        if (cb < 0 || t->cd[(size_t)b * K + ci] >= L) break;
        if ((d = try_2opt(t, k, pos[cb] - 1)) < 0) return d;
    }
    if ((d = oropt_beside(t, k)) < 0) return d;
    for (int ci = 0; ci < K; ci++) {
        for (int which = 0; which < 2; which++) {
            int owner = which ? b : a;
            if (owner == t->dummy) continue;
            int x = t->cand[(size_t)owner * K + ci];
            if (x < 0 || t->cd[(size_t)owner * K + ci] >= L) continue; /* sorted: only cells nearer than the transit */
            int j = pos[x];
            for (int len = 1; len <= SHORT_SEG; len++) { /* x first, then x last (the same segment at len 1) */
                if ((d = try_into_transit(t, k, L, j, j + len - 1)) < 0) return d;
                if (len > 1 && (d = try_into_transit(t, k, L, j - len + 1, j)) < 0) return d;
            }
        }
    }
    if (t->deep && (d = try_3opt(t, k)) < 0) return d;
    if (t->lk && (d = try_lk(t, k)) < 0) return d;
    return 0;
}

/* ---- queue descent ------------------------------------------------------------------------ */

static void push(Tour *t, int v) {
    if (v < 0 || v >= t->n || t->inq[v]) return;
    t->inq[v] = 1;
    t->queue[t->qt] = v;
    t->qt = (t->qt + 1) % (t->n + 1);
}

static int pop(Tour *t) {
    if (t->qh == t->qt) return -1;
    int v = t->queue[t->qh];
    t->qh = (t->qh + 1) % (t->n + 1);
    t->inq[v] = 0;
    return v;
}

/* Improve around the queued nodes until the queue is empty (or the deadline); the change. */
static long descend(Tour *t, double deadline) {
    long total = 0;
    int it = 0, v;
    while ((v = pop(t)) >= 0) {
        if ((++it & 7) == 0 && sp_now() > deadline) { /* an LK step costs microseconds: check often */
            while (pop(t) >= 0) {}
            break;
        }
        for (int side = 0; side < 2; side++) {
            int k = t->pos[v] - side; /* edge after v, then edge before v */
            if (k < 0 || k > t->n - 2) continue;
            int d = improve_near(t, k);
            if (d < 0) {
                total += d;
                for (int i = 0; i < t->ntouched; i++) push(t, t->touched[i]);
                push(t, v);
                break;
            }
        }
    }
    return total;
}

static long walk_len(Tour *t) {
    long L = 0;
    for (int i = 0; i + 1 < t->n; i++) L += DX(t, t->P[i], t->P[i + 1]);
    return L;
}

static void queue_transits(Tour *t) {
    for (int i = 0; i + 1 < t->n; i++)
        if (DX(t, t->P[i], t->P[i + 1]) != 1) { push(t, t->P[i]); push(t, t->P[i + 1]); }
}

/* ---- construction ------------------------------------------------------------------------- */

static int unvisited_nbrs(const Tour *t, int cellc, const uint8_t *left) {
    const Grid *g = t->g;
    int x = cellc % g->W, y = cellc / g->W, k = 0;
    int nb[4] = {y + 1 < g->H ? cellc + g->W : -1, x + 1 < g->W ? cellc + 1 : -1, y > 0 ? cellc - g->W : -1, x > 0 ? cellc - 1 : -1};
    for (int i = 0; i < 4; i++) {
        int v = nb[i];
        if (v >= 0 && t->node_of[v] >= 0 && left[t->node_of[v]]) k++;
    }
    return k;
}

/* Randomised Warnsdorff walk over the nodes: the unvisited 4-neighbour with fewest unvisited
 * neighbours (ties: a turn, then at random); when stuck, BFS to the nearest unvisited
 * node (fewest unvisited neighbours among the nearest). */
static void greedy(Tour *t, int jitter) {
    Grid *g = t->g;
    int m = t->m, W = g->W, H = g->H;
    uint8_t *left = t->mark;
    memset(left, 1, (size_t)m);
    left[0] = 0;
    int cur = 0, dir = -1;
    t->P[0] = 0;
    for (int step = 1; step < m; step++) {
        int c = t->cell[cur], x = c % W, y = c / W, best = -1, bdir = -1;
        double bk = 1e18;
        int nb[4] = {y + 1 < H ? c + W : -1, x + 1 < W ? c + 1 : -1, y > 0 ? c - W : -1, x > 0 ? c - 1 : -1};
        for (int i = 0; i < 4; i++) {
            int v = nb[i];
            if (v < 0 || t->node_of[v] < 0 || !left[t->node_of[v]]) continue;
            /* ties: turn rather than go straight (measured: shorter walks after the search on
             * all four bench families at a fixed number of kicks) */
            double key = unvisited_nbrs(t, v, left) + (i == dir ? 0.25 : 0.0) + (jitter ? 0.6 * rand01(&t->rng) : 0.0);
            if (key < bk) { bk = key; best = t->node_of[v]; bdir = i; }
        }
        if (best < 0) { /* stuck: the nearest unvisited node by BFS over flyable cells */
            int32_t tk = ++g->tick;
            int head = 0, tail = 0, found_d = -1;
            g->queue[tail++] = c;
            g->stamp[c] = tk;
            g->parent[c] = 0;
            while (head < tail) {
                int u = g->queue[head++], ux = u % W, uy = u / W, d = g->parent[u];
                if (found_d >= 0 && d >= found_d) break;
                int nb2[4] = {uy + 1 < H ? u + W : -1, ux + 1 < W ? u + 1 : -1, uy > 0 ? u - W : -1, ux > 0 ? u - 1 : -1};
                for (int i = 0; i < 4; i++) {
                    int v = nb2[i];
                    if (v < 0 || !g->pass[v] || g->stamp[v] == tk) continue;
                    g->stamp[v] = tk;
                    g->parent[v] = d + 1;
                    g->queue[tail++] = v;
                    int nv = t->node_of[v];
                    if (nv >= 0 && left[nv]) {
                        double key = unvisited_nbrs(t, v, left) + (jitter ? 0.6 * rand01(&t->rng) : 0.0);
                        if (found_d < 0 || key < bk) { bk = key; best = nv; }
                        found_d = d + 1;
                    }
                }
            }
            bdir = -1;
            if (best < 0) { /* unreachable (the caller checks): append the rest in order */
                for (int j = 0; j < m; j++)
                    if (left[j]) { left[j] = 0; t->P[step++] = j; }
                break;
            }
        }
        left[best] = 0;
        t->P[step] = best;
        cur = best;
        dir = bdir;
    }
    t->P[m] = t->dummy;
}

/* ---- kicks -------------------------------------------------------------------------------- */

/* A kick's centre: a cell at (or near) the first transit after a random place in the walk.
 * Only transits can be improved away, and a kick far from any is undone by the descent. */
static int rand_node(Tour *t) {
    int p = rand_int(&t->rng, 1, t->m), q = p;
    while (q < t->n - 2 && DX(t, t->P[q], t->P[q + 1]) == 1) q++;
    if (q >= t->n - 2) q = p;
    int v = t->P[q + (int)(next_u64(&t->rng) & 1)];
    if (v == t->dummy || v == 0) v = t->P[p];
    if (next_u64(&t->rng) & 1) {
        const int32_t *cl = t->cand + (size_t)v * K;
        int c = cl[rand_int(&t->rng, 0, 4)];
        if (c > 0) v = c;
    }
    return v;
}

static int near_of(Tour *t, int v) {
    const int32_t *cl = t->cand + (size_t)v * K;
    int cnt = 0;
    while (cnt < K && cl[cnt] >= 0) cnt++;
    return cnt ? cl[rand_int(&t->rng, 0, cnt)] : -1;
}

/* Segment swap among three near cells: P[..i] P[j+1..k] P[i+1..j] P[k+1..]. */
static long kick_swap(Tour *t) {
    int x = rand_node(t), y = near_of(t, x), z = y >= 0 ? near_of(t, (next_u64(&t->rng) & 1) ? x : y) : -1;
    if (y < 0 || z < 0) return 0;
    int p[3] = {t->pos[x], t->pos[y], t->pos[z]};
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2 - a; b++)
            if (p[b] > p[b + 1]) { int s = p[b]; p[b] = p[b + 1]; p[b + 1] = s; }
    int i = p[0], j = p[1], k = p[2];
    if (j <= i || k <= j || k > t->n - 2) return 0;
    int32_t *P = t->P;
    long delta = (long)DX(t, P[i], P[j + 1]) + DX(t, P[k], P[i + 1]) + DX(t, P[j], P[k + 1]) - DX(t, P[i], P[i + 1]) - DX(t, P[j], P[j + 1]) - DX(t, P[k], P[k + 1]);
    int w = 0;
    for (int q = j + 1; q <= k; q++) t->tmp[w++] = P[q];
    for (int q = i + 1; q <= j; q++) t->tmp[w++] = P[q];
    memcpy(P + i + 1, t->tmp, sizeof(int32_t) * (size_t)w);
    reindex(t, i + 1, k);
    touch_range(t, i + 1, k);
    int v[6] = {P[i], P[i + 1], P[i + k - j], P[i + k - j + 1], P[k], P[k + 1]};
    for (int q = 0; q < 6; q++) push(t, v[q]);
    return delta;
}

/* Reverse the stretch between two near cells (a 2-opt that may lengthen). */
static long kick_reverse(Tour *t) {
    int x = rand_node(t), y = near_of(t, x);
    if (y < 0) return 0;
    int i = t->pos[x], j = t->pos[y];
    if (i > j) { int s = i; i = j; j = s; }
    if (j - i < 2 || j > t->n - 2) return 0;
    int32_t *P = t->P;
    int a = P[i], b = P[i + 1], c = P[j], d = P[j + 1];
    long delta = (long)DX(t, a, c) + DX(t, b, d) - DX(t, a, b) - DX(t, c, d);
    do_reverse(t, i + 1, j);
    push(t, a); push(t, b); push(t, c); push(t, d);
    return delta;
}

/* Ruin an area, one cell at a time: a random cell and some of its near cells each leave the
 * walk and go back where they lengthen it least among the edges at their near cells (ties at
 * random, never where it was). One cell moves by a shift between its old and new place only,
 * so the kick stays local on any field (a remove-all-then-insert ruin shifts the whole tail). */
static long kick_ruin(Tour *t) {
    int want = rand_int(&t->rng, RUIN_MIN, RUIN_MAX), got = 0, out[32];
    out[got++] = rand_node(t);
    t->mark[out[0]] = 1;
    for (int tries = 0; got < want && tries < 4 * want; tries++) {
        int v = near_of(t, out[rand_int(&t->rng, 0, got)]);
        if (v <= 0 || t->mark[v]) continue;
        t->mark[v] = 1;
        out[got++] = v;
    }
    for (int q = 0; q < got; q++) t->mark[out[q]] = 0;
    int32_t *P = t->P;
    long delta = 0;
    for (int q = 0; q < got; q++) {
        int x = out[q], p = t->pos[x];
        int pre = P[p - 1], post = P[p + 1]; /* p >= 1 (not the start), p <= n - 2 (not the dummy) */
        int gain = DX(t, pre, x) + DX(t, x, post) - DX(t, pre, post);
        int bq = -1, bc = INF;
        double bk = 1e18;
        const int32_t *cl = t->cand + (size_t)x * K;
        for (int ci = 0; ci < K && cl[ci] >= 0; ci++) {
            int y = cl[ci], py = t->pos[y];
            for (int e = py - 1; e <= py; e++) { /* edge (e, e+1) at y, not touching x */
                if (e < 0 || e + 1 > t->n - 1 || e == p - 1 || e == p) continue;
                int u = P[e], v = P[e + 1];
                int c = DN(t, u, x) + DN(t, x, v) - DX(t, u, v);
                double key = c + 0.9 * rand01(&t->rng);
                if (c < INF / 2 && key < bk) { bk = key; bc = c; bq = e; }
            }
        }
        if (bq < 0) continue;
        delta += bc - gain;
        do_move(t, p, p, bq, 0);
        push(t, pre); push(t, post); push(t, x); push(t, P[t->pos[x] - 1]); push(t, P[t->pos[x] + 1]);
    }
    return delta;
}

/* ---- keep / undo -------------------------------------------------------------------------- */

static void keep(Tour *t) {
    if (t->hi >= t->lo) memcpy(t->bP + t->lo, t->P + t->lo, sizeof(int32_t) * (size_t)(t->hi - t->lo + 1));
    t->lo = t->n;
    t->hi = -1;
}

static void undo(Tour *t) {
    if (t->hi >= t->lo) {
        memcpy(t->P + t->lo, t->bP + t->lo, sizeof(int32_t) * (size_t)(t->hi - t->lo + 1));
        reindex(t, t->lo, t->hi);
    }
    t->lo = t->n;
    t->hi = -1;
}

static void keep_all(Tour *t) {
    memcpy(t->bP, t->P, sizeof(int32_t) * (size_t)t->n);
    t->lo = t->n;
    t->hi = -1;
}

/* ---- expansion: the order into flown cells ----------------------------------------------- */

/* Cells flown (start excluded) visiting the order in turn through shortest paths; a cell
 * already flown over on the way is not flown to again (never longer: triangle inequality).
 * Returns the length, or -3 if out_cap is too small. */
static long expand(Tour *t, int32_t *out, long out_cap) {
    Grid *g = t->g;
    int W = g->W, H = g->H;
    uint8_t *done = t->mark;
    memset(done, 0, (size_t)t->n);
    done[0] = 1;
    long L = 0;
    int cur = t->cell[0];
    for (int i = 1; i < t->n; i++) {
        int v = t->P[i];
        if (v == t->dummy || done[v]) continue;
        int target = t->cell[v];
        /* BFS from target back towards cur, so the parent chain runs cur -> target */
        int32_t tk = ++g->tick;
        int head = 0, tail = 0, hit = 0;
        g->queue[tail++] = target;
        g->stamp[target] = tk;
        g->parent[target] = -1;
        while (head < tail && !hit) {
            int u = g->queue[head++], ux = u % W, uy = u / W;
            int nb[4] = {uy + 1 < H ? u + W : -1, ux + 1 < W ? u + 1 : -1, uy > 0 ? u - W : -1, ux > 0 ? u - 1 : -1};
            for (int k = 0; k < 4; k++) {
                int w = nb[k];
                if (w < 0 || !g->pass[w] || g->stamp[w] == tk) continue;
                g->stamp[w] = tk;
                g->parent[w] = u;
                if (w == cur) { hit = 1; break; }
                g->queue[tail++] = w;
            }
        }
        if (!hit) return -1;
        for (int u = g->parent[cur]; u >= 0; u = g->parent[u]) {
            if (L >= out_cap) return -3;
            out[L++] = u;
            int nu = t->node_of[u];
            if (nu >= 0) done[nu] = 1;
        }
        cur = target;
    }
    return L;
}

/* The order of first visits along a flown walk: never longer than the walk (each leg is at most
 * the flown stretch between two first visits), so it is shorter than the order expanded
 * whenever a transit flew over cells visited later. */
static void reorder_flown(Tour *t, const int32_t *out, long L) {
    uint8_t *seen = t->mark;
    memset(seen, 0, (size_t)t->n);
    int w = 0;
    t->P[w++] = 0;
    seen[0] = 1;
    for (long i = 0; i < L; i++) {
        int v = t->node_of[out[i]];
        if (v < 0 || seen[v]) continue;
        seen[v] = 1;
        t->P[w++] = v;
    }
    for (int v = 1; v < t->m; v++)
        if (!seen[v]) t->P[w++] = v;
    t->P[w] = t->dummy;
    reindex(t, 0, t->m);
}

/* ---- the search --------------------------------------------------------------------------- */

/* Candidate lists: the K nearest other nodes of each node, -1 padded; drawn from the map's
 * nearest cells (cells already covered are not nodes), the whole window when too few are. */
static void build_cands(Tour *t) {
    Grid *g = t->g;
    int W = g->W, H = g->H;
    for (int v = 0; v < t->n; v++) {
        int32_t *row = t->cand + (size_t)v * K, *rd = t->cd + (size_t)v * K;
        for (int i = 0; i < K; i++) { row[i] = -1; rd[i] = INF; }
        if (v == t->dummy) continue;
        int c = t->cell[v], have = 0;
        const int32_t *cc = g->ccand + (size_t)c * KC;
        const uint8_t *ccd = g->ccd + (size_t)c * KC;
        for (int i = 0; i < KC && cc[i] >= 0 && have < K; i++) {
            int u = t->node_of[cc[i]];
            if (u >= 0) { rd[have] = ccd[i] <= R ? ccd[i] : INF; row[have++] = u; }
        }
        if (have >= K / 2 || (KC > 0 && cc[KC - 1] < 0)) continue;
        /* sparse nodes around (most cells covered already): scan the window */
        int cx = c % W, cy = c / W, dist[K];
        have = 0;
        const uint8_t *w = g->win + (size_t)c * DIA;
        for (int l = 0; l < SS; l++) { /* insertion-sorted by distance (row by row: the window's order) */
            int ldx = l % S - R, ldy = l / S - R;
            if (abs(ldx) + abs(ldy) > R) continue;
            int d = w[g->dbase[ldy + R] + ldx];
            if (d == 0 || d > R || (have == K && d >= dist[K - 1])) continue;
            int gx = cx + ldx, gy = cy + ldy;
            if (gx < 0 || gx >= W || gy < 0 || gy >= H) continue;
            int u = t->node_of[gy * W + gx];
            if (u < 0) continue;
            int q = have < K ? have++ : K - 1;
            while (q > 0 && dist[q - 1] > d) { row[q] = row[q - 1]; dist[q] = dist[q - 1]; q--; }
            row[q] = u;
            dist[q] = d;
        }
        for (int i = 0; i < K; i++) rd[i] = i < have ? dist[i] : INF; /* any left from the first pass: beyond R */
    }
}

static void tour_free(Tour *t) {
    free(t->cell); free(t->nx); free(t->ny); free(t->node_of); free(t->cand); free(t->cd); free(t->P); free(t->pos); free(t->tmp);
    free(t->bP); free(t->queue); free(t->inq); free(t->mark); free(t->slots); free(t->lkm);
}

/* A covering walk from start over every cell with need[c] != 0 (each reachable from start over
 * flyable cells: the caller checks), best found before the budget ends.
 *   g          sp_grid_new's handle; need: W x H flags; start: a flyable cell index
 *   warm       cells in walk order (a previous walk's first visits) to start from, or NULL:
 *              cells that are not to cover (or repeated) are skipped, missing ones appended
 *   restarts   Warnsdorff constructions descended (the first without random ties)
 *   kicks      iterated-local-search kicks after them; KICKS_UNBOUNDED or more: until the budget
 *   out        the flown cells (start excluded), out_cap at most
 *   stats      (if not NULL) 9 slots: constructed length, descended length, final length,
 *              kicks tried, kicks that shortened the walk, far BFS runs, nodes,
 *              microseconds of set-up, microseconds until the kicks began
 * Returns the walk's length in moves, -1 on bad input, -2 out of memory, -3 out_cap too small. */
long sp_grid_plan(void *handle, const uint8_t *need, int start, const int32_t *warm, int warm_len, int restarts, long kicks,
                  double budget_s, uint64_t seed, int32_t *out, long out_cap, int64_t *stats) {
    const Grid *shared = handle;
    double t0 = sp_now(), deadline = t0 + budget_s;
    if (!shared || !need || !out || start < 0 || start >= shared->N || !shared->pass[start]) return -1;
    /* this call's own BFS scratch; the handle is only read (thread-safe on one handle) */
    Grid G = *shared, *g = &G;
    G.stamp = calloc((size_t)G.N, sizeof(int32_t));
    G.queue = malloc((size_t)G.N * sizeof(int32_t));
    G.parent = malloc((size_t)G.N * sizeof(int32_t));
    G.tick = 0;
    Tour T = {0};
    Tour *t = &T;
    t->g = g;
    t->deep = 1;
    t->lk = LK_DESC;
    t->rng = seed;
    int m = 1;
    for (int c = 0; c < g->N; c++)
        if (need[c] && g->pass[c] && c != start) m++;
    t->m = m, t->n = m + 1, t->dummy = m;
    size_t n = (size_t)t->n;
    t->cell = malloc(n * sizeof(int32_t));
    t->nx = malloc(n * sizeof(int32_t));
    t->ny = malloc(n * sizeof(int32_t));
    t->node_of = malloc((size_t)g->N * sizeof(int32_t));
    t->cand = malloc(n * K * sizeof(int32_t));
    t->cd = malloc(n * K * sizeof(int32_t));
    t->P = malloc(n * sizeof(int32_t));
    t->pos = malloc(n * sizeof(int32_t));
    t->tmp = malloc(n * sizeof(int32_t));
    t->bP = malloc(n * sizeof(int32_t));
    t->queue = malloc((n + 1) * sizeof(int32_t));
    t->inq = calloc(n, 1);
    t->mark = calloc(n, 1);
    t->lkm = calloc(n, sizeof(struct LkMark));
    t->slot_mask = (1u << 16) - 1;
    t->slots = malloc(((size_t)t->slot_mask + 1) * sizeof(Slot));
    long result = -2;
    int32_t *best = malloc(n * sizeof(int32_t));
    if (!G.stamp || !G.queue || !G.parent || !t->cell || !t->nx || !t->ny || !t->node_of || !t->cand || !t->cd || !t->P || !t->pos || !t->tmp
        || !t->bP || !t->queue || !t->inq || !t->mark || !t->slots || !t->lkm || !best) goto done;
    for (uint32_t i = 0; i <= t->slot_mask; i++) t->slots[i].key = UINT64_MAX;
    for (int c = 0; c < g->N; c++) t->node_of[c] = -1;
    t->cell[0] = start;
    t->node_of[start] = 0;
    for (int c = 0, k = 1; c < g->N; c++)
        if (need[c] && g->pass[c] && c != start) { t->cell[k] = c; t->node_of[c] = k++; }
    t->cell[m] = -1;
    for (int v = 0; v < m; v++) { t->nx[v] = t->cell[v] % g->W; t->ny[v] = t->cell[v] / g->W; }
    t->nx[m] = t->ny[m] = 0;
    build_cands(t);
    int64_t st[9] = {0};
    st[6] = m;
    st[4] = 0;
    long best_len = -1;
    if (m == 1) {
        result = 0;
        goto done;
    }
    int starts = restarts + (warm != NULL);
    if (starts < 1) starts = 1;
    double setup_end = sp_now();
    st[7] = (int64_t)((setup_end - t0) * 1e6);
    for (int r = 0; r < starts; r++) {
        if (r > 0 && sp_now() > deadline) break;
        if (warm != NULL && r == 0) { /* the previous walk: its cells in order, then any left */
            memset(t->mark, 0, n);
            int w = 0;
            t->P[w++] = 0;
            t->mark[0] = 1;
            for (int i = 0; i < warm_len; i++) {
                int c = warm[i];
                if (c < 0 || c >= g->N) continue;
                int v = t->node_of[c];
                if (v < 0 || t->mark[v]) continue;
                t->mark[v] = 1;
                t->P[w++] = v;
            }
            for (int v = 1; v < m; v++)
                if (!t->mark[v]) t->P[w++] = v;
            t->P[w] = t->dummy;
        } else {
            greedy(t, (warm != NULL ? r - 1 : r) > 0);
        }
        reindex(t, 0, t->m);
        long L0 = walk_len(t);
        if (r == 0) st[0] = L0;
        if (warm != NULL && r == 0) { /* a descended walk minus its head: only the head is new */
            t->deep = 0;
            for (int i = 0; i < 4 && i < t->n; i++) push(t, t->P[i]);
        } else {
            t->deep = 1;
            queue_transits(t);
        }
        long L = L0 + descend(t, deadline);
        if (best_len < 0 || L < best_len) {
            best_len = L;
            memcpy(best, t->P, n * sizeof(int32_t));
        }
        if (best_len == m - 1) break;
    }
    st[1] = best_len;
    st[8] = (int64_t)((sp_now() - t0) * 1e6);
    t->lk = LK_KICKS;
    t->deep = 0; /* kicks: the cheaper moves only (more kicks per second beat deeper descents) */
    memcpy(t->P, best, n * sizeof(int32_t));
    reindex(t, 0, t->m);
    keep_all(t);
    memset(t->mark, 0, n);
    /* The kicks run in rounds (equal shares of the budget, or of a fixed number of kicks);
     * between rounds the walk is flown (expanded) and re-seeded with the order of its first
     * visits: a transit's shortest path often flies over cells the order visits later, which
     * the search's distances do not see. Measured at a fixed 30 k kicks on 64 x 64 scattered
     * 30 %: +5.0 % over LKH-3 in one round, +2.1 % in 20. A warm replan's few milliseconds
     * are one round. A fixed number of kicks is split by count alone, the budget then only a
     * cap on the whole search: a round ended at its share of the clock (the first share counted
     * from before the set-up and the descents) made a starved process's plan another one well
     * inside the cap (clean clone cc36: cut at 2.07 s of 5 s). */
    int rounds = warm != NULL ? 1 : ROUNDS;
    int by_clock = kicks >= KICKS_UNBOUNDED;
    long cur = best_len, kk = 0;
    for (int rd = 0; rd < rounds; rd++) {
        double dl = by_clock && rd + 1 < rounds ? t0 + budget_s * (rd + 1) / rounds : deadline;
        long kend = rd + 1 < rounds ? kicks / rounds * (rd + 1) : kicks;
        for (; kk < kend && cur > m - 1; kk++) {
            if ((kk & 31) == 0 && sp_now() > dl) break;
            double r = rand01(&t->rng);
            long d = r < P_RUIN ? kick_ruin(t) : r < P_SWAP ? kick_swap(t) : kick_reverse(t);
            d += descend(t, dl);
            st[3]++;
            if (d <= 0) {
                cur += d;
                keep(t);
                if (d < 0) st[4]++;
                if (cur < best_len) { best_len = cur; memcpy(best, t->P, n * sizeof(int32_t)); }
            } else {
                undo(t);
            }
        }
        kk = kend > kk ? kend : kk;
        if (cur > best_len) { memcpy(t->P, best, n * sizeof(int32_t)); reindex(t, 0, t->m); cur = best_len; keep_all(t); }
        if (rd + 1 < rounds && cur > m - 1) {
            long L = expand(t, out, out_cap);
            if (L >= 0) {
                reorder_flown(t, out, L);
                long c2 = walk_len(t);
                if (c2 <= cur) { cur = best_len = c2; memcpy(best, t->P, n * sizeof(int32_t)); }
                else { memcpy(t->P, best, n * sizeof(int32_t)); reindex(t, 0, t->m); }
                keep_all(t);
                memset(t->mark, 0, n);
            }
        }
    }
    st[2] = cur;
    result = expand(t, out, out_cap);
    st[5] = t->far_bfs;
    if (stats)
        for (int i = 0; i < 9; i++) stats[i] = st[i];
done:
    tour_free(t);
    free(best);
    free(G.stamp);
    free(G.queue);
    free(G.parent);
    return result;
}
