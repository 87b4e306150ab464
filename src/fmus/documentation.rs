//! The prose of each FMU's `documentation/index.html`: conventions and equations (the variable
//! table itself is generated from the variables).

const CONVENTIONS: &str = r#"
<h2>Conventions</h2>
<ul>
<li><code>x</code> runs along the rail from its left support; the vehicle moves towards +x.
Sleeper <code>i</code> sits at <code>x = i l_s</code>, i = 1..N; the rail is <code>(N+1) l_s</code> long, simply supported at both ends.</li>
<li>Every vertical displacement is positive <b>downward</b>, absolute, measured from the unloaded, undeformed configuration. Gravity (9.81 m/s²) acts on the vehicle masses; the track's own weight is neglected.</li>
<li>Spring and damper forces are positive in <b>compression</b>. A contact force is never negative.</li>
<li>SI units for every value exchanged; display units (kN, mm, km/h) are declared for tools.</li>
<li>Wheel 1 is the front (leading) wheel, wheel 2 the rear one.</li>
</ul>
"#;

const EQUATIONS: &str = r#"
<h2>Equations</h2>
<p>The model of Uzzal, Ahmed &amp; Rakheja, "Dynamic analysis of railway vehicle–track
interactions due to wheel flat with a pitch-plane vehicle model"; equation numbers are the
paper's.</p>
<p>Vehicle (5 DOF):</p>
<pre>
F_2 = K_s2 (w_c − w_t) + C_s2 (ẇ_c − ẇ_t)
F_1 = K_s1 (w_t + l_f ψ − w_w1) + C_s1 (ẇ_t + l_f ψ̇ − ẇ_w1)     front bearing force
F_r = K_s1 (w_t − l_r ψ − w_w2) + C_s1 (ẇ_t − l_r ψ̇ − ẇ_w2)     rear bearing force
M_c ẅ_c = M_c g − F_2
M_t ẅ_t = M_t g + F_2 − F_1 − F_r
J_t ψ̈  = −l_f F_1 + l_r F_r
M_w ẅ_wj = M_w g + F_j − P_j
</pre>
<p>Track: rail in K sine modes over N pads, sleepers and ballast blocks with shear coupling:</p>
<pre>
w_r(x,t) = Σ_k sin(kπx/l) q_k(t)
q̈_k + (EI/m_r)(kπ/l)⁴ q_k = 2/(m_r l) [Σ_j P_j sin(kπx_j/l) − Σ_i F_p,i sin(kπx_i/l)]
F_p,i = K_p (w_r(x_i) − w_s,i) + C_p (ẇ_r(x_i) − ẇ_s,i)                 pad force (eq. 7)
F_b,i = K_b (w_s,i − w_b,i) + C_b (ẇ_s,i − ẇ_b,i)
S_i = K_w (2w_b,i − w_b,i−1 − w_b,i+1) + C_w (…),  w_b,0 = w_b,N+1 = 0
M_s ẅ_s,i = F_p,i − F_b,i
M_b ẅ_b,i = F_b,i − K_f w_b,i − C_f ẇ_b,i − S_i
ballast force F_sb,i = F_b,i + S_i                               (eq. 10)
</pre>
<p>Contact and flats:</p>
<pre>
P_j = C_H max(0, w_wj − w_r(x_j) − r_j(s))^1.5
u = (s − s_0) mod 2πR,  r = D/2 (1 − cos(2πu/L)) for 0 ≤ u &lt; L, else 0
x_1 = x_0 + ∫v dt,  x_2 = x_1 − (l_f + l_r),  s_j = ∫(v − slipVelocity_j) dt
J_t ψ̈ = −l_f F_1 + l_r F_r + M_a,  M_a = −a (M_c h_p + M_t h_t)
</pre>
<p>Initial state: static equilibrium at x_0 (exact), with the rates of the quasi-static moving start
ẏ(0) = v ∂y_static/∂x_0. Integration (<code>solver.method</code>): classical RK4 (<code>rk4</code>, the default) or a
fourth-order exponential Runge–Kutta scheme that propagates each linear track block exactly
(<code>exponential</code>, any <code>track.modeCount</code> at any step), with steps of at most
<code>solver.maxStep</code>, landing exactly on every communication point.</p>
"#;

const BRAKING: &str = r#"
<h2>Braking and traction</h2>
<ul>
<li><code>acceleration</code> (m/s², forward positive, default 0) drives the longitudinal load transfer,
the pitch moment M_a on the bogie with the heights <code>vehicle.pivotHeight</code> (h_p) and
<code>vehicle.bogieCentreHeight</code> (h_t) above the axles (default 0: no transfer). The load transfer
follows this input alone: a derivative of <code>speed</code> moves the wheels but never loads them. Its
value at the end of initialization is a constant acceleration the static equilibrium holds.</li>
<li><code>wheel[j].slipVelocity</code> (m/s, v − ω_j R, default 0 = rolling, = speed for a locked wheel)
turns the wheel's flat through its own rolled distance <code>wheel[j].rolledDistance</code>; a locked
wheel's flat stays at the contact.</li>
<li>Every input accepts first and second derivatives (fmi2SetRealInputDerivatives).</li>
</ul>
"#;

pub fn vehicle_track() -> String {
    format!(
        "<p>The whole coupled system in one FMU: the reference and the fast path. Drive it with \
         the <code>speed</code> input (m/s); read contact, bearing, pad and ballast forces.</p>\
         {BRAKING}{CONVENTIONS}{EQUATIONS}"
    )
}

const EXCHANGE: &str = r#"
<h2>Exchange between Vehicle.fmu and Track.fmu</h2>
<ul>
<li>Vehicle.fmu gives <code>wheel[j].treadDisplacement</code> (wheel centre minus defect depth at the
contact point, from its static equilibrium) and <code>wheel[j].position</code>; it takes
<code>wheel[j].contactForce</code> (total force, static part included) and <code>speed</code>.
None of its outputs reacts to an input in the same instant.</li>
<li>Track.fmu takes <code>wheel[j].treadDisplacement</code>, <code>wheel[j].position</code> and
<code>speed</code> and gives <code>wheel[j].contactForce</code>, which reacts to the tread and position
inputs at once. At the end of initialization it solves its static equilibrium under
<code>wheel[j].staticLoad</code> at the input positions and takes the tread inputs of that moment as
the equilibrium datum: a vehicle model with any constant datum couples without a start-up jump.</li>
<li>Recommended coupling (Gauss–Seidel): step the vehicle first with the contact force extrapolated by
the track's force rate (<code>fmi2GetRealOutputDerivatives</code>), then the track with the tread
displacement interpolated between the vehicle's old and new values
(<code>fmi2SetRealInputDerivatives</code>).</li>
</ul>
"#;

pub fn vehicle() -> String {
    format!(
        "<p>The vehicle on its own, to be coupled to Track.fmu or to another track model.</p>\
         {EXCHANGE}{BRAKING}{CONVENTIONS}{EQUATIONS}"
    )
}

pub fn track() -> String {
    format!(
        "<p>The track with the wheel-rail contact on its own, to be coupled to Vehicle.fmu or to \
         another vehicle model.</p>{EXCHANGE}{CONVENTIONS}{EQUATIONS}"
    )
}

/// Markers around the generated variable table of one FMU in README.md.
pub fn readme_markers(model_identifier: &str) -> (String, String) {
    (
        format!("<!-- variables:{model_identifier}:begin (generated by `fmu-build xml`) -->"),
        format!("<!-- variables:{model_identifier}:end -->"),
    )
}

/// The variable table of one FMU as Markdown, from the same table as its modelDescription.
pub fn markdown_variables(description: &crate::fmi::FmuDescription) -> String {
    let mut text = String::from(
        "| name | causality | variability | type | unit (display) | start | description |\n\
         |---|---|---|---|---|---|---|\n",
    );
    for v in &description.variables {
        let kind = v.kind.type_name();
        let (unit, start) = (v.unit_label(), v.start_text().unwrap_or_default());
        text.push_str(&format!(
            "| `{}` | {} | {} | {kind} | {unit} | {start} | {} |\n",
            v.name,
            v.causality.as_str(),
            v.variability.as_str(),
            v.description.replace('|', "\\|")
        ));
    }
    text
}

/// `readme` with the generated table of every FMU put between its markers; `Err` names a
/// missing marker.
pub fn update_readme(
    readme: &str,
    descriptions: &[&crate::fmi::FmuDescription],
) -> Result<String, String> {
    let mut text = readme.to_owned();
    for description in descriptions {
        let (begin, end) = readme_markers(description.model_identifier);
        let start = text
            .find(&begin)
            .ok_or(format!("README.md lacks the marker {begin}"))?
            + begin.len();
        let stop = text[start..]
            .find(&end)
            .ok_or(format!("README.md lacks the marker {end}"))?
            + start;
        text.replace_range(
            start..stop,
            &format!("\n{}", markdown_variables(description)),
        );
    }
    Ok(text)
}
