//! MODEL.md "Initial state": the quasi-static moving start, written once for the monolithic
//! model and the track subsystem.

/// Step of the central difference of the quasi-static moving start (m).
const MOVING_START_STEP: f64 = 1e-4;

/// `y(0)` static and `ẏ(0) = v·∂y_static/∂x_0` by a central difference of two static solves.
///
/// `static_at(shift)` is the static state with the vehicle shifted by `shift` along the rail
/// (the flats rolling along with it). The state is made of second-order blocks starting at
/// `blocks` (each running to the next start, or to the end): the first half of a block holds
/// displacements, the second half their rates. `positions` are the wheels' positions (front,
/// rear) on a rail of `rail_length`: the difference step stays within half the margin to the
/// supports.
pub(crate) fn moving_start(
    speed: f64,
    positions: [f64; 2],
    rail_length: f64,
    blocks: &[usize],
    static_at: impl Fn(f64) -> Vec<f64>,
) -> Vec<f64> {
    let mut state = static_at(0.0);
    if speed == 0.0 {
        return state;
    }
    let margin = positions[1].min(rail_length - positions[0]);
    let eps = MOVING_START_STEP.min(0.5 * margin);
    let ahead = static_at(eps);
    let behind = static_at(-eps);
    for (k, &first) in blocks.iter().enumerate() {
        let last = blocks.get(k + 1).copied().unwrap_or(state.len());
        let half = (last - first) / 2;
        for i in 0..half {
            state[first + half + i] = speed * (ahead[first + i] - behind[first + i]) / (2.0 * eps);
        }
    }
    state
}
