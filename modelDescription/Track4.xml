<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Track4" guid="{2c5fcb77-821f-9a87-b813-71794a8007ac}" description="Ballasted track (modal rail on pads, sleepers, ballast with shear coupling, subgrade) with Hertz contact for four wheels: takes tread displacements and wheel positions, gives contact forces (after Uzzal, Ahmed &amp; Rakheja, &quot;Dynamic analysis of railway vehicle-track interactions due to wheel flat with a pitch-plane vehicle model&quot;)" author="The railvti authors" version="0.1.0" copyright="Copyright (c) 2026 the railvti authors" license="MIT OR Apache-2.0" generationTool="railvti 0.1.0" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Track4" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="MN/m" factor="1e-6"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="kN.s/m" factor="0.001"/>
    </Unit>
    <Unit name="N/m1.5">
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="N.m2">
      <BaseUnit kg="1" m="3" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="SolverMethod" description="Integration scheme of the equations of motion">
      <Enumeration>
        <Item name="rk4" value="1" description="Classical fourth-order Runge-Kutta on the whole state (the paper&apos;s scheme); the stiffest rail mode bounds solver.maxStep"/>
        <Item name="exponential" value="2" description="Fourth-order exponential Runge-Kutta: each linear track block is propagated exactly, so any track.modeCount runs at any solver.maxStep"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ProfileSpectrum" description="Spectral density a rail-top profile is generated from (MODEL.md &quot;Real track&quot;)">
      <Enumeration>
        <Item name="none" value="0" description="No generated profile"/>
        <Item name="fra1" value="1" description="FRA track class 1 (Fryba), band 1.524-304.8 m"/>
        <Item name="fra2" value="2" description="FRA track class 2"/>
        <Item name="fra3" value="3" description="FRA track class 3"/>
        <Item name="fra4" value="4" description="FRA track class 4"/>
        <Item name="fra5" value="5" description="FRA track class 5"/>
        <Item name="fra6" value="6" description="FRA track class 6 (the best)"/>
        <Item name="germanLow" value="7" description="German high-speed spectrum, low disturbance, band 3-150 m"/>
        <Item name="germanHigh" value="8" description="German high-speed spectrum, high disturbance"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Instance lifecycle: instantiation, initialization, steps, reset"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning or fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error or fmi2Fatal (always logged)"/>
    <Category name="logAll" description="Switches every category on or off"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.25" stepSize="0.000078"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="track.railMassPerLength" valueReference="0" description="Rail mass per length m_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="60.64"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="track.railBendingStiffness" valueReference="1" description="Rail bending stiffness EI" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" start="6620000"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="track.sleeperMass" valueReference="2" description="Half sleeper mass M_s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="118.5"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="track.ballastMass" valueReference="3" description="Ballast block mass M_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="739"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="track.padStiffness" valueReference="4" description="Rail pad stiffness K_p" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="MN/m" start="120000000"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="track.padDamping" valueReference="5" description="Rail pad damping C_p" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="75000"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="track.ballastStiffness" valueReference="6" description="Ballast stiffness K_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="MN/m" start="182000000"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="track.ballastDamping" valueReference="7" description="Ballast damping C_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="58800"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="track.ballastShearStiffness" valueReference="8" description="Ballast shear stiffness K_w between neighbouring blocks" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="MN/m" start="147000000"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="track.ballastShearDamping" valueReference="9" description="Ballast shear damping C_w between neighbouring blocks" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="80000"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="track.subgradeStiffness" valueReference="10" description="Subgrade stiffness K_f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="MN/m" start="78400000"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="track.subgradeDamping" valueReference="11" description="Subgrade damping C_f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="31150"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="track.sleeperSpacing" valueReference="12" description="Sleeper spacing l_s (sleeper i at x = i l_s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="track.sleeperCount" valueReference="13" description="Number N of sleepers; the rail is (N + 1) l_s long, simply supported at both ends" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="150"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="track.modeCount" valueReference="14" description="Number K of rail sine modes" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="40000" start="150"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="track.travelling" valueReference="15" description="true: a window of N sleepers travels with the vehicle along an unbounded line (any distance, standstill, reversing); false: the fixed rail of N sleepers, the run ends where a wheel reaches a rail support" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="contact.hertzCoefficient" valueReference="16" description="Hertz contact coefficient C_H in P = C_H max(0, compression)^1.5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m1.5" start="87000000000"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="wheel[1].staticLoad" valueReference="17" description="Static load of wheel 1: the track starts in equilibrium under it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" start="102514.5"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="wheel[2].staticLoad" valueReference="18" description="Static load of wheel 2: the track starts in equilibrium under it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" start="102514.5"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="wheel[3].staticLoad" valueReference="19" description="Static load of wheel 3: the track starts in equilibrium under it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" start="102514.5"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="wheel[4].staticLoad" valueReference="20" description="Static load of wheel 4: the track starts in equilibrium under it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" start="102514.5"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="monitor.sleeper" valueReference="21" description="Sleeper i of the line (at x = i l_s, any integer) reported by the monitor.* outputs; they are 0 while the travelling window does not hold it (on a fixed rail: 1..N)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="22"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="solver.maxStep" valueReference="22" description="Largest integration step inside a communication step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.000078"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="solver.method" valueReference="23" description="Integration scheme: rk4 (1) classical Runge-Kutta, its step bounded by the stiffest rail mode; exponential (2) exact propagation of the linear track, any mode count at any step" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SolverMethod" start="1"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="wheel[1].treadDisplacement" valueReference="24" description="Tread displacement of wheel 1 (wheel centre minus defect depth, downward); its value at initialization is the equilibrium datum" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="wheel[1].position" valueReference="25" description="Position of wheel 1 along the rail" causality="input" variability="continuous">
      <Real unit="m" start="30"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="wheel[2].treadDisplacement" valueReference="26" description="Tread displacement of wheel 2 (wheel centre minus defect depth, downward); its value at initialization is the equilibrium datum" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="wheel[2].position" valueReference="27" description="Position of wheel 2 along the rail" causality="input" variability="continuous">
      <Real unit="m" start="28.75"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="wheel[3].treadDisplacement" valueReference="28" description="Tread displacement of wheel 3 (wheel centre minus defect depth, downward); its value at initialization is the equilibrium datum" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="wheel[3].position" valueReference="29" description="Position of wheel 3 along the rail" causality="input" variability="continuous">
      <Real unit="m" start="17.8"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="wheel[4].treadDisplacement" valueReference="30" description="Tread displacement of wheel 4 (wheel centre minus defect depth, downward); its value at initialization is the equilibrium datum" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="wheel[4].position" valueReference="31" description="Position of wheel 4 along the rail" causality="input" variability="continuous">
      <Real unit="m" start="16.55"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="speed" valueReference="32" description="Vehicle speed along the rail (pure rolling); 0 = standstill, negative = running backwards" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="7.5"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="wheel[1].contactForce" valueReference="33" description="Wheel-rail contact force on wheel 1 (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="wheel[1].railDisplacement" valueReference="34" description="Rail displacement under wheel 1 (downward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="wheel[2].contactForce" valueReference="35" description="Wheel-rail contact force on wheel 2 (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="wheel[2].railDisplacement" valueReference="36" description="Rail displacement under wheel 2 (downward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="wheel[3].contactForce" valueReference="37" description="Wheel-rail contact force on wheel 3 (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="wheel[3].railDisplacement" valueReference="38" description="Rail displacement under wheel 3 (downward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="wheel[4].contactForce" valueReference="39" description="Wheel-rail contact force on wheel 4 (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="wheel[4].railDisplacement" valueReference="40" description="Rail displacement under wheel 4 (downward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="monitor.padForce" valueReference="41" description="Rail pad force F_p,i at the monitored sleeper (eq. 7 of the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="monitor.ballastForce" valueReference="42" description="Ballast force F_b + S at the monitored sleeper (eq. 10 of the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="monitor.railDisplacement" valueReference="43" description="Rail displacement above the monitored sleeper" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="monitor.sleeperDisplacement" valueReference="44" description="Displacement of the monitored sleeper" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="monitor.ballastDisplacement" valueReference="45" description="Displacement of the ballast block under the monitored sleeper" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="track.profile.spectrum" valueReference="46" description="Spectrum the rail-top profile eta(x) is generated from, by seed, for any distance (none = 0, fra1..fra6 = 1..6, germanLow = 7, germanHigh = 8)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ProfileSpectrum" start="0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="track.profile.seed" valueReference="47" description="Seed of the generated rail-top profile: eta depends on x and the seed alone" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="track.profile.minWavelength" valueReference="48" description="Shortest wavelength of the generated profile (0 = the spectrum&apos;s band)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="track.profile.maxWavelength" valueReference="49" description="Longest wavelength of the generated profile (0 = the spectrum&apos;s band)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="track.profile.scale" valueReference="50" description="Factor on the rail-top profile eta (measured and generated alike; 0 = a perfect rail)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="track.defect[1].sleeper" valueReference="51" description="Sleeper i of the line (at x = i l_s) with support defect 1; 0 = unused, and a slot with nominal values has no effect" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="track.defect[1].gap" valueReference="52" description="Gap under the sleeper of defect 1 (&gt;= 0; a hanging sleeper: its ballast acts only once the gap is closed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="track.defect[1].padStiffnessFactor" valueReference="53" description="Factor on the rail pad stiffness K_p of defect 1 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="track.defect[1].padDampingFactor" valueReference="54" description="Factor on the rail pad damping C_p of defect 1 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="track.defect[1].ballastStiffnessFactor" valueReference="55" description="Factor on the ballast stiffness K_b of defect 1 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="track.defect[1].ballastDampingFactor" valueReference="56" description="Factor on the ballast damping C_b of defect 1 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="track.defect[2].sleeper" valueReference="57" description="Sleeper i of the line (at x = i l_s) with support defect 2; 0 = unused, and a slot with nominal values has no effect" causality="parameter" variability="fixed" initial="exact">
      <Integer start="-1"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="track.defect[2].gap" valueReference="58" description="Gap under the sleeper of defect 2 (&gt;= 0; a hanging sleeper: its ballast acts only once the gap is closed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="track.defect[2].padStiffnessFactor" valueReference="59" description="Factor on the rail pad stiffness K_p of defect 2 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="track.defect[2].padDampingFactor" valueReference="60" description="Factor on the rail pad damping C_p of defect 2 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="track.defect[2].ballastStiffnessFactor" valueReference="61" description="Factor on the ballast stiffness K_b of defect 2 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="track.defect[2].ballastDampingFactor" valueReference="62" description="Factor on the ballast damping C_b of defect 2 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="track.defect[3].sleeper" valueReference="63" description="Sleeper i of the line (at x = i l_s) with support defect 3; 0 = unused, and a slot with nominal values has no effect" causality="parameter" variability="fixed" initial="exact">
      <Integer start="-2"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="track.defect[3].gap" valueReference="64" description="Gap under the sleeper of defect 3 (&gt;= 0; a hanging sleeper: its ballast acts only once the gap is closed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="track.defect[3].padStiffnessFactor" valueReference="65" description="Factor on the rail pad stiffness K_p of defect 3 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="track.defect[3].padDampingFactor" valueReference="66" description="Factor on the rail pad damping C_p of defect 3 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="track.defect[3].ballastStiffnessFactor" valueReference="67" description="Factor on the ballast stiffness K_b of defect 3 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="track.defect[3].ballastDampingFactor" valueReference="68" description="Factor on the ballast damping C_b of defect 3 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="track.defect[4].sleeper" valueReference="69" description="Sleeper i of the line (at x = i l_s) with support defect 4; 0 = unused, and a slot with nominal values has no effect" causality="parameter" variability="fixed" initial="exact">
      <Integer start="-3"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="track.defect[4].gap" valueReference="70" description="Gap under the sleeper of defect 4 (&gt;= 0; a hanging sleeper: its ballast acts only once the gap is closed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="track.defect[4].padStiffnessFactor" valueReference="71" description="Factor on the rail pad stiffness K_p of defect 4 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="track.defect[4].padDampingFactor" valueReference="72" description="Factor on the rail pad damping C_p of defect 4 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="track.defect[4].ballastStiffnessFactor" valueReference="73" description="Factor on the ballast stiffness K_b of defect 4 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="track.defect[4].ballastDampingFactor" valueReference="74" description="Factor on the ballast damping C_b of defect 4 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="wheel[1].railProfile" valueReference="75" description="Rail-top profile eta(x_j) at wheel 1&apos;s contact point (positive down: a dip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="wheel[2].railProfile" valueReference="76" description="Rail-top profile eta(x_j) at wheel 2&apos;s contact point (positive down: a dip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="wheel[3].railProfile" valueReference="77" description="Rail-top profile eta(x_j) at wheel 3&apos;s contact point (positive down: a dip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="wheel[4].railProfile" valueReference="78" description="Rail-top profile eta(x_j) at wheel 4&apos;s contact point (positive down: a dip)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="detector.position" valueReference="79" description="Where the detector&apos;s first crib starts on the line: at the sleeper nearest this position (i = round(x / l_s)); crib c spans the bay from sleeper i + c - 1 to i + c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="12"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="detector.cribCount" valueReference="80" description="Number of consecutive cribs (bays between two sleepers) of the wheel impact load detector; 0 = no detector (all detector[c].load read 0 and nothing is computed)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="16" start="0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="detector.gaugeOffset" valueReference="81" description="Distance of each of a crib&apos;s two shear gauges from its sleeper, as a fraction of the sleeper spacing (strictly between 0 and 0.5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0.25"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="detector[1].load" valueReference="82" description="What crib 1&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="detector[2].load" valueReference="83" description="What crib 2&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="detector[3].load" valueReference="84" description="What crib 3&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="detector[4].load" valueReference="85" description="What crib 4&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="detector[5].load" valueReference="86" description="What crib 5&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="detector[6].load" valueReference="87" description="What crib 6&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="detector[7].load" valueReference="88" description="What crib 7&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="detector[8].load" valueReference="89" description="What crib 8&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="detector[9].load" valueReference="90" description="What crib 9&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="detector[10].load" valueReference="91" description="What crib 10&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="detector[11].load" valueReference="92" description="What crib 11&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 11" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="detector[12].load" valueReference="93" description="What crib 12&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 12" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="detector[13].load" valueReference="94" description="What crib 13&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 13" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="detector[14].load" valueReference="95" description="What crib 14&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 14" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="detector[15].load" valueReference="96" description="What crib 15&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 15" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="detector[16].load" valueReference="97" description="What crib 16&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 16" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="34" dependencies="25 26"/>
      <Unknown index="35" dependencies="26"/>
      <Unknown index="36" dependencies="27 28"/>
      <Unknown index="37" dependencies="28"/>
      <Unknown index="38" dependencies="29 30"/>
      <Unknown index="39" dependencies="30"/>
      <Unknown index="40" dependencies="31 32"/>
      <Unknown index="41" dependencies="32"/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="76" dependencies="26"/>
      <Unknown index="77" dependencies="28"/>
      <Unknown index="78" dependencies="30"/>
      <Unknown index="79" dependencies="32"/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="34" dependencies="25 26"/>
      <Unknown index="35" dependencies="26"/>
      <Unknown index="36" dependencies="27 28"/>
      <Unknown index="37" dependencies="28"/>
      <Unknown index="38" dependencies="29 30"/>
      <Unknown index="39" dependencies="30"/>
      <Unknown index="40" dependencies="31 32"/>
      <Unknown index="41" dependencies="32"/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="76" dependencies="26"/>
      <Unknown index="77" dependencies="28"/>
      <Unknown index="78" dependencies="30"/>
      <Unknown index="79" dependencies="32"/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
