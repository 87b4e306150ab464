//! The main job's figure: both contact forces against time, as SVG (plotters' SVG backend).

use std::path::Path;

use plotters::prelude::*;

use crate::simulate::Recording;

/// The two series of the figure: (output, legend label, colour).
const CONTACT_FORCES: [(&str, &str, RGBColor); 2] = [
    (
        "wheel[1].contactForce",
        "front wheel, wheel[1].contactForce",
        RGBColor(31, 119, 180),
    ),
    (
        "wheel[2].contactForce",
        "rear wheel, wheel[2].contactForce",
        RGBColor(214, 39, 40),
    ),
];

/// Writes `path`: the front and rear contact forces of `recording` in kN against time in s.
pub fn contact_forces_svg(recording: &Recording, title: &str, path: &Path) -> Result<(), String> {
    let mut series = Vec::new();
    for (name, label, colour) in CONTACT_FORCES {
        let column = recording
            .column(name)
            .ok_or(format!("the recording has no output {name}"))?;
        let points: Vec<(f64, f64)> = recording
            .times
            .iter()
            .zip(&column)
            .map(|(&t, &force)| (t, force * 1e-3))
            .collect();
        series.push((points, label, colour));
    }
    let t_end = recording.times.last().copied().unwrap_or(0.0).max(1e-6);
    let f_max = series
        .iter()
        .flat_map(|(points, _, _)| points.iter().map(|p| p.1))
        .fold(0.0_f64, f64::max);
    let error = |e: DrawingAreaErrorKind<_>| format!("{}: {e}", path.display());

    let root = SVGBackend::new(path, (960, 540)).into_drawing_area();
    root.fill(&WHITE).map_err(error)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(0.0..t_end, 0.0..(f_max * 1.1).max(1.0))
        .map_err(error)?;
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc("contact force (kN)")
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(error)?;
    for (points, label, colour) in series {
        chart
            .draw_series(LineSeries::new(points, colour.stroke_width(1)))
            .map_err(error)?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()
        .map_err(error)?;
    root.present().map_err(error)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn recording(samples: usize) -> Recording {
        let times: Vec<f64> = (0..samples).map(|i| i as f64 * 1e-3).collect();
        let rows = times
            .iter()
            .map(|t| vec![100e3 + 50e3 * (t * 40.0).sin(), 100e3, 0.0])
            .collect();
        Recording {
            names: vec![
                "wheel[1].contactForce".into(),
                "wheel[2].contactForce".into(),
                "monitor.padForce".into(),
            ],
            times,
            rows,
        }
    }

    #[test]
    fn the_svg_has_both_forces_with_every_sample_and_labelled_axes() {
        let path = std::env::temp_dir().join(format!("railvti-plot-{}.svg", std::process::id()));
        contact_forces_svg(&recording(250), "S1: contact forces", &path).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        std::fs::remove_file(&path).unwrap();
        let polylines: Vec<&str> = svg
            .split("<polyline")
            .skip(1)
            .filter_map(|rest| rest.split("points=\"").nth(1)?.split('"').next())
            .filter(|points| points.split_whitespace().count() > 2)
            .collect();
        assert_eq!(polylines.len(), 2, "{svg}");
        for points in &polylines {
            assert_eq!(points.split_whitespace().count(), 250);
        }
        // The constant rear force is a horizontal line; the front one is not.
        let ys = |points: &str| -> Vec<String> {
            points
                .split_whitespace()
                .map(|p| p.split(',').nth(1).unwrap_or("").to_owned())
                .collect()
        };
        assert!(ys(polylines[1]).windows(2).all(|w| w[0] == w[1]));
        assert!(ys(polylines[0]).windows(2).any(|w| w[0] != w[1]));
        for text in [
            "time (s)",
            "contact force (kN)",
            "front wheel, wheel[1].contactForce",
            "rear wheel, wheel[2].contactForce",
            "S1: contact forces",
        ] {
            assert!(svg.contains(text), "{text} missing");
        }
    }

    #[test]
    fn a_recording_without_contact_forces_is_an_error() {
        let mut rec = recording(3);
        rec.names[1] = "other".into();
        let path = std::env::temp_dir().join("railvti-plot-missing.svg");
        let error = contact_forces_svg(&rec, "x", &path).unwrap_err();
        assert!(error.contains("wheel[2].contactForce"), "{error}");
    }
}
