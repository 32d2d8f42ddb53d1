//! The command and init parsers on any bytes: no panic, ever.

use goalmine_core::{PlayerId, Profile, Side};
use goalmine_engine::World;
use goalmine_net::server::player::{execute, Context, Slot};
use goalmine_net::server::{init, ProtocolParams};
use proptest::prelude::*;

fn command_like() -> impl Strategy<Value = Vec<u8>> {
    let word = prop::sample::select(vec![
        "(dash ", "(turn ", "(kick ", "(move ", "(catch ", "(tackle ", "(turn_neck ", "(say ", "(change_view ", "(pointto ",
        "(attentionto ", "(ear ", "(clang (ver ", "(change_focus ", "(score)", "(sense_body)", "(synch_see)", "(done)", "(bye)",
        "(init ", "(reconnect ", "(dispinit ", "(version ", "(goalie)", " ", ")", "(", "\"", "-", ".", "e", "1", "90", "-180",
        "1e308", "nan", "on", "off", "our", "opp", "l", "r", "wide", "low", "(l ", "(r ", "\0", "\n",
    ]);
    prop::collection::vec(word, 0..24).prop_map(|ws| ws.concat().into_bytes())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn player_commands_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..200), text in command_like()) {
        let mut world = World::new(Profile::v19(), 1).unwrap();
        let id = PlayerId::new(Side::Left, 3);
        world.connect(id, false);
        world.connect(PlayerId::new(Side::Right, 3), false);
        world.team_names = ["A".into(), "B".into()];
        let proto = ProtocolParams::default();
        let mut slot = Slot::new(id);
        slot.version = 19;
        for input in [&bytes, &text] {
            let mut text_replies = Vec::new();
            let mut replies = Vec::new();
            let mut ctx = Context { world: &mut world, proto: &proto, text_replies: &mut text_replies };
            let _ = execute(&mut slot, input, &mut ctx, &mut replies);
            prop_assert!(replies.len() <= input.len() + 1);
            // The engine takes whatever was accepted.
            let commands = [slot.pending; 22];
            goalmine_engine::step(&mut world, &commands, &mut ());
            slot.after_step();
        }
    }

    #[test]
    fn coach_commands_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..120), text in command_like(), unum in 0u8..=14) {
        use goalmine_net::server::audio::CoachAudio;
        use goalmine_net::server::coach::{online_coach_command, trainer_command, CoachConn};
        use goalmine_net::server::socket::ClientSocket;
        let mut world = World::new(Profile::v19(), 1).unwrap();
        world.connect_all();
        world.team_names = ["A".into(), "B".into()];
        let peer = std::net::UdpSocket::bind("127.0.0.1:0").unwrap().local_addr().unwrap();
        let socket = ClientSocket::open(peer, peer).unwrap();
        let mut conn = CoachConn::new(socket, 19, Some(Side::Left));
        let mut audio = CoachAudio::default();
        let mut reply = Vec::new();
        let inputs = [
            String::from_utf8_lossy(&bytes).into_owned(),
            String::from_utf8_lossy(&text).into_owned(),
            format!("(change_player_type A {unum} {unum})"),
            format!("(move (player B {unum}) 1 2 3 4 5)"),
            format!("(change_player_type {unum} {unum})"),
        ];
        for input in inputs {
            let _ = trainer_command(&input, &mut conn, &mut world, &mut audio, &mut (), &mut reply);
            let _ = online_coach_command(&input, &mut conn, &mut world, &mut audio, &mut reply);
        }
    }

    #[test]
    fn inits_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..200), text in command_like()) {
        for input in [&bytes, &text] {
            let _ = init::parse_player_port(input);
            let _ = init::parse_online_coach_init(input);
            let _ = init::parse_trainer_init(input);
            let _ = goalmine_log::rcl::client_commands(input).count();
        }
    }
}
