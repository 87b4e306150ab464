//! The real track as FMU variables (MODEL.md "Real track" and "Support defects"): the
//! generated rail-top profile (`track.profile.*`), the support defects of up to four sleepers
//! (`track.defect[k].*`), the polygons of each wheel (`wheel[j].polygon[m].*`) and the output
//! `wheel[j].railProfile`. Start values come from the library's defaults (the perfect rail,
//! round wheels, no defect), so XML, FMU and library share one source.

use super::Output;
use crate::fmi::{Causality, EnumerationItem, EnumerationType, Values, Variability, Variable};
use crate::model::params::{
    Polygon, ProfileSpectrum, SupportDefect, TrackProfile, MAX_POLYGONS_PER_WHEEL,
    MAX_POLYGON_ORDER,
};
use crate::model::{ContactOutputs, WheelOutputs};

/// Support-defect slots of the FMUs (`track.defect[1..4]`).
pub const DEFECT_SLOTS: usize = 4;

/// `track.profile.spectrum` (FMI 2.0 §2.2.3), in the order of MODEL.md's list.
pub static PROFILE_SPECTRUM_TYPE: EnumerationType = EnumerationType {
    name: "ProfileSpectrum",
    description: "Spectral density a rail-top profile is generated from (MODEL.md \"Real track\")",
    items: &[
        item(0, "none", "No generated profile"),
        item(1, "fra1", "FRA track class 1 (Fryba), band 1.524-304.8 m"),
        item(2, "fra2", "FRA track class 2"),
        item(3, "fra3", "FRA track class 3"),
        item(4, "fra4", "FRA track class 4"),
        item(5, "fra5", "FRA track class 5"),
        item(6, "fra6", "FRA track class 6 (the best)"),
        item(
            7,
            "germanLow",
            "German high-speed spectrum, low disturbance, band 3-150 m",
        ),
        item(
            8,
            "germanHigh",
            "German high-speed spectrum, high disturbance",
        ),
    ],
};

const fn item(value: i32, name: &'static str, description: &'static str) -> EnumerationItem {
    EnumerationItem {
        name,
        value,
        description,
    }
}

/// `track.profile.{spectrum,seed,minWavelength,maxWavelength,scale}`.
pub fn profile_variables() -> Vec<Variable> {
    let defaults = TrackProfile::default();
    let length = |name: &'static str, description: &'static str, start: f64| {
        Variable::real(name, description, Causality::Parameter, Variability::Fixed)
            .unit("m", None)
            .start(start)
    };
    vec![
        Variable::enumeration(
            "track.profile.spectrum",
            "Spectrum the rail-top profile eta(x) is generated from, by seed, for any distance \
             (none = 0, fra1..fra6 = 1..6, germanLow = 7, germanHigh = 8)",
            Causality::Parameter,
            Variability::Fixed,
            &PROFILE_SPECTRUM_TYPE,
        )
        .start_integer(spectrum_value(defaults.spectrum)),
        Variable::integer(
            "track.profile.seed",
            "Seed of the generated rail-top profile: eta depends on x and the seed alone",
            Causality::Parameter,
            Variability::Fixed,
        )
        .integer_bounds(Some(0), None)
        .start_integer(i32::try_from(defaults.seed).unwrap_or(0)),
        length(
            "track.profile.minWavelength",
            "Shortest wavelength of the generated profile (0 = the spectrum's band)",
            defaults.min_wavelength,
        ),
        length(
            "track.profile.maxWavelength",
            "Longest wavelength of the generated profile (0 = the spectrum's band)",
            defaults.max_wavelength,
        ),
        Variable::real(
            "track.profile.scale",
            "Factor on the rail-top profile eta (measured and generated alike; 0 = a perfect \
             rail)",
            Causality::Parameter,
            Variability::Fixed,
        )
        .start(defaults.scale),
    ]
}

fn spectrum_value(spectrum: ProfileSpectrum) -> i32 {
    i32::try_from(spectrum.index()).unwrap_or(0)
}

/// Reads `track.profile.*` into `profile` (its file is left as it is).
pub fn read_profile(values: &Values, profile: &mut TrackProfile) -> Result<(), String> {
    let value = values.integer("track.profile.spectrum")?;
    let Some(spectrum) = ProfileSpectrum::from_index(i64::from(value)) else {
        return Err(format!(
            "track.profile.spectrum: {value} is not an item of {} ({})",
            PROFILE_SPECTRUM_TYPE.name,
            PROFILE_SPECTRUM_TYPE.items_text()
        ));
    };
    profile.spectrum = spectrum;
    let seed = values.integer("track.profile.seed")?;
    profile.seed = u64::try_from(seed)
        .map_err(|_| format!("track.profile.seed must be at least 0, got {seed}"))?;
    profile.min_wavelength = values.real("track.profile.minWavelength")?;
    profile.max_wavelength = values.real("track.profile.maxWavelength")?;
    profile.scale = values.real("track.profile.scale")?;
    Ok(())
}

fn defect_name(slot: usize, field: &str) -> String {
    format!("track.defect[{slot}].{field}")
}

/// `track.defect[k].{sleeper,gap,padStiffnessFactor,…}` for k = 1..4. The slots start unused
/// (sleeper 0 in the first, and nominal supports); their sleepers start apart (0, −1, −2, −3) so
/// that setting the factors of one slot never makes two slots name the same sleeper.
pub fn defect_variables() -> Vec<Variable> {
    let mut variables = Vec::new();
    for slot in 1..=DEFECT_SLOTS {
        let nominal = SupportDefect::nominal(1 - slot as i64);
        variables.push(
            Variable::integer(
                defect_name(slot, "sleeper"),
                format!(
                    "Sleeper i of the line (at x = i l_s) with support defect {slot}; 0 = \
                     unused, and a slot with nominal values has no effect"
                ),
                Causality::Parameter,
                Variability::Fixed,
            )
            .start_integer(i32::try_from(nominal.sleeper).unwrap_or(0)),
        );
        variables.push(
            Variable::real(
                defect_name(slot, "gap"),
                format!(
                    "Gap under the sleeper of defect {slot} (>= 0; a hanging sleeper: its \
                     ballast acts only once the gap is closed)"
                ),
                Causality::Parameter,
                Variability::Fixed,
            )
            .unit("m", Some("mm"))
            .start(nominal.gap),
        );
        for (field, value) in nominal.factors() {
            variables.push(
                Variable::real(
                    defect_name(slot, field),
                    format!("{} of defect {slot} (1 = nominal)", factor_words(field)),
                    Causality::Parameter,
                    Variability::Fixed,
                )
                .start(value),
            );
        }
    }
    variables
}

fn factor_words(field: &str) -> &'static str {
    match field {
        "padStiffnessFactor" => "Factor on the rail pad stiffness K_p",
        "padDampingFactor" => "Factor on the rail pad damping C_p",
        "ballastStiffnessFactor" => "Factor on the ballast stiffness K_b",
        _ => "Factor on the ballast damping C_b",
    }
}

/// The support defects the slots hold: those of a sleeper other than 0 that are not nominal.
pub fn read_defects(values: &Values) -> Result<Vec<SupportDefect>, String> {
    let mut defects = Vec::new();
    for slot in 1..=DEFECT_SLOTS {
        let mut defect =
            SupportDefect::nominal(i64::from(values.integer(&defect_name(slot, "sleeper"))?));
        defect.gap = values.real(&defect_name(slot, "gap"))?;
        defect.pad_stiffness_factor = values.real(&defect_name(slot, "padStiffnessFactor"))?;
        defect.pad_damping_factor = values.real(&defect_name(slot, "padDampingFactor"))?;
        defect.ballast_stiffness_factor =
            values.real(&defect_name(slot, "ballastStiffnessFactor"))?;
        defect.ballast_damping_factor = values.real(&defect_name(slot, "ballastDampingFactor"))?;
        if defect.sleeper != 0 && !defect.is_nominal() {
            defects.push(defect);
        }
    }
    Ok(defects)
}

fn polygon_name(wheel: usize, slot: usize, field: &str) -> String {
    format!("wheel[{wheel}].polygon[{slot}].{field}")
}

/// `wheel[j].polygon[m].{order,amplitude,phase}` for wheels 1..=`wheels` and m = 1..3
/// (amplitude 0 = unused); `which(j)` says which wheel j is in the descriptions.
pub fn polygon_variables(wheels: usize, which: impl Fn(usize) -> String) -> Vec<Variable> {
    let mut variables = Vec::new();
    for wheel in 1..=wheels {
        let which = which(wheel);
        for slot in 1..=MAX_POLYGONS_PER_WHEEL {
            variables.push(
                Variable::integer(
                    polygon_name(wheel, slot, "order"),
                    format!("Order n of polygon {slot} on the {which} wheel (>= 1)"),
                    Causality::Parameter,
                    Variability::Fixed,
                )
                .integer_bounds(
                    Some(1),
                    Some(i32::try_from(MAX_POLYGON_ORDER).unwrap_or(i32::MAX)),
                )
                .start_integer(1),
            );
            variables.push(
                Variable::real(
                    polygon_name(wheel, slot, "amplitude"),
                    format!(
                        "Amplitude a of polygon {slot} on the {which} wheel: r_j += a sin(n s_j \
                         / R + phase) (0 = unused)"
                    ),
                    Causality::Parameter,
                    Variability::Fixed,
                )
                .unit("m", Some("mm"))
                .start(0.0),
            );
            variables.push(
                Variable::real(
                    polygon_name(wheel, slot, "phase"),
                    format!("Phase of polygon {slot} on the {which} wheel"),
                    Causality::Parameter,
                    Variability::Fixed,
                )
                .unit("rad", None)
                .start(0.0),
            );
        }
    }
    variables
}

/// The polygons of wheels 1..=`wheels` (the slots of amplitude 0 left out).
pub fn read_polygons(values: &Values, wheels: usize) -> Result<Vec<Vec<Polygon>>, String> {
    (1..=wheels)
        .map(|wheel| {
            let mut polygons = Vec::new();
            for slot in 1..=MAX_POLYGONS_PER_WHEEL {
                let polygon = Polygon {
                    order: i64::from(values.integer(&polygon_name(wheel, slot, "order"))?),
                    amplitude: values.real(&polygon_name(wheel, slot, "amplitude"))?,
                    phase: values.real(&polygon_name(wheel, slot, "phase"))?,
                };
                if polygon.amplitude != 0.0 {
                    polygons.push(polygon);
                }
            }
            Ok(polygons)
        })
        .collect()
}

/// `wheel[j].railProfile` of a model holding the contact.
pub(super) const RAIL_PROFILE: Output<WheelOutputs> = Output {
    name: "railProfile",
    description: "Rail-top profile eta(x_j) at the contact point (positive down: a dip), \
                  {which} wheel",
    unit: "m",
    display_unit: Some("mm"),
    value: |w| w.rail_profile,
    rate: None,
    depends_on: &[],
};

/// `RAIL_PROFILE` as a block of per-wheel outputs.
pub(super) const RAIL_PROFILE_OUTPUTS: &[Output<WheelOutputs>] = &[RAIL_PROFILE];

/// `wheel[j].railProfile` of a track on its own: reacts at once to the wheel's position.
pub(super) const PORT_RAIL_PROFILE: Output<ContactOutputs> = Output {
    name: "railProfile",
    description: "Rail-top profile eta(x_j) at wheel {j}'s contact point (positive down: a dip)",
    unit: "m",
    display_unit: Some("mm"),
    value: |c| c.rail_profile,
    rate: None,
    depends_on: &["position"],
};
