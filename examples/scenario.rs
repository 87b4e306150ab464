//! Runs a MODEL.md scenario with the monolithic model and prints its peaks.
//! `cargo run --release --example scenario -- S4`
use railvti::model::{InputSignal, Monolithic, Scenario};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let name = std::env::args().nth(1).unwrap_or_else(|| "S4".into());
    let scenario = Scenario::from_name(&name).ok_or("unknown scenario")?;
    let params = scenario.parameters();
    let mut model = Monolithic::new(&params)?;
    let o = model.outputs();
    println!("static: P = {:?}", o.wheels.map(|w| w.contact_force));
    let probe = model.sleeper_probe(22)?;
    let dt = params.solver.max_step;
    let steps = (scenario.duration() / dt).ceil() as usize;
    let (mut peak, mut min, mut peak2, mut bear, mut wd) =
        (0.0f64, f64::MAX, 0.0f64, 0.0f64, 0.0f64);
    let mut t_peak = 0.0;
    let start = std::time::Instant::now();
    for i in 1..=steps {
        let end = (i as f64 * dt).min(scenario.duration());
        model.advance(end, InputSignal::held(params.speed))?;
        let o = model.outputs();
        if o.wheels[0].contact_force > peak {
            peak = o.wheels[0].contact_force;
            t_peak = end;
        }
        min = min.min(o.wheels[0].contact_force);
        peak2 = peak2.max(o.wheels[1].contact_force);
        bear = bear.max(o.wheels[0].bearing_force);
        wd = wd.max(o.wheels[0].displacement);
        let _ = model.sleeper_response(&probe);
    }
    println!("wall {:?}", start.elapsed());
    println!("front contact force: peak {peak:.1} N at {t_peak:.4} s, min {min:.1} N; rear contact force: peak {peak2:.1} N; front bearing force: peak {bear:.1} N; front wheel displacement: peak {:.4} mm", wd*1e3);
    Ok(())
}
