//! Nonlinear Hertz wheel–rail contact with loss of contact (MODEL.md "Wheel–rail contact"),
//! and the two contacts as moving point loads on the rail.

use super::track::{PointLoad, Track};

/// Contact force `P = C_H·max(0, δ)^{3/2}` for the compression `δ = w_w − w_r − r` (m).
pub fn hertz_force(hertz_coefficient: f64, compression: f64) -> f64 {
    if compression > 0.0 {
        hertz_coefficient * compression * compression.sqrt()
    } else {
        0.0
    }
}

/// `dP/dδ = 1.5·C_H·√δ` (0 without contact).
pub fn hertz_stiffness(hertz_coefficient: f64, compression: f64) -> f64 {
    if compression > 0.0 {
        1.5 * hertz_coefficient * compression.sqrt()
    } else {
        0.0
    }
}

/// Compression under a static force `P ≥ 0`: `δ = (P/C_H)^{2/3}` (the exact inverse of
/// `hertz_force`, so the static solve needs no iteration).
pub fn hertz_compression(hertz_coefficient: f64, force: f64) -> f64 {
    if force > 0.0 {
        (force / hertz_coefficient).powf(2.0 / 3.0)
    } else {
        0.0
    }
}

/// Mode shapes at the last two positions of one wheel: RK4 evaluates each position twice
/// (stages 2 and 3) and the end of one step is the start of the next.
#[derive(Debug, Clone)]
pub(crate) struct ModeShapeCache {
    positions: [f64; 2],
    shapes: [Vec<f64>; 2],
    newest: usize,
}

impl ModeShapeCache {
    pub(crate) fn new(modes: usize) -> Self {
        ModeShapeCache {
            positions: [f64::NAN; 2],
            shapes: [vec![0.0; modes], vec![0.0; modes]],
            newest: 0,
        }
    }

    /// Index of the slot holding the shape at `x`, computing it if needed.
    #[inline(always)]
    pub(crate) fn slot(&mut self, track: &Track, x: f64) -> usize {
        for slot in 0..2 {
            if self.positions[slot].to_bits() == x.to_bits() {
                return slot;
            }
        }
        let slot = 1 - self.newest;
        track.mode_shape(x, &mut self.shapes[slot]);
        self.positions[slot] = x;
        self.newest = slot;
        slot
    }

    /// Keeps `shape`, computed elsewhere by `Track::mode_shape` at `x`, as the newest entry.
    pub(crate) fn store(&mut self, x: f64, shape: &[f64]) {
        if self.find(x).is_some() {
            return;
        }
        let slot = 1 - self.newest;
        let kept = &mut self.shapes[slot];
        let len = kept.len().min(shape.len());
        kept[..len].copy_from_slice(&shape[..len]);
        self.positions[slot] = x;
        self.newest = slot;
    }

    /// The shape at `x` if it is cached.
    pub(crate) fn find(&self, x: f64) -> Option<&[f64]> {
        (0..2)
            .find(|&slot| self.positions[slot].to_bits() == x.to_bits())
            .map(|slot| self.shapes[slot].as_slice())
    }

    pub(crate) fn shape(&self, slot: usize) -> &[f64] {
        &self.shapes[slot]
    }
}

/// The wheel–rail contacts acting on the track: the Hertz law at each wheel and the moving
/// point loads it puts on the rail (MODEL.md "Wheel–rail contact"), shared by the monolithic
/// model and the track subsystem. Wheels are taken in their order; with two wheels the loads
/// go to the track as two point loads (the paper's quarter car, unchanged bit for bit), with
/// any other count as their generalized forces summed in wheel order.
#[derive(Debug, Clone)]
pub(crate) struct WheelRailContacts {
    pub(crate) hertz_coefficient: f64,
    shapes: Vec<ModeShapeCache>,
    /// Work space: the cache slot of each wheel, the generalized forces of the loads.
    slots: Vec<usize>,
    generalized: Vec<f64>,
}

impl WheelRailContacts {
    /// The contacts of `wheels` wheels on a rail of `modes` modes.
    pub(crate) fn new(hertz_coefficient: f64, modes: usize, wheels: usize) -> Self {
        WheelRailContacts {
            hertz_coefficient,
            shapes: (0..wheels).map(|_| ModeShapeCache::new(modes)).collect(),
            slots: vec![0; wheels],
            generalized: if wheels == 2 {
                Vec::new()
            } else {
                vec![0.0; modes]
            },
        }
    }

    /// The contact forces into `forces` for wheel treads at `tread` (wheel centre minus defect
    /// depth) over `positions` (window coordinates), and the track's rate of change under them
    /// into `track_rate`.
    #[inline(always)]
    pub(crate) fn track_derivative(
        &mut self,
        track: &mut Track,
        track_state: &[f64],
        positions: &[f64],
        tread: &[f64],
        forces: &mut [f64],
        track_rate: &mut [f64],
    ) {
        if let ([first, second], [x0, x1]) = (self.shapes.as_mut_slice(), positions) {
            let slots = [first.slot(track, *x0), second.slot(track, *x1)];
            let caches = [&*first, &*second];
            for j in 0..2 {
                let rail = track.rail_displacement(track_state, caches[j].shape(slots[j]));
                forces[j] = hertz_force(self.hertz_coefficient, tread[j] - rail);
            }
            let loads = [
                PointLoad {
                    force: forces[0],
                    shape: caches[0].shape(slots[0]),
                },
                PointLoad {
                    force: forces[1],
                    shape: caches[1].shape(slots[1]),
                },
            ];
            track.derivative(track_state, &loads, track_rate);
            return;
        }
        for (j, cache) in self.shapes.iter_mut().enumerate() {
            self.slots[j] = cache.slot(track, positions[j]);
        }
        for (j, cache) in self.shapes.iter().enumerate() {
            let rail = track.rail_displacement(track_state, cache.shape(self.slots[j]));
            forces[j] = hertz_force(self.hertz_coefficient, tread[j] - rail);
        }
        // Σ_j P_j sin(kπx_j/l) in wheel order.
        let generalized = &mut self.generalized;
        for (j, cache) in self.shapes.iter().enumerate() {
            let (force, shape) = (forces[j], cache.shape(self.slots[j]));
            if j == 0 {
                for (g, s) in generalized.iter_mut().zip(shape) {
                    *g = force * s;
                }
            } else {
                for (g, s) in generalized.iter_mut().zip(shape) {
                    *g += force * s;
                }
            }
        }
        track.derivative_generalized(track_state, generalized, track_rate);
    }

    /// Keeps the mode shape `shape` of wheel `wheel` at `x` (computed by `Track::mode_shape`
    /// elsewhere, the exponential integrator's), so that `rail_displacement` there finds it.
    pub(crate) fn keep_shape(&mut self, wheel: usize, x: f64, shape: &[f64]) {
        if let Some(cache) = self.shapes.get_mut(wheel) {
            cache.store(x, shape);
        }
    }

    /// `w_r(x)` under wheel `wheel` at `x`, from the cached mode shape when there is one.
    pub(crate) fn rail_displacement(
        &self,
        track: &Track,
        track_state: &[f64],
        wheel: usize,
        x: f64,
    ) -> f64 {
        match self.shapes.get(wheel).and_then(|cache| cache.find(x)) {
            Some(shape) => track.rail_displacement(track_state, shape),
            None => track.rail_displacement(track_state, &track.mode_shape_at(x)),
        }
    }
}
