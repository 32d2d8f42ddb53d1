// libgoalmine from C++17: the header under extern "C", handles owned by
// unique_ptr, the parity fixtures, bad input, and threads: each has its own
// last error, and several decide at once with one shared model.
// usage: test_goalmine_cpp CASES.txt MODEL_DIR SCRATCH_DIR
#include "fixture.h"

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
    if (!ok) {
        ++failures;
        std::fprintf(stderr, "FAIL: %s (last error: %s)\n", what.c_str(), gm_last_error());
    }
}

struct ModelFree {
    void operator()(gm_model* m) const { gm_model_free(m); }
};
struct ParamsFree {
    void operator()(gm_params* p) const { gm_params_free(p); }
};
using Model = std::unique_ptr<gm_model, ModelFree>;
using Params = std::unique_ptr<gm_params, ParamsFree>;

Model load(const std::string& dir, const char* name) {
    gm_status err = GM_OK;
    Model m(gm_model_load((dir + "/" + name).c_str(), &err));
    check(m && err == GM_OK, std::string("load ") + name);
    return m;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s CASES.txt MODEL_DIR SCRATCH_DIR\n", argv[0]);
        return 2;
    }
    const std::string models = argv[2];
    Model mlp = load(models, "mlp.model.json");
    Model lda = load(models, "lda.model.json");
    if (!mlp || !lda) return 2;

    static fx_file fx;
    if (!fx_open(&fx, argv[1])) return 2;
    std::vector<Params> params;
    std::vector<fx_case> cases;
    static fx_case c;
    int r;
    while ((r = fx_next(&fx, &c)) == 1) {
        while (static_cast<int>(params.size()) < fx.n_worlds) {
            gm_status err = GM_OK;
            params.emplace_back(fx_params(fx.world_source[params.size()], &err));
            check(params.back() != nullptr, "world parameters");
        }
        cases.push_back(c);
    }
    check(r == 0, "the fixture file reads to its end");
    check(cases.size() >= 200, "several hundred cases");
    fx_close(&fx);

    // Every case, as the C program does.
    int shots = 0;
    for (const fx_case& k : cases) {
        gm_params* p = params[static_cast<size_t>(k.world)].get();
        gm_decision d{};
        check(gm_decide(mlp.get(), p, &k.scene, nullptr, &d) == GM_OK && fx_same_decision(&d, &k.paper), std::string(k.name) + ": paper");
        shots += d.shoot;
        check(gm_decide_kok(lda.get(), p, &k.scene, nullptr, &d) == GM_OK && fx_same_decision(&d, &k.kok), std::string(k.name) + ": kok");
        double out[GM_FEATURE_COUNT];
        check(gm_features(p, &k.scene, k.target, GM_KICK_SPEED_MAX, GM_SIGMA_KOK, out, GM_FEATURE_COUNT) == GM_OK, "features");
        for (int i = 0; i < GM_FEATURE_COUNT; ++i) check(fx_same(out[i], k.features[i]), std::string(k.name) + ": " + gm_feature_name(static_cast<size_t>(i)));
    }

    // Bad input from C++ (the C program goes through every case).
    gm_status err = GM_OK;
    check(gm_model_load((models + "/missing.json").c_str(), &err) == nullptr && err == GM_ERR_IO, "missing model");
    gm_scene bad = cases.front().scene;
    bad.ball_pos.y = NAN;
    gm_decision d{};
    check(gm_decide(mlp.get(), params[0].get(), &bad, nullptr, &d) == GM_ERR_NOT_FINITE, "NaN ball");
    check(std::string(gm_last_error()).find("ball_pos") != std::string::npos, "the message names ball_pos");

    // The last error is per thread: a fresh thread has none; its own failure stays its own.
    std::string other_before, other_after;
    std::thread t([&] {
        other_before = gm_last_error();
        gm_decision x{};
        gm_decide(nullptr, nullptr, nullptr, nullptr, &x);
        other_after = gm_last_error();
    });
    t.join();
    check(other_before.empty(), "a new thread starts without an error");
    check(other_after.find("model is NULL") != std::string::npos, "its own error");
    check(std::string(gm_last_error()).find("ball_pos") != std::string::npos, "this thread's error is unchanged");

    // Four threads decide every case at once with the shared model: the same results.
    std::atomic<int> wrong{0};
    std::vector<std::thread> pool;
    for (int i = 0; i < 4; ++i) {
        pool.emplace_back([&, i] {
            for (size_t j = static_cast<size_t>(i); j < cases.size(); j += 2) {
                gm_decision x{};
                const fx_case& k = cases[j];
                if (gm_decide(mlp.get(), params[static_cast<size_t>(k.world)].get(), &k.scene, nullptr, &x) != GM_OK || !fx_same_decision(&x, &k.paper)) ++wrong;
            }
        });
    }
    for (std::thread& th : pool) th.join();
    check(wrong == 0, "concurrent decisions equal the single-threaded ones");

    std::printf("C++: %zu cases (%d paper shots), %d failures\n", cases.size(), shots, failures);
    return failures == 0 ? 0 : 1;
}
