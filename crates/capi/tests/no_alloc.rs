//! After a thread's first call, gm_decide, gm_decide_kok and gm_features
//! allocate nothing: counted by a global allocator around real scenes.

mod support;

use goalmine::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::CString;
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards to the system allocator, only counting.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: the caller's layout, as for System.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: ptr came from System.alloc with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static COUNTING: Counting = Counting;

#[test]
fn decisions_and_variables_allocate_nothing_after_the_first_call() {
    let fx = support::fixtures(40);
    let w = &fx.worlds[fx.cases[0].world];
    let scenes: Vec<gm_scene> = fx
        .cases
        .iter()
        .filter(|c| c.world == fx.cases[0].world)
        .map(|c| support::scene_of(&c.frame, c.kicker, &w.types))
        .collect();
    let name = CString::new(w.source.trim_start_matches("profile ")).unwrap();
    let load = |f: &str| {
        let p = CString::new(support::model_fixture(f).to_str().unwrap()).unwrap();
        // SAFETY: a valid path; err may be NULL.
        unsafe { gm_model_load(p.as_ptr(), std::ptr::null_mut()) }
    };
    let (mlp, lda) = (load("mlp.model.json"), load("lda.model.json"));
    let params = if w.source.starts_with("profile ") {
        // SAFETY: a valid name.
        unsafe { gm_params_default(name.as_ptr(), std::ptr::null_mut()) }
    } else {
        let line = CString::new(w.source.trim_start_matches("server_param ")).unwrap();
        // SAFETY: a valid line.
        unsafe {
            gm_params_from_server_param(line.as_ptr(), std::ptr::null(), std::ptr::null_mut())
        }
    };
    assert!(!mlp.is_null() && !lda.is_null() && !params.is_null());
    let mut out = gm_decision::default();
    let mut features = [0.0; GM_FEATURE_COUNT];
    let run = |out: &mut gm_decision, features: &mut [f64; GM_FEATURE_COUNT]| {
        for s in &scenes {
            // SAFETY: valid handles, scenes and outputs.
            unsafe {
                assert_eq!(
                    gm_decide(mlp, params, s, std::ptr::null(), out),
                    gm_status::GM_OK
                );
                assert_eq!(
                    gm_decide_kok(lda, params, s, std::ptr::null(), out),
                    gm_status::GM_OK
                );
                let centre = gm_vec2 {
                    x: if s.attacks_positive_x == 1 {
                        52.5
                    } else {
                        -52.5
                    },
                    y: 0.0,
                };
                assert_eq!(
                    gm_features(
                        params,
                        s,
                        centre,
                        GM_KICK_SPEED_MAX,
                        GM_SIGMA_KOK,
                        features.as_mut_ptr(),
                        features.len()
                    ),
                    gm_status::GM_OK
                );
            }
        }
    };
    run(&mut out, &mut features); // the thread's buffers
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    assert!(
        before > 0,
        "the counter sees the allocations of building the fixtures"
    );
    run(&mut out, &mut features);
    let during = ALLOCATIONS.load(Ordering::Relaxed) - before;
    assert!(scenes.len() >= 20, "{} scenes", scenes.len());
    assert_eq!(
        during,
        0,
        "{} allocations in {} decisions and variable sets",
        during,
        3 * scenes.len()
    );
    // SAFETY: handles from the library, freed once.
    unsafe {
        gm_model_free(mlp);
        gm_model_free(lda);
        gm_params_free(params);
    }
}
