//! Keeps the wasm `target_features` section through the release profile's `strip = true`:
//! wasm-bindgen reads it to know which Wasm features (reference types, multi-value) the module
//! was built with.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if std::env::var("CARGO_CFG_TARGET_ARCH").as_deref() == Ok("wasm32") {
        println!("cargo:rustc-link-arg-cdylib=--keep-section=target_features");
    }
}
