//! Link options of the cdylib that goes into every FMU.
//!
//! No version script is needed to export only the fmi2 functions: rustc exports exactly the
//! `#[no_mangle]` items of the crate graph, and the library links no crate that has others
//! (which is why fmi-rs is only a dev-dependency). Check with
//! `nm -D --defined-only target/release/librailvti.so`.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if std::env::var("CARGO_CFG_TARGET_OS").is_ok_and(|os| os == "linux") {
        // fmpy dlcloses the library after fmi2FreeInstance; Rust's thread-local destructors
        // would then run in unmapped code. `nodelete` keeps the library mapped.
        println!("cargo:rustc-cdylib-link-arg=-Wl,-z,nodelete");
    }
}
