/* Shared by the search kernels: a monotonic clock for their time budgets. */
#ifndef SP_TIME_H
#define SP_TIME_H
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <time.h>

/* Seconds on CLOCK_MONOTONIC (the clock of Python's time.perf_counter on Linux). */
static inline double sp_now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
#endif
