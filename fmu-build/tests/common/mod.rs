//! What the integration tests of fmu-build share.

use std::path::PathBuf;

use fmu_build::package::workspace_root;

/// `target/fmu`, after checking that the three packaged FMUs are there (the test command
/// packages them first).
pub fn fmu_dir() -> PathBuf {
    let dir = workspace_root().join("target/fmu");
    for name in ["Vehicle.fmu", "Track.fmu", "VehicleTrack.fmu"] {
        assert!(
            dir.join(name).is_file(),
            "{} is missing: run `cargo run --release -p fmu-build -- package` first",
            dir.join(name).display()
        );
    }
    dir
}
