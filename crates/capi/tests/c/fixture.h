/* Reads the fixture cases the Rust parity test writes (tests/parity.rs):
 * each case is a scene as plain values, filled into a gm_scene the way a
 * C team fills it from its world model, and the decisions and variables the
 * Rust side computed. Plain C99, also compiled as C++17. */
#ifndef GOALMINE_TEST_FIXTURE_H
#define GOALMINE_TEST_FIXTURE_H

#include "goalmine.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FX_MAX_WORLDS 8
#define FX_LINE 65536

typedef struct fx_decision {
    int shoot, evaluated, best_index;
    double target_x, target_y, kick_speed, kick_direction, p_inside_posts, score, value;
} fx_decision;

typedef struct fx_case {
    int world;
    char name[256];
    gm_scene scene;
    fx_decision paper, kok;
    gm_vec2 target;
    double features[GM_FEATURE_COUNT];
} fx_case;

typedef struct fx_file {
    FILE *f;
    int n_worlds;
    /* "profile v19" or "server_param (server_param ...)" */
    char *world_source[FX_MAX_WORLDS];
    char line[FX_LINE];
} fx_file;

/* Reads doubles from a line ("NaN", "inf" as Rust prints them). */
static inline const char *fx_doubles(const char *p, double *out, int n) {
    int i;
    for (i = 0; i < n; i++) {
        char *end;
        out[i] = strtod(p, &end);
        if (end == p) return NULL;
        p = end;
    }
    return p;
}

static inline int fx_decision_line(const char *line, const char *tag, fx_decision *d) {
    char head[16];
    int used = 0;
    double v[7];
    if (sscanf(line, "%15s %d %d %d%n", head, &d->shoot, &d->evaluated, &d->best_index, &used) != 4) return 0;
    if (strcmp(head, tag) != 0 || !fx_doubles(line + used, v, 7)) return 0;
    d->target_x = v[0]; d->target_y = v[1]; d->kick_speed = v[2]; d->kick_direction = v[3];
    d->p_inside_posts = v[4]; d->score = v[5]; d->value = v[6];
    return 1;
}

static inline int fx_open(fx_file *fx, const char *path) {
    memset(fx, 0, sizeof *fx);
    fx->f = fopen(path, "r");
    return fx->f != NULL;
}

static inline void fx_close(fx_file *fx) {
    int i;
    for (i = 0; i < fx->n_worlds; i++) free(fx->world_source[i]);
    if (fx->f) fclose(fx->f);
}

static inline int fx_getline(fx_file *fx) {
    size_t n;
    if (!fgets(fx->line, FX_LINE, fx->f)) return 0;
    n = strlen(fx->line);
    if (n > 0 && fx->line[n - 1] == '\n') fx->line[n - 1] = '\0';
    return 1;
}

/* The next case (world lines before it are stored); 0 at the end, -1 on a malformed file. */
static inline int fx_next(fx_file *fx, fx_case *c) {
    int i;
    memset(c, 0, sizeof *c);
    for (;;) {
        if (!fx_getline(fx)) return 0;
        if (strncmp(fx->line, "world ", 6) == 0) {
            int w, used = 0;
            size_t len;
            if (sscanf(fx->line, "world %d %n", &w, &used) != 1 || w != fx->n_worlds || w >= FX_MAX_WORLDS) return -1;
            len = strlen(fx->line + used);
            fx->world_source[w] = (char *)malloc(len + 1);
            memcpy(fx->world_source[w], fx->line + used, len + 1);
            fx->n_worlds++;
            continue;
        }
        if (sscanf(fx->line, "case %d %255s", &c->world, c->name) == 2) break;
        return -1;
    }
    {
        gm_scene *s = &c->scene;
        unsigned n_players, n_types;
        int used = 0;
        double b[4];
        const char *p;
        if (!fx_getline(fx)) return -1;
        if (sscanf(fx->line, "scene %d %d %u %d%n", &s->attacks_positive_x, &s->kicker_unum, &s->cycle, &s->play_mode, &used) != 4) return -1;
        p = fx_doubles(fx->line + used, b, 4);
        if (!p || sscanf(p, "%u %u", &n_players, &n_types) != 2) return -1;
        if (n_players > GM_MAX_PLAYERS || n_types > GM_MAX_PLAYER_TYPES) return -1;
        s->ball_pos.x = b[0]; s->ball_pos.y = b[1]; s->ball_vel.x = b[2]; s->ball_vel.y = b[3];
        s->n_players = n_players;
        s->n_player_types = n_types;
        for (i = 0; i < (int)n_players; i++) {
            gm_player *pl = &s->players[i];
            double v[6];
            if (!fx_getline(fx)) return -1;
            if (sscanf(fx->line, "p %d %d%n", &pl->side, &pl->unum, &used) != 2) return -1;
            p = fx_doubles(fx->line + used, v, 6);
            if (!p || sscanf(p, "%d %d %d", &pl->type_id, &pl->goalie, &pl->seen) != 3) return -1;
            pl->pos.x = v[0]; pl->pos.y = v[1]; pl->vel.x = v[2]; pl->vel.y = v[3];
            pl->body = v[4]; pl->neck = v[5];
        }
        for (i = 0; i < (int)n_types; i++) {
            gm_player_type *t = &s->player_types[i];
            double v[14];
            if (!fx_getline(fx)) return -1;
            if (sscanf(fx->line, "t %d%n", &t->id, &used) != 1 || !fx_doubles(fx->line + used, v, 14)) return -1;
            t->player_speed_max = v[0]; t->stamina_inc_max = v[1]; t->player_decay = v[2];
            t->inertia_moment = v[3]; t->dash_power_rate = v[4]; t->player_size = v[5];
            t->kickable_margin = v[6]; t->kick_rand = v[7]; t->extra_stamina = v[8];
            t->effort_max = v[9]; t->effort_min = v[10]; t->kick_power_rate = v[11];
            t->foul_detect_probability = v[12]; t->catchable_area_l_stretch = v[13];
        }
    }
    if (!fx_getline(fx) || !fx_decision_line(fx->line, "paper", &c->paper)) return -1;
    if (!fx_getline(fx) || !fx_decision_line(fx->line, "kok", &c->kok)) return -1;
    {
        double v[2 + GM_FEATURE_COUNT];
        if (!fx_getline(fx) || strncmp(fx->line, "features", 8) != 0) return -1;
        if (!fx_doubles(fx->line + 8, v, 2 + GM_FEATURE_COUNT)) return -1;
        c->target.x = v[0];
        c->target.y = v[1];
        memcpy(c->features, v + 2, sizeof c->features);
    }
    if (!fx_getline(fx) || strcmp(fx->line, "end") != 0) return -1;
    return 1;
}

/* Equal to 1e-12, NaN equal to NaN. */
static inline int fx_same(double a, double b) {
    return (isnan(a) && isnan(b)) || fabs(a - b) <= 1e-12;
}

static inline int fx_same_decision(const gm_decision *d, const fx_decision *e) {
    return d->shoot == e->shoot && d->evaluated == e->evaluated && d->best_index == e->best_index &&
           fx_same(d->target.x, e->target_x) && fx_same(d->target.y, e->target_y) &&
           fx_same(d->kick_speed, e->kick_speed) && fx_same(d->kick_direction, e->kick_direction) &&
           fx_same(d->p_inside_posts, e->p_inside_posts) && fx_same(d->score, e->score) && fx_same(d->value, e->value);
}

/* Parameters for a world line. */
static inline gm_params *fx_params(const char *source, gm_status *err) {
    if (strncmp(source, "profile ", 8) == 0) return gm_params_default(source + 8, err);
    if (strncmp(source, "server_param ", 13) == 0) return gm_params_from_server_param(source + 13, NULL, err);
    *err = GM_ERR_INVALID;
    return NULL;
}

#endif
