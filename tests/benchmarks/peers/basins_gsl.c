/* The basin map of basin_vs_gsl.sh with GSL's rk8pd: n = 3 (the basic data set, or its damping
 * scaled by the first argument's gamma), X_10 and V_10 on a 256 x 256 grid over [-3, 3]^2, the
 * other X_i0 = 0.25, V_i0 = 0, every cell from tau = 0 for at most 300 periods, stopping as
 * ChainLab's attractor identification does (attractor.hpp): every 10 periods the last 32 section
 * points are tested for period p <= 8 (every point returns within 1e-4 of the amplitude scale
 * after p periods, the p points of the cycle 1e-3 apart). GSL has no dense output, so every
 * period's end is a step end (evolve_apply stops there exactly), as a GSL user would write it.
 * `stride` s runs every s-th cell of each axis (a subsample; the script scales the time by s^2).
 *
 *   basins_gsl gamma stride threads   prints: wall s, cells, settled, mean periods, checksum
 */
#define _DEFAULT_SOURCE
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

enum { N = 3, DIM = 2 * N, GRID = 256, MAX_PERIODS = 300, CHECK = 10, POINTS = 32, MAX_P = 8 };

typedef struct {
    double a0, Omega, alpha[2 * N], beta[2 * N], gamma[2 * N]; /* left k, right N + k */
} Model;

/* As peers/bifurcation_gsl.c: state [x1 v1 x2 v2 x3 v3]. */
static int rhs(double t, const double y[], double f[], void* p) {
    const Model* m = p;
    const double xe = m->a0 * cos(m->Omega * t), ve = -m->a0 * m->Omega * sin(m->Omega * t);
    for (int k = 0; k < N; k++) {
        const double x = y[2 * k], v = y[2 * k + 1];
        const double xl = k ? y[2 * k - 2] : xe, vl = k ? y[2 * k - 1] : ve;
        const double xr = k < N - 1 ? y[2 * k + 2] : 0, vr = k < N - 1 ? y[2 * k + 3] : 0;
        const double dl = x - xl, dr = xr - x;
        f[2 * k] = v;
        f[2 * k + 1] = -m->alpha[k] * dl + m->alpha[N + k] * dr - m->beta[k] * dl * dl * dl +
                       m->beta[N + k] * dr * dr * dr - m->gamma[k] * (v - vl) +
                       m->gamma[N + k] * (vr - v);
    }
    return GSL_SUCCESS;
}

static Model model;

static Model basic(double gamma) {
    Model m = {.a0 = 0.5, .Omega = 2.0 * sqrt(1.0 + 3.0 * 0.25 * 0.1)}; /* Eq. 35 */
    for (int k = 0; k < N; k++) {
        const int last = k == N - 1;
        m.alpha[k] = last ? 2.0 : 1.0, m.alpha[N + k] = last ? 0.0 : 1.0;
        m.beta[k] = last ? 0.2 : 0.1, m.beta[N + k] = last ? 0.0 : 0.1;
        m.gamma[k] = last ? 2 * gamma : gamma, m.gamma[N + k] = last ? 0.0 : gamma;
    }
    return m;
}

/* max_i max(|dX_i|, |dV_i|/Omega), as response.cpp's pointDistance. */
static double distance(const double* a, const double* b) {
    double d = 0;
    for (int i = 0; i < N; i++) {
        d = fmax(d, fabs(a[2 * i] - b[2 * i]));
        d = fmax(d, fabs(a[2 * i + 1] - b[2 * i + 1]) / model.Omega);
    }
    return d;
}

/* The last POINTS points (oldest first) periodic with some p <= MAX_P. */
static int periodic(const double (*pts)[DIM]) {
    double scale = model.a0;
    for (int k = 0; k < POINTS; k++)
        for (int i = 0; i < N; i++)
            scale = fmax(scale, hypot(pts[k][2 * i], pts[k][2 * i + 1] / model.Omega));
    for (int p = 1; p <= MAX_P; p++) {
        double mismatch = 0;
        for (int k = 0; k + p < POINTS; k++) mismatch = fmax(mismatch, distance(pts[k], pts[k + p]));
        if (mismatch / scale > 1e-4) continue;
        double separation = INFINITY;
        for (int j = 1; j < p; j++)
            separation = fmin(separation, distance(pts[POINTS - p], pts[POINTS - p + j]) / scale);
        return separation >= 1e-3 ? p : 0;
    }
    return 0;
}

typedef struct {
    int stride, count;
    atomic_int next;
    long steps, periods, settled;
    double checksum;
    pthread_mutex_t lock;
} Job;

static void cell(Job* job, int index, gsl_odeiv2_step* s, gsl_odeiv2_control* c,
                 gsl_odeiv2_evolve* e) {
    const int per = GRID / job->stride;
    const int ix = (index % per) * job->stride, iy = (index / per) * job->stride;
    double y[DIM] = {-3.0 + 6.0 * ix / (GRID - 1), -3.0 + 6.0 * iy / (GRID - 1), 0.25, 0, 0.25, 0};
    gsl_odeiv2_system sys = {rhs, NULL, DIM, &model};
    const double T = 2 * M_PI / model.Omega;
    double t = 0, h = T / 200 / 16, ring[POINTS][DIM], ordered[POINTS][DIM];
    long steps = 0;
    int k = 1, p = 0;
    gsl_odeiv2_evolve_reset(e);
    gsl_odeiv2_step_reset(s);
    for (; k <= MAX_PERIODS; k++) {
        const double t1 = k * T;
        while (t < t1) {
            if (gsl_odeiv2_evolve_apply(e, c, s, &sys, &t, t1, &h, y) != GSL_SUCCESS) {
                k = MAX_PERIODS + 1; /* diverged */
                break;
            }
            steps++;
        }
        if (k > MAX_PERIODS) break;
        for (int i = 0; i < DIM; i++) ring[k % POINTS][i] = y[i];
        if (k >= POINTS && k % CHECK == 0) {
            for (int j = 0; j < POINTS; j++)
                for (int i = 0; i < DIM; i++) ordered[j][i] = ring[(k - POINTS + 1 + j) % POINTS][i];
            if ((p = periodic((const double(*)[DIM])ordered)) > 0) break;
        }
    }
    pthread_mutex_lock(&job->lock);
    job->steps += steps;
    job->periods += k > MAX_PERIODS ? MAX_PERIODS : k;
    job->settled += p > 0;
    job->checksum += y[0] + y[2] + y[4];
    pthread_mutex_unlock(&job->lock);
}

static void* worker(void* arg) {
    Job* job = arg;
    gsl_odeiv2_step* s = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, DIM);
    gsl_odeiv2_control* c = gsl_odeiv2_control_y_new(1e-10, 1e-8);
    gsl_odeiv2_evolve* e = gsl_odeiv2_evolve_alloc(DIM);
    for (int index; (index = atomic_fetch_add(&job->next, 1)) < job->count;) cell(job, index, s, c, e);
    gsl_odeiv2_evolve_free(e);
    gsl_odeiv2_control_free(c);
    gsl_odeiv2_step_free(s);
    return NULL;
}

static double now_s(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char** argv) {
    const double gamma = argc > 1 ? atof(argv[1]) : 0.02;
    const int stride = argc > 2 ? atoi(argv[2]) : 8, threads = argc > 3 ? atoi(argv[3]) : 2;
    gsl_set_error_handler_off();
    model = basic(gamma);
    Job job = {.stride = stride, .count = (GRID / stride) * (GRID / stride)};
    atomic_init(&job.next, 0);
    pthread_mutex_init(&job.lock, NULL);
    const double start = now_s();
    pthread_t pool[64];
    for (int k = 1; k < threads && k < 64; k++) pthread_create(&pool[k], NULL, worker, &job);
    worker(&job);
    for (int k = 1; k < threads && k < 64; k++) pthread_join(pool[k], NULL);
    const double wall = now_s() - start;
    printf("gsl-rk8pd\twall_s %.4f\tcells %d\tsettled %ld\tmean_periods %.1f\tsteps_per_period %.1f"
           "\tchecksum %.8g\n",
           wall, job.count, job.settled, (double)job.periods / job.count,
           (double)job.steps / job.periods, job.checksum);
    return 0;
}
