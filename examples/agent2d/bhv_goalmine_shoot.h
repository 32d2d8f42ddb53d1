// Bhv_GoalmineShoot: the paper's shooting decision for a helios-base /
// agent2d player, computed by libgoalmine (the same Rust code goalmine's
// players and shot mining use). Written against librcsc's public headers;
// not compiled in goalmine's CI (see README.md).
#ifndef BHV_GOALMINE_SHOOT_H
#define BHV_GOALMINE_SHOOT_H

#include <rcsc/player/soccer_action.h>

#include <goalmine.h>

namespace rcsc {
class PlayerAgent;
class WorldModel;
}

class Bhv_GoalmineShoot : public rcsc::SoccerBehavior {
public:
    // Loads the model file once per process (`goalmine train ... -o model.json`).
    // Returns false (and logs gm_last_error()) if it cannot be used.
    static bool init(const char* model_path);

    // Kicks towards the best target when the paper's rule says shoot.
    bool execute(rcsc::PlayerAgent* agent) override;

    // The world model as a gm_scene (public so a team can test its filling).
    static void fill_scene(const rcsc::WorldModel& wm, gm_scene* scene);

private:
    static gm_model* S_model;
    static gm_params* S_params;
};

#endif
