//! The committed C header is what cbindgen makes of the crate now: a change
//! of the API that is not regenerated fails here (CI runs it).
//! `GOALMINE_BLESS=1 cargo test -p goalmine-capi --test header` rewrites it.

use std::path::PathBuf;

#[test]
fn the_committed_header_is_what_cbindgen_generates() {
    let crate_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let config =
        cbindgen::Config::from_file(crate_dir.join("cbindgen.toml")).expect("cbindgen.toml reads");
    let mut generated = Vec::new();
    cbindgen::Builder::new()
        .with_crate(&crate_dir)
        .with_config(config)
        .generate()
        .expect("cbindgen parses the crate")
        .write(&mut generated);
    let generated = String::from_utf8(generated).expect("the header is UTF-8");
    let path = crate_dir.join("include/goalmine.h");
    if std::env::var_os("GOALMINE_BLESS").is_some() {
        std::fs::write(&path, &generated).expect("write the header");
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "{} is stale: regenerate it with GOALMINE_BLESS=1 cargo test -p goalmine-capi --test header",
        path.display()
    );
    for must in [
        "#ifdef __cplusplus",
        "extern \"C\"",
        "gm_decide(",
        "gm_features(",
        "typedef struct gm_scene",
    ] {
        assert!(generated.contains(must), "the header lacks {must}");
    }
}
