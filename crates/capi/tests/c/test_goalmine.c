/* libgoalmine from C99: every function, every bad input, and the decisions
 * and variables of the Rust parity fixtures to 1e-12.
 * usage: test_goalmine CASES.txt MODEL_DIR SCRATCH_DIR */
#include "fixture.h"

static int failures = 0;
static int checks = 0;

#define CHECK(cond, ...)                                  \
    do {                                                  \
        checks++;                                         \
        if (!(cond)) {                                    \
            failures++;                                   \
            fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__); \
            fprintf(stderr, __VA_ARGS__);                 \
            fprintf(stderr, " (last error: %s)\n", gm_last_error()); \
        }                                                 \
    } while (0)

static char model_dir[1024], scratch_dir[1024];

static gm_model *load(const char *name, gm_status *err) {
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", model_dir, name);
    return gm_model_load(path, err);
}

static void write_file(const char *path, const char *text) {
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

static void test_version_and_names(void) {
    const char *const *names = gm_feature_names();
    size_t i, n = gm_feature_count();
    CHECK(strlen(gm_version()) > 0, "a version");
    CHECK(gm_abi_version() == GM_ABI_VERSION, "the header's ABI version");
    CHECK(n == GM_FEATURE_COUNT, "%zu variables", n);
    for (i = 0; i < n; i++) CHECK(names[i] && strcmp(names[i], gm_feature_name(i)) == 0, "name %zu", i);
    CHECK(names[n] == NULL, "the list ends with NULL");
    CHECK(gm_feature_name(n) == NULL, "no name past the end");
    CHECK(strcmp(names[0], "ball_x") == 0, "the first variable is ball_x");
}

static void test_params(const char *server_param) {
    gm_status err = GM_OK;
    gm_params *p = gm_params_default("v19", &err);
    CHECK(p && err == GM_OK, "v19");
    CHECK(gm_params_set(p, "ball_decay", "0.95") == GM_OK, "set ball_decay");
    CHECK(gm_params_set(p, "no_such_param", "1") == GM_ERR_PARAMS, "unknown parameter");
    CHECK(gm_params_set(p, "ball_decay", "fast") == GM_ERR_PARAMS && strstr(gm_last_error(), "ball_decay"), "bad value");
    CHECK(gm_params_set(p, "ball_decay", "-3") == GM_ERR_PARAMS, "out of range");
    CHECK(gm_params_set(p, NULL, "1") == GM_ERR_NULL, "NULL name");
    CHECK(gm_params_set(NULL, "ball_decay", "1") == GM_ERR_NULL, "NULL params");
    gm_params_free(p);
    p = gm_params_default("v11", &err);
    CHECK(p && err == GM_OK, "v11");
    gm_params_free(p);
    p = gm_params_default("v99", &err);
    CHECK(!p && err == GM_ERR_PARAMS && strstr(gm_last_error(), "v99"), "unknown profile");
    p = gm_params_default(NULL, &err);
    CHECK(!p && err == GM_ERR_NULL, "NULL profile");
    p = gm_params_default("v19", NULL);
    CHECK(p != NULL, "err may be NULL");
    gm_params_free(p);
    gm_params_free(NULL);
    if (server_param) {
        p = gm_params_from_server_param(server_param, "v19", &err);
        CHECK(p && err == GM_OK, "a real server_param line");
        gm_params_free(p);
    }
    p = gm_params_from_server_param("(server_param (ball_decay 0.9)(goal_width 14.02))", NULL, &err);
    CHECK(p && err == GM_OK, "a short server_param line");
    gm_params_free(p);
    p = gm_params_from_server_param("(server_param (ball_decay abc))", NULL, &err);
    CHECK(!p && err == GM_ERR_PARAMS && strstr(gm_last_error(), "ball_decay"), "a bad value in the line");
    p = gm_params_from_server_param("(server_param (ball_decay 0.9)", NULL, &err);
    CHECK(!p && err == GM_ERR_PARAMS, "a truncated line");
    p = gm_params_from_server_param("(player_type (id 1))", NULL, &err);
    CHECK(!p && err == GM_ERR_PARAMS, "not a server_param line");
    p = gm_params_from_server_param(NULL, NULL, &err);
    CHECK(!p && err == GM_ERR_NULL, "NULL line");
    p = gm_params_from_server_param("(server_param (ball_decay 0.9))", "v7", &err);
    CHECK(!p && err == GM_ERR_PARAMS, "unknown base profile");
}

static void test_models(void) {
    static const char *files[] = {"mlp.model.json", "mlp_platt.model.json", "lda.model.json", "logistic.model.json",
                                  "logistic_platt.model.json", "gbm.model.json", "gbm_isotonic.model.json"};
    static const char *kinds[] = {"mlp", "mlp", "lda", "logistic", "logistic", "gbm", "gbm"};
    char path[2048];
    gm_status err;
    gm_model *m;
    size_t i;
    for (i = 0; i < sizeof files / sizeof files[0]; i++) {
        err = GM_ERR_INTERNAL;
        m = load(files[i], &err);
        CHECK(m && err == GM_OK, "%s loads", files[i]);
        CHECK(strcmp(gm_model_kind(m), kinds[i]) == 0, "%s is %s", files[i], kinds[i]);
        gm_model_free(m);
    }
    CHECK(strcmp(gm_model_kind(NULL), "") == 0, "kind of NULL");
    gm_model_free(NULL);
    m = load("no-such.model.json", &err);
    CHECK(!m && err == GM_ERR_IO && strstr(gm_last_error(), "no-such"), "a missing file");
    snprintf(path, sizeof path, "%s/corrupt.model.json", scratch_dir);
    write_file(path, "{\"format_version\": 1, \"kind\": \"mlp\", \"name\": ");
    m = gm_model_load(path, &err);
    CHECK(!m && err == GM_ERR_MODEL, "a corrupt file");
    snprintf(path, sizeof path, "%s/alien.model.json", scratch_dir);
    write_file(path,
               "{\"format_version\": 1, \"kind\": \"logistic\", \"name\": \"alien\", \"features\": [\"ball_x\", \"shoe_size\"],"
               " \"preprocessing\": {\"impute\": [0, 0], \"mean\": [0, 0], \"scale\": [1, 1]},"
               " \"params\": {\"coef\": [0.1, 0.2], \"intercept\": 0},"
               " \"output\": {\"raw\": \"log_odds\", \"link\": \"sigmoid\", \"calibration\": null}, \"training\": {}}");
    m = gm_model_load(path, &err);
    CHECK(!m && err == GM_ERR_MODEL_FEATURES && strstr(gm_last_error(), "shoe_size"), "a variable the library does not know");
    m = gm_model_load(NULL, &err);
    CHECK(!m && err == GM_ERR_NULL, "NULL path");
}

static void test_options(void) {
    gm_options o = gm_options_default();
    CHECK(o.targets == 15 && o.p_min == 0.7 && o.score_min == 0.5 && o.kok_threshold == 0.5, "the paper's options");
    CHECK(o.sigma == GM_SIGMA_KOK && o.max_distance == 35.0, "Kok's sigma, 35 m");
}

/* Every bad scene and argument on a good scene `good`. */
static void test_bad_input(const gm_model *mlp, const gm_model *lda, const gm_params *p, const gm_scene *good) {
    gm_scene s;
    gm_decision d;
    gm_options o;
    double out[GM_FEATURE_COUNT];
    gm_vec2 centre = {52.5, 0.0};
    unsigned i;
    int own = 0;
    if (!good->attacks_positive_x) centre.x = -52.5;

    CHECK(gm_decide(mlp, p, good, NULL, &d) == GM_OK, "the good scene");
    CHECK(gm_decide(NULL, p, good, NULL, &d) == GM_ERR_NULL, "NULL model");
    CHECK(gm_decide(mlp, NULL, good, NULL, &d) == GM_ERR_NULL, "NULL params");
    CHECK(gm_decide(mlp, p, NULL, NULL, &d) == GM_ERR_NULL, "NULL scene");
    CHECK(gm_decide(mlp, p, good, NULL, NULL) == GM_ERR_NULL, "NULL out");
    CHECK(gm_decide_kok(mlp, p, good, NULL, &d) == GM_ERR_MODEL_FEATURES && strstr(gm_last_error(), "LDA"), "Kok needs an LDA");
    CHECK(gm_decide_kok(lda, p, good, NULL, &d) == GM_OK, "Kok with its LDA");

    o = gm_options_default(); o.targets = 0;
    CHECK(gm_decide(mlp, p, good, &o, &d) == GM_ERR_INVALID, "0 targets");
    o = gm_options_default(); o.targets = GM_MAX_TARGETS + 1;
    CHECK(gm_decide(mlp, p, good, &o, &d) == GM_ERR_INVALID, "too many targets");
    o = gm_options_default(); o.p_min = 1.5;
    CHECK(gm_decide(mlp, p, good, &o, &d) == GM_ERR_INVALID, "p_min > 1");
    o = gm_options_default(); o.score_min = NAN;
    CHECK(gm_decide(mlp, p, good, &o, &d) == GM_ERR_INVALID, "NaN score_min");
    o = gm_options_default(); o.sigma = 9;
    CHECK(gm_decide(mlp, p, good, &o, &d) == GM_ERR_INVALID, "unknown sigma");
    o = gm_options_default(); o.max_distance = -1;
    CHECK(gm_decide(mlp, p, good, &o, &d) == GM_ERR_INVALID, "negative max_distance");
    o = gm_options_default(); o.kok_threshold = 2;
    CHECK(gm_decide_kok(lda, p, good, &o, &d) == GM_ERR_INVALID, "Kok threshold > 1");
    o = gm_options_default(); o.targets = 1; o.p_min = 0.0;
    CHECK(gm_decide(mlp, p, good, &o, &d) == GM_OK, "one target");

    s = *good; s.ball_pos.x = NAN;
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_NOT_FINITE, "NaN ball");
    CHECK(gm_features(p, &s, centre, GM_KICK_SPEED_MAX, GM_SIGMA_KOK, out, GM_FEATURE_COUNT) == GM_ERR_NOT_FINITE, "NaN ball, features");
    s = *good; s.ball_vel.y = INFINITY;
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_NOT_FINITE, "infinite ball velocity");
    s = *good; s.players[0].pos.y = NAN;
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_NOT_FINITE && strstr(gm_last_error(), "players[0]"), "NaN player");
    s = *good; s.players[1].body = -INFINITY;
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_NOT_FINITE, "infinite body angle");
    s = *good; s.players[1].seen = 0; s.players[1].pos.x = NAN;
    if (s.players[1].unum != s.kicker_unum || s.players[1].side != GM_SIDE_OWN)
        CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_OK, "an unseen player's values are not read");
    s = *good; s.players[0].type_id = 999;
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_UNKNOWN_PLAYER_TYPE, "unknown type id");
    s = *good; s.n_player_types = 0;
    for (i = 0; i < s.n_players; i++) s.players[i].type_id = 0;
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_OK, "no type table: every player of the default type");
    s.players[0].type_id = 1;
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_UNKNOWN_PLAYER_TYPE, "no type table, type 1");
    s = *good; s.player_types[0].player_decay = NAN;
    if (s.n_player_types > 0) CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_NOT_FINITE, "NaN in a player type");
    s = *good; s.n_player_types = GM_MAX_PLAYER_TYPES + 1;
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_TOO_MANY, "too many types");
    s = *good; s.n_players = GM_MAX_PLAYERS + 1;
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_TOO_MANY, "23 players");
    /* 12 players a side: every listed player made an own player. */
    s = *good;
    s.n_players = 0;
    for (i = 0; i < 12; i++) {
        gm_player pl = good->players[0];
        pl.side = GM_SIDE_OWN;
        pl.unum = (int)(i % 11) + 1;
        pl.goalie = 0;
        s.players[s.n_players++] = pl;
    }
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_TOO_MANY && strstr(gm_last_error(), "11"), "12 players a side");
    s.n_players = 11;
    for (i = 0; i < 11; i++) s.players[i].unum = 1;
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_INVALID, "a unum twice");
    s = *good; s.players[0].unum = 12;
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_INVALID, "unum 12");
    s = *good; s.players[0].side = 7;
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_INVALID, "side 7");
    s = *good; s.kicker_unum = 0;
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_INVALID, "no kicker");
    s = *good; s.play_mode = 200;
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_INVALID, "unknown play mode");
    s = *good; s.attacks_positive_x = 2;
    CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_INVALID, "attacks_positive_x 2");
    /* Two goalies on one side. */
    s = *good;
    for (i = 0; i < s.n_players; i++)
        if (s.players[i].side == GM_SIDE_OWN && s.players[i].seen) { s.players[i].goalie = 1; own++; }
    if (own > 1) CHECK(gm_decide(mlp, p, &s, NULL, &d) == GM_ERR_INVALID, "two goalies");

    CHECK(gm_features(p, good, centre, GM_KICK_SPEED_MAX, GM_SIGMA_KOK, out, GM_FEATURE_COUNT - 1) == GM_ERR_BUFFER, "short buffer");
    CHECK(gm_features(p, good, centre, GM_KICK_SPEED_MAX, GM_SIGMA_KOK, NULL, GM_FEATURE_COUNT) == GM_ERR_NULL, "NULL out");
    CHECK(gm_features(NULL, good, centre, GM_KICK_SPEED_MAX, GM_SIGMA_KOK, out, GM_FEATURE_COUNT) == GM_ERR_NULL, "NULL params");
    CHECK(gm_features(p, good, centre, NAN, GM_SIGMA_KOK, out, GM_FEATURE_COUNT) == GM_ERR_NOT_FINITE, "NaN speed");
    CHECK(gm_features(p, good, centre, GM_KICK_SPEED_MAX, 3, out, GM_FEATURE_COUNT) == GM_ERR_INVALID, "unknown sigma");
    CHECK(gm_features(p, good, centre, 2.0, GM_SIGMA_KOK, out, GM_FEATURE_COUNT) == GM_OK, "a given speed");
    CHECK(fx_same(out[6], 2.0), "kick_speed is the given speed: %g", out[6]);
}

int main(int argc, char **argv) {
    static fx_file fx;
    static fx_case c;
    gm_params *params[FX_MAX_WORLDS] = {0};
    gm_model *mlp, *lda;
    gm_status err = GM_OK;
    gm_scene first;
    int r, n = 0, shots = 0, have_first = 0, w;
    if (argc != 4) {
        fprintf(stderr, "usage: %s CASES.txt MODEL_DIR SCRATCH_DIR\n", argv[0]);
        return 2;
    }
    snprintf(model_dir, sizeof model_dir, "%s", argv[2]);
    snprintf(scratch_dir, sizeof scratch_dir, "%s", argv[3]);
    test_version_and_names();
    test_options();
    test_models();
    mlp = load("mlp.model.json", &err);
    lda = load("lda.model.json", &err);
    if (!mlp || !lda || !fx_open(&fx, argv[1])) {
        fprintf(stderr, "cannot load the fixture models or %s\n", argv[1]);
        return 2;
    }
    while ((r = fx_next(&fx, &c)) == 1) {
        gm_decision d;
        double out[GM_FEATURE_COUNT];
        int k;
        if (!params[c.world]) params[c.world] = fx_params(fx.world_source[c.world], &err);
        CHECK(params[c.world] != NULL, "parameters of world %d", c.world);
        if (!params[c.world]) break;
        CHECK(gm_decide(mlp, params[c.world], &c.scene, NULL, &d) == GM_OK, "%s: decide", c.name);
        CHECK(fx_same_decision(&d, &c.paper), "%s: the paper's decision differs from Rust's", c.name);
        shots += d.shoot;
        CHECK(gm_decide_kok(lda, params[c.world], &c.scene, NULL, &d) == GM_OK, "%s: decide kok", c.name);
        CHECK(fx_same_decision(&d, &c.kok), "%s: Kok's decision differs from Rust's", c.name);
        CHECK(gm_features(params[c.world], &c.scene, c.target, GM_KICK_SPEED_MAX, GM_SIGMA_KOK, out, GM_FEATURE_COUNT) == GM_OK, "%s: features", c.name);
        for (k = 0; k < GM_FEATURE_COUNT; k++)
            CHECK(fx_same(out[k], c.features[k]), "%s: %s is %.17g, Rust %.17g", c.name, gm_feature_name((size_t)k), out[k], c.features[k]);
        if (!have_first && c.scene.n_players >= 4 && c.scene.n_player_types > 0) {
            first = c.scene;
            have_first = 1;
        }
        n++;
    }
    CHECK(r == 0, "the fixture file reads to its end (stopped after %d cases)", n);
    CHECK(n >= 200, "several hundred cases: %d", n);
    test_params(fx.n_worlds > 0 && strncmp(fx.world_source[0], "server_param ", 13) == 0 ? fx.world_source[0] + 13 : NULL);
    for (w = 0; w < fx.n_worlds; w++) {
        if (have_first && params[w] && w == 0) test_bad_input(mlp, lda, params[w], &first);
        gm_params_free(params[w]);
    }
    gm_model_free(mlp);
    gm_model_free(lda);
    fx_close(&fx);
    printf("C: %d cases (%d paper shots), %d checks, %d failures\n", n, shots, checks, failures);
    return failures == 0 ? 0 : 1;
}
