/* Times libgoalmine from C on the fixture scenes in which the paper's
 * decision scores targets (the ball within 35 m of the goal): gm_decide with
 * the MLP over 15 targets (the paper's options, and p_min 0: all scored),
 * gm_decide_kok, and gm_features for one target. Link the release library:
 *   cargo build --release -p goalmine-capi
 *   gcc -std=c99 -O2 -Icrates/capi/include -Icrates/capi/tests/c crates/capi/tests/c/bench_goalmine.c \
 *       target/release/libgoalmine.a -lpthread -ldl -lm -o bench_goalmine
 *   ./bench_goalmine target/tmp/capi-fixtures/cases.txt crates/model/tests/fixtures
 * usage: bench_goalmine CASES.txt MODEL_DIR [ROUNDS] */
#define _POSIX_C_SOURCE 199309L
#include "fixture.h"

#include <time.h>

#define MAX_CASES 2048

/* CPU time of this thread: on a shared machine, time spent descheduled is not the library's. */
static double cpu_us(void) {
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec * 1e6 + (double)t.tv_nsec / 1e3;
}

static double wall_us(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e6 + (double)t.tv_nsec / 1e3;
}

int main(int argc, char **argv) {
    static fx_file fx;
    static fx_case cases[MAX_CASES];
    static fx_case c;
    gm_params *params[FX_MAX_WORLDS] = {0};
    char path[2048];
    gm_status err = GM_OK;
    gm_model *mlp, *lda;
    gm_options paper = gm_options_default(), all = gm_options_default();
    int n = 0, rounds = argc > 3 ? atoi(argv[3]) : 200, r, i, k;
    double sink = 0.0;
    if (argc < 3) {
        fprintf(stderr, "usage: %s CASES.txt MODEL_DIR [ROUNDS]\n", argv[0]);
        return 2;
    }
    snprintf(path, sizeof path, "%s/mlp.model.json", argv[2]);
    mlp = gm_model_load(path, &err);
    snprintf(path, sizeof path, "%s/lda.model.json", argv[2]);
    lda = gm_model_load(path, &err);
    if (!mlp || !lda || !fx_open(&fx, argv[1])) {
        fprintf(stderr, "cannot load: %s\n", gm_last_error());
        return 2;
    }
    while (n < MAX_CASES && fx_next(&fx, &c) == 1) {
        if (!params[c.world]) params[c.world] = fx_params(fx.world_source[c.world], &err);
        if (c.paper.evaluated) cases[n++] = c;
    }
    all.p_min = 0.0;
    for (k = 0; k < 4; k++) {
        static const char *what[] = {"gm_decide, MLP, 15 targets, the paper's options", "gm_decide, MLP, 15 targets, all scored (p_min 0)",
                                     "gm_decide_kok, LDA, 15 targets", "gm_features, one target"};
        double c0 = cpu_us(), w0 = wall_us(), calls;
        for (r = 0; r < rounds; r++) {
            for (i = 0; i < n; i++) {
                gm_decision d;
                double out[GM_FEATURE_COUNT];
                gm_params *p = params[cases[i].world];
                if (k == 0) gm_decide(mlp, p, &cases[i].scene, &paper, &d);
                if (k == 1) gm_decide(mlp, p, &cases[i].scene, &all, &d);
                if (k == 2) gm_decide_kok(lda, p, &cases[i].scene, &paper, &d);
                if (k == 3) {
                    gm_features(p, &cases[i].scene, cases[i].target, GM_KICK_SPEED_MAX, GM_SIGMA_KOK, out, GM_FEATURE_COUNT);
                    d.score = out[0];
                }
                sink += d.score;
            }
        }
        calls = (double)rounds * n;
        printf("%-52s %8.2f us CPU, %8.2f us wall per call (%d scenes x %d rounds)\n", what[k], (cpu_us() - c0) / calls,
               (wall_us() - w0) / calls, n, rounds);
    }
    for (i = 0; i < FX_MAX_WORLDS; i++) gm_params_free(params[i]);
    gm_model_free(mlp);
    gm_model_free(lda);
    fx_close(&fx);
    return sink == 12345.678 ? 1 : 0;
}
