//! SSP packaging of the split pair.
use std::path::{Path, PathBuf};
pub fn write_ssp(_fmu_dir: &Path, out: &Path) -> Result<PathBuf, String> {
    Err(format!("{}: not written yet", out.display()))
}
