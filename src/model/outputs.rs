//! What the model reports at an instant (MODEL.md "the quantities of interest").

/// One wheel's quantities.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelOutputs {
    /// Wheel–rail contact force `P_j` (N, ≥ 0).
    pub contact_force: f64,
    /// Primary suspension ("bearing") force `F_1` or `F_r` (N, compression positive).
    pub bearing_force: f64,
    /// Wheel centre displacement `w_wj` (m, downward).
    pub displacement: f64,
    /// Rail displacement under the wheel `w_r(x_j)` (m, downward).
    pub rail_displacement: f64,
    /// The wheel's radius deviation at the contact point `r_j(s_j)`: its flats and polygons
    /// (m).
    pub flat_depth: f64,
    /// The rail-top profile at the contact point `η(x_j)` (m, positive down; MODEL.md "Real
    /// track").
    pub rail_profile: f64,
    /// Position along the rail `x_j` (m).
    pub position: f64,
    /// Rolled distance `s_j` (m, MODEL.md "Wheel rotation").
    pub rolled_distance: f64,
}

/// The vehicle body quantities.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyOutputs {
    /// `w_c` (m).
    pub car_body_displacement: f64,
    /// `w_t` (m).
    pub bogie_displacement: f64,
    /// `ψ` (rad, positive lowers the front).
    pub bogie_pitch: f64,
}

/// Every wheel and body quantity at one instant; index 0 is the front (leading) wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    pub wheels: [WheelOutputs; 2],
    pub body: BodyOutputs,
}

/// One wheel of the vehicle on its own (`split::VehicleSubsystem`), in the vehicle's datum.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VehicleWheelOutputs {
    /// Tread displacement `w_wj − r_j(s)` (m, downward).
    pub tread_displacement: f64,
    /// Its rate `ẇ_wj − v·dr_j/ds` (m/s).
    pub tread_velocity: f64,
    /// Position along the rail `x_j` (m).
    pub position: f64,
    /// Its rate, the speed `v` (m/s).
    pub speed: f64,
    /// Rolled distance `s_j` (m, MODEL.md "Wheel rotation").
    pub rolled_distance: f64,
    /// Wheel centre displacement `w_wj` (m, downward).
    pub displacement: f64,
    /// Defect depth at the contact point `r_j(s)` (m).
    pub flat_depth: f64,
    /// Primary suspension ("bearing") force (N, compression positive).
    pub bearing_force: f64,
}

/// One wheel's contact as the track on its own reports it (`split::TrackSubsystem`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactOutputs {
    /// Wheel–rail contact force `P_j` (N, ≥ 0).
    pub contact_force: f64,
    /// Rail displacement under the wheel `w_r(x_j)` (m, downward).
    pub rail_displacement: f64,
    /// The rail-top profile at the contact point `η(x_j)` (m, positive down).
    pub rail_profile: f64,
}

/// One car body's quantities (a quarter car's body has no pitch of its own: 0).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CarOutputs {
    /// `w_c` (m).
    pub car_body_displacement: f64,
    /// `β` (rad, positive lowers the front).
    pub car_body_pitch: f64,
}

/// One bogie's quantities.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BogieOutputs {
    /// `w_t,i` (m).
    pub bogie_displacement: f64,
    /// `ψ_i` (rad, positive lowers the front).
    pub bogie_pitch: f64,
}

/// Every wheel, car body and bogie quantity of a vehicle made of cars at one instant, front to
/// rear (MODEL.md "Wagons and trains": car 1's wheels first, its leading bogie first).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ConsistOutputs {
    pub wheels: Vec<WheelOutputs>,
    pub cars: Vec<CarOutputs>,
    pub bogies: Vec<BogieOutputs>,
}

/// The vehicle on its own (`split::VehicleSubsystem`) at one instant, front to rear.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VehicleConsistOutputs {
    pub wheels: Vec<VehicleWheelOutputs>,
    pub cars: Vec<CarOutputs>,
    pub bogies: Vec<BogieOutputs>,
}
