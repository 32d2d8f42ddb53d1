//! Play modes with rcssserver's ids and names (log-formats.md section 2.5).

use crate::Side;
use serde::{Deserialize, Serialize};

macro_rules! play_modes {
    ($( $variant:ident = $id:literal, $name:literal; )*) => {
        /// A play mode. The id is rcssserver's (the binary log's PM byte);
        /// the suffix names the side that takes the restart, scored, or offended.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
        #[repr(u8)]
        pub enum PlayMode { $( $variant = $id, )* }

        impl PlayMode {
            /// Every play mode, by id.
            pub const ALL: &'static [PlayMode] = &[ $( PlayMode::$variant, )* ];

            /// rcssserver's name (`kick_off_l`).
            pub fn name(self) -> &'static str {
                match self { $( PlayMode::$variant => $name, )* }
            }

            pub fn from_name(name: &str) -> Option<PlayMode> {
                match name { $( $name => Some(PlayMode::$variant), )* _ => None }
            }

            pub fn from_id(id: u8) -> Option<PlayMode> {
                match id { $( $id => Some(PlayMode::$variant), )* _ => None }
            }
        }
    };
}

play_modes! {
    Null = 0, "";
    BeforeKickOff = 1, "before_kick_off";
    TimeOver = 2, "time_over";
    PlayOn = 3, "play_on";
    KickOffL = 4, "kick_off_l";
    KickOffR = 5, "kick_off_r";
    KickInL = 6, "kick_in_l";
    KickInR = 7, "kick_in_r";
    FreeKickL = 8, "free_kick_l";
    FreeKickR = 9, "free_kick_r";
    CornerKickL = 10, "corner_kick_l";
    CornerKickR = 11, "corner_kick_r";
    GoalKickL = 12, "goal_kick_l";
    GoalKickR = 13, "goal_kick_r";
    GoalL = 14, "goal_l";
    GoalR = 15, "goal_r";
    DropBall = 16, "drop_ball";
    OffsideL = 17, "offside_l";
    OffsideR = 18, "offside_r";
    PenaltyKickL = 19, "penalty_kick_l";
    PenaltyKickR = 20, "penalty_kick_r";
    FirstHalfOver = 21, "first_half_over";
    Pause = 22, "pause";
    HumanJudge = 23, "human_judge";
    FoulChargeL = 24, "foul_charge_l";
    FoulChargeR = 25, "foul_charge_r";
    FoulPushL = 26, "foul_push_l";
    FoulPushR = 27, "foul_push_r";
    FoulMultipleAttackL = 28, "foul_multiple_attack_l";
    FoulMultipleAttackR = 29, "foul_multiple_attack_r";
    FoulBallOutL = 30, "foul_ballout_l";
    FoulBallOutR = 31, "foul_ballout_r";
    BackPassL = 32, "back_pass_l";
    BackPassR = 33, "back_pass_r";
    FreeKickFaultL = 34, "free_kick_fault_l";
    FreeKickFaultR = 35, "free_kick_fault_r";
    CatchFaultL = 36, "catch_fault_l";
    CatchFaultR = 37, "catch_fault_r";
    IndFreeKickL = 38, "indirect_free_kick_l";
    IndFreeKickR = 39, "indirect_free_kick_r";
    PenaltySetupL = 40, "penalty_setup_l";
    PenaltySetupR = 41, "penalty_setup_r";
    PenaltyReadyL = 42, "penalty_ready_l";
    PenaltyReadyR = 43, "penalty_ready_r";
    PenaltyTakenL = 44, "penalty_taken_l";
    PenaltyTakenR = 45, "penalty_taken_r";
    PenaltyMissL = 46, "penalty_miss_l";
    PenaltyMissR = 47, "penalty_miss_r";
    PenaltyScoreL = 48, "penalty_score_l";
    PenaltyScoreR = 49, "penalty_score_r";
    IllegalDefenseL = 50, "illegal_defense_l";
    IllegalDefenseR = 51, "illegal_defense_r";
}

impl PlayMode {
    pub fn id(self) -> u8 {
        self as u8
    }

    /// The side in the mode's suffix, if it has one.
    pub fn side(self) -> Option<Side> {
        let n = self.name();
        if n.ends_with("_l") {
            Some(Side::Left)
        } else if n.ends_with("_r") {
            Some(Side::Right)
        } else {
            None
        }
    }

    /// Builds a sided mode from its two variants.
    pub fn sided(side: Side, left: PlayMode, right: PlayMode) -> PlayMode {
        match side {
            Side::Left => left,
            Side::Right => right,
        }
    }

    pub fn kick_off(side: Side) -> Self {
        Self::sided(side, PlayMode::KickOffL, PlayMode::KickOffR)
    }
    pub fn kick_in(side: Side) -> Self {
        Self::sided(side, PlayMode::KickInL, PlayMode::KickInR)
    }
    pub fn free_kick(side: Side) -> Self {
        Self::sided(side, PlayMode::FreeKickL, PlayMode::FreeKickR)
    }
    pub fn indirect_free_kick(side: Side) -> Self {
        Self::sided(side, PlayMode::IndFreeKickL, PlayMode::IndFreeKickR)
    }
    pub fn corner_kick(side: Side) -> Self {
        Self::sided(side, PlayMode::CornerKickL, PlayMode::CornerKickR)
    }
    pub fn goal_kick(side: Side) -> Self {
        Self::sided(side, PlayMode::GoalKickL, PlayMode::GoalKickR)
    }
    pub fn goal(side: Side) -> Self {
        Self::sided(side, PlayMode::GoalL, PlayMode::GoalR)
    }
    pub fn offside(side: Side) -> Self {
        Self::sided(side, PlayMode::OffsideL, PlayMode::OffsideR)
    }
    pub fn foul_charge(side: Side) -> Self {
        Self::sided(side, PlayMode::FoulChargeL, PlayMode::FoulChargeR)
    }
    pub fn back_pass(side: Side) -> Self {
        Self::sided(side, PlayMode::BackPassL, PlayMode::BackPassR)
    }
    pub fn free_kick_fault(side: Side) -> Self {
        Self::sided(side, PlayMode::FreeKickFaultL, PlayMode::FreeKickFaultR)
    }
    pub fn catch_fault(side: Side) -> Self {
        Self::sided(side, PlayMode::CatchFaultL, PlayMode::CatchFaultR)
    }

    /// Modes in which the game clock stands still while the server steps.
    pub fn is_stoppage(self) -> bool {
        use PlayMode::*;
        matches!(
            self,
            GoalL | GoalR | OffsideL | OffsideR | FoulChargeL | FoulChargeR | FoulPushL | FoulPushR
                | BackPassL | BackPassR | FreeKickFaultL | FreeKickFaultR | CatchFaultL | CatchFaultR
                | IllegalDefenseL | IllegalDefenseR | FoulMultipleAttackL | FoulMultipleAttackR
                | FoulBallOutL | FoulBallOutR
        )
    }

    /// Restarts taken by one side with a free kick (kick_off, kick_in, free_kick,
    /// corner, goal_kick, indirect free kick): opponents keep their distance.
    pub fn is_free_kick_like(self) -> bool {
        use PlayMode::*;
        matches!(
            self,
            KickOffL | KickOffR | KickInL | KickInR | FreeKickL | FreeKickR | CornerKickL | CornerKickR
                | GoalKickL | GoalKickR | IndFreeKickL | IndFreeKickR
        )
    }

    /// Modes in which a kick fails (rcss-physics.md section 6.1).
    pub fn forbids_kick(self) -> bool {
        self == PlayMode::BeforeKickOff || self == PlayMode::TimeOver || self.is_stoppage()
    }

    pub fn is_goal(self) -> bool {
        matches!(self, PlayMode::GoalL | PlayMode::GoalR)
    }

    pub fn is_penalty(self) -> bool {
        (19..=20).contains(&self.id()) || (40..=49).contains(&self.id())
    }
}

impl std::fmt::Display for PlayMode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_and_names_round_trip() {
        for (i, m) in PlayMode::ALL.iter().enumerate() {
            assert_eq!(m.id() as usize, i);
            assert_eq!(PlayMode::from_id(m.id()), Some(*m));
            if i > 0 {
                assert_eq!(PlayMode::from_name(m.name()), Some(*m));
            }
        }
        assert_eq!(PlayMode::ALL.len(), 52);
        assert_eq!(PlayMode::GoalL.id(), 14);
        assert_eq!(PlayMode::IllegalDefenseR.id(), 51);
    }

    #[test]
    fn sides_and_classes() {
        assert_eq!(PlayMode::GoalKickR.side(), Some(Side::Right));
        assert_eq!(PlayMode::PlayOn.side(), None);
        assert!(PlayMode::GoalL.is_stoppage());
        assert!(!PlayMode::FreeKickL.is_stoppage());
        assert!(PlayMode::CornerKickL.is_free_kick_like());
        assert!(PlayMode::OffsideR.forbids_kick());
    }
}
