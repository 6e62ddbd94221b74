/* The bifurcation diagram of BM_BifurcationN3 (bifurcation_benchmarks.cpp) with GSL's rk8pd: the
 * basic data set, n = 3, Ω on 1.5 + 0.0025 k (k < 400), each value 200 transient periods and
 * 100 section points, each value continued from the previous one's end state, the up and down
 * directions on one thread each. GSL has no dense output, so every section time is a step end
 * (evolve_apply stops there exactly), as a GSL user would write it.
 *
 *   bifurcation_gsl [values] [repetitions]   prints: best wall s, steps, last points, checksum
 */
#define _DEFAULT_SOURCE
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

enum { N = 3, DIM = 2 * N };

typedef struct {
    double a0, Omega, alpha[2 * N], beta[2 * N], gamma[2 * N]; /* left k, right N + k */
} Model;

/* X_i'' = the links' forces of SPEC §1; the last oscillator has doubled left links (SPEC §3). */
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

static Model basic(double Omega) {
    Model m = {.a0 = 0.5, .Omega = Omega};
    for (int k = 0; k < N; k++) {
        const int last = k == N - 1;
        m.alpha[k] = last ? 2.0 : 1.0, m.alpha[N + k] = last ? 0.0 : 1.0;
        m.beta[k] = last ? 0.2 : 0.1, m.beta[N + k] = last ? 0.0 : 0.1;
        m.gamma[k] = last ? 0.04 : 0.02, m.gamma[N + k] = last ? 0.0 : 0.02;
    }
    return m;
}

typedef struct {
    long steps;
    double last[DIM]; /* the last section point of the last value */
    double checksum;  /* Σ of every section point's X_1..X_3 */
} Branch;

/* One direction: values in the order given, each from the previous end state. */
static Branch branch(const double* values, int count, int transient, int points) {
    Branch b = {0};
    double y[DIM] = {0.25, 0, 0.25, 0, 0.25, 0};
    gsl_odeiv2_step* s = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, DIM);
    gsl_odeiv2_control* c = gsl_odeiv2_control_y_new(1e-10, 1e-8);
    gsl_odeiv2_evolve* e = gsl_odeiv2_evolve_alloc(DIM);
    for (int v = 0; v < count; v++) {
        Model m = basic(values[v]);
        gsl_odeiv2_system sys = {rhs, NULL, DIM, &m};
        const double T = 2 * M_PI / m.Omega;
        double t = 0, h = 1e-3;
        gsl_odeiv2_evolve_reset(e);
        gsl_odeiv2_step_reset(s);
        for (int k = 1; k <= transient + points; k++) {
            const double t1 = k * T;
            while (t < t1) {
                if (gsl_odeiv2_evolve_apply(e, c, s, &sys, &t, t1, &h, y) != GSL_SUCCESS) {
                    fprintf(stderr, "GSL failed at Omega %g\n", m.Omega);
                    exit(3);
                }
                b.steps++;
            }
            if (k > transient)
                for (int i = 0; i < N; i++) b.checksum += y[2 * i];
        }
        if (v == count - 1)
            for (int i = 0; i < DIM; i++) b.last[i] = y[i];
    }
    gsl_odeiv2_evolve_free(e);
    gsl_odeiv2_control_free(c);
    gsl_odeiv2_step_free(s);
    return b;
}

typedef struct {
    const double* values;
    int count;
    Branch result;
} Job;

static void* run_job(void* p) {
    Job* job = p;
    job->result = branch(job->values, job->count, 200, 100);
    return NULL;
}

static double now_s(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char** argv) {
    const int count = argc > 1 ? atoi(argv[1]) : 400;
    const int repetitions = argc > 2 ? atoi(argv[2]) : 3;
    gsl_set_error_handler_off();
    double *up = malloc(sizeof *up * count), *down = malloc(sizeof *down * count);
    for (int k = 0; k < count; k++) up[k] = 1.5 + 0.0025 * k;
    for (int k = 0; k < count; k++) down[k] = up[count - 1 - k];
    double best = INFINITY;
    Branch b[2];
    for (int r = 0; r < repetitions; r++) {
        const double start = now_s();
        Job jobs[2] = {{up, count, {0}}, {down, count, {0}}};
        pthread_t thread;
        pthread_create(&thread, NULL, run_job, &jobs[1]);
        run_job(&jobs[0]);
        pthread_join(thread, NULL);
        b[0] = jobs[0].result, b[1] = jobs[1].result;
        const double wall = now_s() - start;
        if (wall < best) best = wall;
    }
    printf("gsl-rk8pd\tbest_s %.4f\tsteps %ld\tup_last_X %.10f %.10f %.10f\tchecksum %.10g\n", best,
           b[0].steps + b[1].steps, b[0].last[0], b[0].last[2], b[0].last[4],
           b[0].checksum + b[1].checksum);
    free(up);
    free(down);
    return 0;
}
