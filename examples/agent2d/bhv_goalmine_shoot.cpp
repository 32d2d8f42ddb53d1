// See bhv_goalmine_shoot.h. librcsc's world model is in the team's own
// coordinates (it always attacks x = +52.5), so attacks_positive_x = 1.
#include "bhv_goalmine_shoot.h"

#if __has_include("basic_actions/body_smart_kick.h")
// helios-base today: the basic actions live in the team, in the global namespace.
#include "basic_actions/body_smart_kick.h"
using SmartKick = Body_SmartKick;
#else
// agent2d on librcsc <= 4.1: the basic actions are librcsc's.
#include <rcsc/action/body_smart_kick.h>
using SmartKick = rcsc::Body_SmartKick;
#endif
#include <rcsc/common/logger.h>
#include <rcsc/common/player_type.h>
#include <rcsc/common/server_param.h>
#include <rcsc/player/abstract_player_object.h>
#include <rcsc/player/player_agent.h>
#include <rcsc/player/world_model.h>

#include <cstdio>
#include <string>

gm_model* Bhv_GoalmineShoot::S_model = nullptr;
gm_params* Bhv_GoalmineShoot::S_params = nullptr;

namespace {

// The server parameters the decision reads, from rcsc::ServerParam, by rcssserver's names.
void set_server_params(gm_params* params) {
    const rcsc::ServerParam& sp = rcsc::ServerParam::i();
    const std::pair<const char*, double> values[] = {
        {"goal_width", sp.goalWidth()},       {"ball_size", sp.ballSize()},
        {"ball_decay", sp.ballDecay()},       {"ball_speed_max", sp.ballSpeedMax()},
        {"ball_accel_max", sp.ballAccelMax()}, {"maxpower", sp.maxPower()},
        {"catchable_area_l", sp.catchAreaLength()}, {"catchable_area_w", sp.catchAreaWidth()},
        {"max_dash_power", sp.maxDashPower()},
    };
    for (const auto& v : values) {
        char text[64];
        std::snprintf(text, sizeof text, "%.17g", v.second);
        if (gm_params_set(params, v.first, text) != GM_OK)
            std::fprintf(stderr, "goalmine: %s\n", gm_last_error());
    }
}

// SelfObject and PlayerObject are both AbstractPlayerObjects.
void fill_player(const rcsc::AbstractPlayerObject& p, int side, gm_player* out) {
    out->side = side;
    out->unum = p.unum();
    out->pos = gm_vec2{p.pos().x, p.pos().y};
    out->vel = gm_vec2{p.vel().x, p.vel().y};
    out->body = p.body().degree();
    out->neck = 0.0;  // only the kicker's neck enters the variables
    out->type_id = p.playerTypePtr() ? p.playerTypePtr()->id() : 0;  // unknown: the default type
    out->goalie = p.goalie() ? 1 : 0;
    out->seen = (p.unum() >= 1 && p.posCount() < 10) ? 1 : 0;
}

}  // namespace

bool Bhv_GoalmineShoot::init(const char* model_path) {
    gm_status err = GM_OK;
    S_params = gm_params_default("v19", &err);
    S_model = S_params ? gm_model_load(model_path, &err) : nullptr;
    if (!S_model) {
        std::fprintf(stderr, "goalmine: %s\n", gm_last_error());
        return false;
    }
    set_server_params(S_params);
    return true;
}

void Bhv_GoalmineShoot::fill_scene(const rcsc::WorldModel& wm, gm_scene* s) {
    *s = gm_scene{};
    s->ball_pos = gm_vec2{wm.ball().pos().x, wm.ball().pos().y};
    s->ball_vel = gm_vec2{wm.ball().vel().x, wm.ball().vel().y};
    s->kicker_unum = wm.self().unum();
    s->cycle = static_cast<uint32_t>(wm.time().cycle());
    s->play_mode = 3;  // play_on: the decision does not depend on it
    s->attacks_positive_x = 1;
    gm_player& me = s->players[s->n_players++];
    fill_player(wm.self(), GM_SIDE_OWN, &me);
    me.neck = wm.self().neck().degree();
    me.seen = 1;
    for (const rcsc::PlayerObject* p : wm.teammatesFromSelf())
        if (p->unum() >= 1 && s->n_players < GM_MAX_PLAYERS) fill_player(*p, GM_SIDE_OWN, &s->players[s->n_players++]);
    for (const rcsc::PlayerObject* p : wm.opponentsFromSelf())
        if (p->unum() >= 1 && s->n_players < GM_MAX_PLAYERS) fill_player(*p, GM_SIDE_OPPONENT, &s->players[s->n_players++]);
    for (const auto& kv : rcsc::PlayerTypeSet::i().playerTypeMap()) {
        if (s->n_player_types >= GM_MAX_PLAYER_TYPES) break;
        const rcsc::PlayerType& t = kv.second;
        s->player_types[s->n_player_types++] = gm_player_type{
            t.id(), t.playerSpeedMax(), t.staminaIncMax(), t.playerDecay(), t.inertiaMoment(), t.dashPowerRate(),
            t.playerSize(), t.kickableMargin(), t.kickRand(), t.extraStamina(), t.effortMax(), t.effortMin(),
            t.kickPowerRate(), t.foulDetectProbability(), t.catchAreaLengthStretch()};
    }
}

bool Bhv_GoalmineShoot::execute(rcsc::PlayerAgent* agent) {
    const rcsc::WorldModel& wm = agent->world();
    if (!S_model || !wm.self().isKickable()) return false;
    static thread_local gm_scene scene;  // 5.5 KB: filled in place, no allocation
    fill_scene(wm, &scene);
    gm_decision d;
    if (gm_decide(S_model, S_params, &scene, nullptr, &d) != GM_OK) {
        rcsc::dlog.addText(rcsc::Logger::SHOOT, "goalmine: %s", gm_last_error());
        return false;
    }
    if (!d.shoot) return false;
    rcsc::dlog.addText(rcsc::Logger::SHOOT, "goalmine: shoot at (%.2f %.2f) p=%.2f score=%.2f", d.target.x, d.target.y,
                       d.p_inside_posts, d.score);
    // One kick at the speed the decision planned (its variables are those of this kick).
    return SmartKick(rcsc::Vector2D(d.target.x, d.target.y), d.kick_speed, d.kick_speed * 0.96, 1).execute(agent);
}
