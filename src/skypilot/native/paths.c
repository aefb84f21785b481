/* Longest revisit-free path from a start node: depth-first branch and bound (C11, no Python API).
 *
 * Used by the grounded planner for c2 > 0 (src/skypilot/planners/long_walk.py): a walk whose
 * cells are all visited once except k "hub" cells is a simple path in the graph where each hub
 * h has copies (the copy has h's neighbours and may be entered only after h: the prereq array),
 * so one kernel serves k = 0, 1, 2. The objective is the path's total node weight (1 for a
 * cell, 0 for a hub copy: coverage, not length).
 *
 * Bound at each search node (end e, cells left): a path from e goes through a chain of
 * biconnected blocks of the graph that is still free (block-cut tree rooted at e) and can take
 * at most all of each block on its chain; per colour class too (grid graphs are bipartite and a
 * path alternates colours: at most 2a or 2b + 1 more nodes, a = nodes of the other colour than
 * e, b = of e's colour). One Tarjan pass computes all three maxima. Children are tried
 * Warnsdorff-first (fewest ways on) with random ties, and the search restarts with a doubling
 * node limit (new random ties each time) until one run finishes (proved optimal) or the budget
 * ends.
 */

#include "sp_time.h"
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define SP_PATHS_MAXDEG 32

typedef struct {
    int n;
    const int *off, *nbr, *color, *weight, *prereq;
    unsigned char *vis;
    int *path;
    int *best;
    int best_len, best_w, goal;
    /* Tarjan scratch */
    int *disc, *low, *parent, *iter, *vstack, *cstack, *cw, *ca, *cb;
    int *kids; /* SP_PATHS_MAXDEG per depth */
    int *origin; /* node -> the base node it copies (itself if not a copy) */
    int *pref; /* SP_PATHS_MAXDEG per node: hint successors of that base node (-1 ends) */
    int has_hint;
    long long nodes, limit;
    double deadline;
    int stop, timed_out;
    uint64_t rng;
} sp_ctx;

/* The Tarjan scratch arrays (9 x n ints) carved from ``p``; returns what follows them. */
static int *sp_tarjan_scratch(sp_ctx *c, int *p, int n) {
    int **slots[] = {&c->disc, &c->low, &c->parent, &c->iter, &c->vstack, &c->cstack, &c->cw, &c->ca, &c->cb};
    for (size_t i = 0; i < sizeof slots / sizeof slots[0]; i++) {
        *slots[i] = p;
        p += n;
    }
    return p;
}


static uint64_t sp_next(sp_ctx *c) { /* xorshift64* */
    uint64_t x = c->rng;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    c->rng = x;
    return x * 0x2545F4914F6CDD1DULL;
}

static int sp_max(int a, int b) { return a > b ? a : b; }
static int sp_min(int a, int b) { return a < b ? a : b; }

/* Upper bound on the weight a simple path can still add after end e (e itself excluded). */
static int sp_bound(sp_ctx *c, int e) {
    const int *off = c->off, *nbr = c->nbr;
    int *disc = c->disc, *low = c->low, *parent = c->parent, *iter = c->iter;
    int *vs = c->vstack, *cs = c->cstack, *cw = c->cw, *ca = c->ca, *cb = c->cb;
    int ce = c->color[e];
    int t = 0, nv = 0, nc = 0;
    memset(disc, 0, sizeof(int) * (size_t)c->n);
    disc[e] = low[e] = ++t;
    parent[e] = -1;
    iter[e] = off[e];
    cw[e] = ca[e] = cb[e] = 0;
    vs[nv++] = e;
    cs[nc++] = e;
    while (nc) {
        int v = cs[nc - 1];
        if (iter[v] < off[v + 1]) {
            int u = nbr[iter[v]++];
            if (c->vis[u] && u != e) continue; /* the free graph plus e */
            if (!disc[u]) {
                disc[u] = low[u] = ++t;
                parent[u] = v;
                iter[u] = off[u];
                cw[u] = ca[u] = cb[u] = 0;
                vs[nv++] = u;
                cs[nc++] = u;
            } else if (u != parent[v] && disc[u] < low[v]) {
                low[v] = disc[u];
            }
        } else {
            int p = parent[v];
            nc--;
            if (p < 0) break;
            if (low[v] < low[p]) low[p] = low[v];
            if (low[v] >= disc[p]) { /* block: p (its entry) and the stack down to v */
                int sw = 0, sa = 0, sb = 0, mw = 0, ma = 0, mb = 0, x;
                do {
                    x = vs[--nv];
                    sw += c->weight[x];
                    if (c->color[x] == ce) sb++; else sa++;
                    mw = sp_max(mw, cw[x]);
                    ma = sp_max(ma, ca[x]);
                    mb = sp_max(mb, cb[x]);
                } while (x != v);
                cw[p] = sp_max(cw[p], sw + mw);
                ca[p] = sp_max(ca[p], sa + ma);
                cb[p] = sp_max(cb[p], sb + mb);
            }
        }
    }
    return sp_min(cw[e], sp_min(2 * ca[e], 2 * cb[e] + 1));
}

static int sp_ways(const sp_ctx *c, int u) {
    int k = 0;
    for (int i = c->off[u]; i < c->off[u + 1]; i++)
        if (!c->vis[c->nbr[i]]) k++;
    return k;
}

static void sp_dfs(sp_ctx *c, int e, int depth, int w) {
    if (c->stop) return;
    c->nodes++;
    if (c->nodes > c->limit) {
        c->stop = 1;
        return;
    }
    if ((c->nodes & 255) == 0 && sp_now() > c->deadline) {
        c->stop = c->timed_out = 1;
        return;
    }
    if (w > c->best_w) {
        c->best_w = w;
        c->best_len = depth + 1;
        memcpy(c->best, c->path, sizeof(int) * (size_t)(depth + 1));
        if (w >= c->goal) {
            c->stop = 2; /* reached the root bound: optimal */
            return;
        }
    }
    int *kids = c->kids + (size_t)depth * SP_PATHS_MAXDEG;
    uint32_t keys[SP_PATHS_MAXDEG];
    int nk = 0;
    for (int i = c->off[e]; i < c->off[e + 1]; i++) {
        int u = c->nbr[i];
        if (c->vis[u]) continue;
        if (c->prereq[u] >= 0 && !c->vis[c->prereq[u]]) continue;
        uint32_t key = ((uint32_t)sp_ways(c, u) << 16) | (uint32_t)(sp_next(c) & 0xFFFF);
        if (!c->weight[u]) key |= 1u << 24; /* a hub's copy: after the new cells */
        if (c->has_hint) {
            const int *pr = c->pref + (size_t)c->origin[e] * SP_PATHS_MAXDEG;
            int hit = 0;
            for (int q = 0; q < SP_PATHS_MAXDEG && pr[q] >= 0; q++)
                if (pr[q] == c->origin[u]) hit = 1;
            if (!hit) key |= 1u << 28; /* steps the hint walk took from here: first */
        }
        int j = nk++;
        while (j > 0 && keys[j - 1] > key) { /* insertion sort */
            keys[j] = keys[j - 1];
            kids[j] = kids[j - 1];
            j--;
        }
        keys[j] = key;
        kids[j] = u;
    }
    for (int i = 0; i < nk; i++) {
        int u = kids[i];
        c->vis[u] = 1;
        c->path[depth + 1] = u;
        int b = sp_bound(c, u);
        if (w + c->weight[u] + b > c->best_w) sp_dfs(c, u, depth + 1, w + c->weight[u]);
        c->vis[u] = 0;
        if (c->stop) return;
    }
}

/* Longest (by weight) simple path from ``start`` in the graph given as CSR (off[n + 1], nbr).
 * color: 0/1 bipartition (any 0/1 labels give a valid if weaker bound only on bipartite graphs;
 * pass all zeros with bipartite = 0 to drop the colour bound), weight: 0/1 per node, prereq: -1
 * or a node that must be on the path before this one. Only paths of weight > ``lower`` are
 * reported. ``hint`` (hint_len nodes, or NULL): a walk in base node ids whose steps are tried
 * first (repairs of a known walk). Runs restarts with node limits first_limit, 2 first_limit, ... (total at most
 * max_nodes) within time_s seconds.
 *
 * Returns the best weight found (> lower; its nodes in out_path[0 .. *out_len - 1], start
 * first), or lower with *out_len = 0 if none better was found. *proved = 1 when no better path
 * than the returned one (or than lower) exists. -1 on bad input (degree over SP_PATHS_MAXDEG,
 * start out of range, or no memory). */
int sp_paths_longest(int n, const int *off, const int *nbr, const int *color, const int *weight, const int *prereq, int bipartite, int start, int lower,
                     long long first_limit, long long max_nodes, double time_s, unsigned long long seed, const int *hint, int hint_len, int *out_path,
                     int *out_len, int *proved, long long *nodes_out) {
    *out_len = 0;
    *proved = 0;
    if (nodes_out) *nodes_out = 0;
    if (n <= 0 || start < 0 || start >= n) return -1;
    for (int v = 0; v < n; v++)
        if (off[v + 1] - off[v] > SP_PATHS_MAXDEG) return -1;
    sp_ctx c;
    memset(&c, 0, sizeof c);
    c.n = n;
    c.off = off;
    c.nbr = nbr;
    c.weight = weight;
    c.prereq = prereq;
    int *zeros = NULL;
    int *mem = calloc((size_t)n * (12 + 2 * SP_PATHS_MAXDEG) + 4, sizeof(int));
    c.vis = calloc((size_t)n + 1, 1);
    if (!bipartite) zeros = calloc((size_t)n + 1, sizeof(int));
    if (!mem || !c.vis || (!bipartite && !zeros)) {
        free(mem);
        free(c.vis);
        free(zeros);
        return -1;
    }
    c.color = bipartite ? color : zeros;
    int *p = mem;
    c.path = p; p += n;
    c.best = p; p += n;
    p = sp_tarjan_scratch(&c, p, n);
    c.origin = p; p += n;
    c.pref = p; p += (size_t)n * SP_PATHS_MAXDEG;
    c.kids = p;
    for (int v = 0; v < n; v++) { /* copies come after the node they copy */
        int q = prereq[v];
        c.origin[v] = (q >= 0 && q < v) ? c.origin[q] : v;
    }
    memset(c.pref, 0xFF, sizeof(int) * (size_t)n * SP_PATHS_MAXDEG);
    for (int i = 0; hint && i + 1 < hint_len; i++) {
        int a = hint[i], b = hint[i + 1];
        if (a < 0 || a >= n || b < 0 || b >= n) continue;
        int *pr = c.pref + (size_t)a * SP_PATHS_MAXDEG;
        for (int q = 0; q < SP_PATHS_MAXDEG; q++) {
            if (pr[q] == b) break;
            if (pr[q] < 0) {
                pr[q] = b;
                c.has_hint = 1;
                break;
            }
        }
    }
    c.rng = (uint64_t)seed * 0x9E3779B97F4A7C15ULL + 0x632BE59BD9B4E019ULL;
    if (!c.rng) c.rng = 1;
    c.deadline = sp_now() + time_s;
    c.best_w = lower;
    c.vis[start] = 1;
    c.path[0] = start;
    int root = sp_bound(&c, start);
    if (!bipartite) root = c.cw[start]; /* colour classes meaningless: weight bound only */
    c.goal = weight[start] + root;
    long long used = 0;
    long long lim = first_limit > 0 ? first_limit : 1;
    int done = 0;
    if (c.goal <= lower) done = 1; /* nothing better exists */
    while (!done) {
        if (used >= max_nodes || sp_now() > c.deadline) break;
        if (lim > max_nodes - used) lim = max_nodes - used;
        c.nodes = 0;
        c.limit = lim;
        c.stop = 0;
        memset(c.vis, 0, (size_t)n);
        c.vis[start] = 1;
        sp_dfs(&c, start, 0, weight[start]);
        used += c.nodes;
        if (c.stop == 0 || c.stop == 2) done = 1; /* finished the tree, or met the root bound */
        else if (c.timed_out) break;
        lim *= 2;
    }
    if (nodes_out) *nodes_out = used;
    *proved = done;
    int res = lower;
    if (c.best_w > lower) {
        res = c.best_w;
        *out_len = c.best_len;
        memcpy(out_path, c.best, sizeof(int) * (size_t)c.best_len);
    }
    free(mem);
    free(c.vis);
    free(zeros);
    return res;
}

/* The bound alone (for tests and for ordering hub candidates): most weight a simple path from
 * start can have (start included), by the block-chain and colour bounds. -1 on bad input. */
int sp_paths_root_bound(int n, const int *off, const int *nbr, const int *color, const int *weight, int bipartite, int start) {
    if (n <= 0 || start < 0 || start >= n) return -1;
    sp_ctx c;
    memset(&c, 0, sizeof c);
    int *mem = calloc((size_t)n * 9 + 4, sizeof(int));
    int *zeros = calloc((size_t)n + 1, sizeof(int));
    c.vis = calloc((size_t)n + 1, 1);
    if (!mem || !zeros || !c.vis) {
        free(mem);
        free(zeros);
        free(c.vis);
        return -1;
    }
    c.n = n;
    c.off = off;
    c.nbr = nbr;
    c.weight = weight;
    c.color = bipartite ? color : zeros;
    int *p = mem;
    sp_tarjan_scratch(&c, p, n);
    c.vis[start] = 1;
    int b = sp_bound(&c, start);
    if (!bipartite) b = c.cw[start];
    free(mem);
    free(zeros);
    free(c.vis);
    return weight[start] + b;
}
