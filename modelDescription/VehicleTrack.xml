<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="VehicleTrack" guid="{33af3b13-9f12-2bb6-e7ea-33a1a1633d07}" description="Freight car (5-DOF pitch-plane quarter car) on a ballasted track with wheel flats: vehicle, track and Hertz contact in one FMU (after Uzzal, Ahmed &amp; Rakheja, &quot;Dynamic analysis of railway vehicle-track interactions due to wheel flat with a pitch-plane vehicle model&quot;)" author="The railvti authors" version="0.1.0" copyright="Copyright (c) 2026 the railvti authors" license="MIT OR Apache-2.0" generationTool="railvti 0.1.0" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="VehicleTrack" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"/>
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
  <DefaultExperiment startTime="0" stopTime="0.30599999999999994" stepSize="0.000078"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="vehicle.carBodyMass" valueReference="0" description="Car body mass of the quarter car M_c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="19400"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="vehicle.bogieMass" valueReference="1" description="Bogie (side frame) mass M_t" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="500"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="vehicle.wheelMass" valueReference="2" description="Wheel mass M_w" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="500"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="vehicle.bogiePitchInertia" valueReference="3" description="Bogie pitch inertia J_t" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="176"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="vehicle.primaryStiffness" valueReference="4" description="Primary suspension stiffness K_s1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="MN/m" start="788000000"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="vehicle.primaryDamping" valueReference="5" description="Primary suspension damping C_s1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="3500"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="vehicle.secondaryStiffness" valueReference="6" description="Secondary suspension stiffness K_s2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="MN/m" start="6110000"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="vehicle.secondaryDamping" valueReference="7" description="Secondary suspension damping C_s2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="158000"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="vehicle.frontWheelDistance" valueReference="8" description="Distance l_f of the front wheel ahead of the bogie centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.625"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="vehicle.rearWheelDistance" valueReference="9" description="Distance l_r of the rear wheel behind the bogie centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.625"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="vehicle.wheelRadius" valueReference="10" description="Wheel radius R" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.42"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="vehicle.initialPosition" valueReference="11" description="Position x_0 of the front wheel along the rail at t = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="10"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="vehicle.pivotHeight" valueReference="12" description="Height h_p of the car body&apos;s pivot on the bogie above the axles (longitudinal load transfer; 0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="vehicle.bogieCentreHeight" valueReference="13" description="Height h_t of the bogie&apos;s centre of mass above the axles (longitudinal load transfer)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="contact.hertzCoefficient" valueReference="14" description="Hertz contact coefficient C_H in P = C_H max(0, compression)^1.5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m1.5" start="87000000000"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="track.railMassPerLength" valueReference="15" description="Rail mass per length m_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="60.64"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="track.railBendingStiffness" valueReference="16" description="Rail bending stiffness EI" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" start="6620000"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="track.sleeperMass" valueReference="17" description="Half sleeper mass M_s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="118.5"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="track.ballastMass" valueReference="18" description="Ballast block mass M_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="739"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="track.padStiffness" valueReference="19" description="Rail pad stiffness K_p" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="MN/m" start="120000000"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="track.padDamping" valueReference="20" description="Rail pad damping C_p" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="75000"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="track.ballastStiffness" valueReference="21" description="Ballast stiffness K_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="MN/m" start="182000000"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="track.ballastDamping" valueReference="22" description="Ballast damping C_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="58800"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="track.ballastShearStiffness" valueReference="23" description="Ballast shear stiffness K_w between neighbouring blocks" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="MN/m" start="147000000"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="track.ballastShearDamping" valueReference="24" description="Ballast shear damping C_w between neighbouring blocks" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="80000"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="track.subgradeStiffness" valueReference="25" description="Subgrade stiffness K_f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="MN/m" start="78400000"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="track.subgradeDamping" valueReference="26" description="Subgrade damping C_f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="31150"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="track.sleeperSpacing" valueReference="27" description="Sleeper spacing l_s (sleeper i at x = i l_s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="track.sleeperCount" valueReference="28" description="Number N of sleepers; the rail is (N + 1) l_s long, simply supported at both ends" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="100"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="track.modeCount" valueReference="29" description="Number K of rail sine modes" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="40000" start="100"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="track.travelling" valueReference="30" description="true: a window of N sleepers travels with the vehicle along an unbounded line (any distance, standstill, reversing); false: the fixed rail of N sleepers, the run ends where a wheel reaches a rail support" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="wheel[1].flat[1].depth" valueReference="31" description="Depth D of flat 1 on the front wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="wheel[1].flat[1].length" valueReference="32" description="Length L of flat 1 on the front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="wheel[1].flat[1].position" valueReference="33" description="Rolled distance s_0 at which the leading edge of flat 1 on the front wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="wheel[1].flat[2].depth" valueReference="34" description="Depth D of flat 2 on the front wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="wheel[1].flat[2].length" valueReference="35" description="Length L of flat 2 on the front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="wheel[1].flat[2].position" valueReference="36" description="Rolled distance s_0 at which the leading edge of flat 2 on the front wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="wheel[1].flat[3].depth" valueReference="37" description="Depth D of flat 3 on the front wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="wheel[1].flat[3].length" valueReference="38" description="Length L of flat 3 on the front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="wheel[1].flat[3].position" valueReference="39" description="Rolled distance s_0 at which the leading edge of flat 3 on the front wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="wheel[2].flat[1].depth" valueReference="40" description="Depth D of flat 1 on the rear wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0004"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="wheel[2].flat[1].length" valueReference="41" description="Length L of flat 1 on the rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.052"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="wheel[2].flat[1].position" valueReference="42" description="Rolled distance s_0 at which the leading edge of flat 1 on the rear wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.7850621709845735"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="wheel[2].flat[2].depth" valueReference="43" description="Depth D of flat 2 on the rear wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="wheel[2].flat[2].length" valueReference="44" description="Length L of flat 2 on the rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="wheel[2].flat[2].position" valueReference="45" description="Rolled distance s_0 at which the leading edge of flat 2 on the rear wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="wheel[2].flat[3].depth" valueReference="46" description="Depth D of flat 3 on the rear wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="wheel[2].flat[3].length" valueReference="47" description="Length L of flat 3 on the rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="wheel[2].flat[3].position" valueReference="48" description="Rolled distance s_0 at which the leading edge of flat 3 on the rear wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="monitor.sleeper" valueReference="49" description="Sleeper i of the line (at x = i l_s, any integer) reported by the monitor.* outputs; they are 0 while the travelling window does not hold it (on a fixed rail: 1..N)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="22"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="solver.maxStep" valueReference="50" description="Largest integration step inside a communication step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.000078"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="wheel[1].staticLoad" valueReference="51" description="Static wheel load of wheel 1 (M_w g + its bearing force at rest); set a load W through vehicle.carBodyMass = 2 (W/g - M_w) - M_t" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="wheel[2].staticLoad" valueReference="52" description="Static wheel load of wheel 2 (M_w g + its bearing force at rest); set a load W through vehicle.carBodyMass = 2 (W/g - M_w) - M_t" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="speed" valueReference="53" description="Vehicle speed along the rail (pure rolling); 0 = standstill, negative = running backwards" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="19.444444444444446"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="acceleration" valueReference="54" description="Forward acceleration of the vehicle (negative when braking) for the longitudinal load transfer, pitch moment M_a = -a (M_c h_p + M_t h_t) on the bogie; a derivative of speed is never used in its place" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="wheel[1].slipVelocity" valueReference="55" description="Slip velocity v - omega_j R of wheel 1 (0 rolling, = speed locked): its flat turns through the rolled distance s_j, the integral of speed - slipVelocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="wheel[2].slipVelocity" valueReference="56" description="Slip velocity v - omega_j R of wheel 2 (0 rolling, = speed locked): its flat turns through the rolled distance s_j, the integral of speed - slipVelocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="wheel[1].contactForce" valueReference="57" description="Wheel-rail contact force P_j (&gt;= 0), front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="wheel[1].bearingForce" valueReference="58" description="Primary suspension (bearing) force, compression positive, front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="wheel[1].displacement" valueReference="59" description="Wheel centre displacement w_wj (downward), front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="wheel[1].railDisplacement" valueReference="60" description="Rail displacement under the wheel w_r(x_j) (downward), front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="wheel[1].flatDepth" valueReference="61" description="Defect depth at the contact point r_j(s), front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="wheel[1].position" valueReference="62" description="Position of the wheel along the rail x_j, front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="wheel[1].rolledDistance" valueReference="63" description="Rolled distance s_j of the wheel (the integral of speed - slipVelocity), front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="wheel[2].contactForce" valueReference="64" description="Wheel-rail contact force P_j (&gt;= 0), rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="wheel[2].bearingForce" valueReference="65" description="Primary suspension (bearing) force, compression positive, rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="wheel[2].displacement" valueReference="66" description="Wheel centre displacement w_wj (downward), rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="wheel[2].railDisplacement" valueReference="67" description="Rail displacement under the wheel w_r(x_j) (downward), rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="wheel[2].flatDepth" valueReference="68" description="Defect depth at the contact point r_j(s), rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="wheel[2].position" valueReference="69" description="Position of the wheel along the rail x_j, rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="wheel[2].rolledDistance" valueReference="70" description="Rolled distance s_j of the wheel (the integral of speed - slipVelocity), rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="carBody.displacement" valueReference="71" description="Car body displacement w_c (downward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="bogie.displacement" valueReference="72" description="Bogie displacement w_t (downward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="bogie.pitch" valueReference="73" description="Bogie pitch angle psi (positive lowers the front)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="monitor.padForce" valueReference="74" description="Rail pad force F_p,i at the monitored sleeper (eq. 7 of the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="monitor.ballastForce" valueReference="75" description="Ballast force F_b + S at the monitored sleeper (eq. 10 of the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="monitor.railDisplacement" valueReference="76" description="Rail displacement above the monitored sleeper" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="monitor.sleeperDisplacement" valueReference="77" description="Displacement of the monitored sleeper" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="monitor.ballastDisplacement" valueReference="78" description="Displacement of the ballast block under the monitored sleeper" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="solver.method" valueReference="79" description="Integration scheme: rk4 (1) classical Runge-Kutta, its step bounded by the stiffest rail mode; exponential (2) exact propagation of the linear track, any mode count at any step" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SolverMethod" start="1"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="track.profile.spectrum" valueReference="80" description="Spectrum the rail-top profile eta(x) is generated from, by seed, for any distance (none = 0, fra1..fra6 = 1..6, germanLow = 7, germanHigh = 8)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ProfileSpectrum" start="0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="track.profile.seed" valueReference="81" description="Seed of the generated rail-top profile: eta depends on x and the seed alone" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="track.profile.minWavelength" valueReference="82" description="Shortest wavelength of the generated profile (0 = the spectrum&apos;s band)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="track.profile.maxWavelength" valueReference="83" description="Longest wavelength of the generated profile (0 = the spectrum&apos;s band)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="track.profile.scale" valueReference="84" description="Factor on the rail-top profile eta (measured and generated alike; 0 = a perfect rail)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="track.defect[1].sleeper" valueReference="85" description="Sleeper i of the line (at x = i l_s) with support defect 1; 0 = unused, and a slot with nominal values has no effect" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="track.defect[1].gap" valueReference="86" description="Gap under the sleeper of defect 1 (&gt;= 0; a hanging sleeper: its ballast acts only once the gap is closed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="track.defect[1].padStiffnessFactor" valueReference="87" description="Factor on the rail pad stiffness K_p of defect 1 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="track.defect[1].padDampingFactor" valueReference="88" description="Factor on the rail pad damping C_p of defect 1 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="track.defect[1].ballastStiffnessFactor" valueReference="89" description="Factor on the ballast stiffness K_b of defect 1 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="track.defect[1].ballastDampingFactor" valueReference="90" description="Factor on the ballast damping C_b of defect 1 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="track.defect[2].sleeper" valueReference="91" description="Sleeper i of the line (at x = i l_s) with support defect 2; 0 = unused, and a slot with nominal values has no effect" causality="parameter" variability="fixed" initial="exact">
      <Integer start="-1"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="track.defect[2].gap" valueReference="92" description="Gap under the sleeper of defect 2 (&gt;= 0; a hanging sleeper: its ballast acts only once the gap is closed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="track.defect[2].padStiffnessFactor" valueReference="93" description="Factor on the rail pad stiffness K_p of defect 2 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="track.defect[2].padDampingFactor" valueReference="94" description="Factor on the rail pad damping C_p of defect 2 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="track.defect[2].ballastStiffnessFactor" valueReference="95" description="Factor on the ballast stiffness K_b of defect 2 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="track.defect[2].ballastDampingFactor" valueReference="96" description="Factor on the ballast damping C_b of defect 2 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="track.defect[3].sleeper" valueReference="97" description="Sleeper i of the line (at x = i l_s) with support defect 3; 0 = unused, and a slot with nominal values has no effect" causality="parameter" variability="fixed" initial="exact">
      <Integer start="-2"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="track.defect[3].gap" valueReference="98" description="Gap under the sleeper of defect 3 (&gt;= 0; a hanging sleeper: its ballast acts only once the gap is closed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="track.defect[3].padStiffnessFactor" valueReference="99" description="Factor on the rail pad stiffness K_p of defect 3 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="track.defect[3].padDampingFactor" valueReference="100" description="Factor on the rail pad damping C_p of defect 3 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="track.defect[3].ballastStiffnessFactor" valueReference="101" description="Factor on the ballast stiffness K_b of defect 3 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="track.defect[3].ballastDampingFactor" valueReference="102" description="Factor on the ballast damping C_b of defect 3 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="track.defect[4].sleeper" valueReference="103" description="Sleeper i of the line (at x = i l_s) with support defect 4; 0 = unused, and a slot with nominal values has no effect" causality="parameter" variability="fixed" initial="exact">
      <Integer start="-3"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="track.defect[4].gap" valueReference="104" description="Gap under the sleeper of defect 4 (&gt;= 0; a hanging sleeper: its ballast acts only once the gap is closed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="track.defect[4].padStiffnessFactor" valueReference="105" description="Factor on the rail pad stiffness K_p of defect 4 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="track.defect[4].padDampingFactor" valueReference="106" description="Factor on the rail pad damping C_p of defect 4 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="track.defect[4].ballastStiffnessFactor" valueReference="107" description="Factor on the ballast stiffness K_b of defect 4 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="track.defect[4].ballastDampingFactor" valueReference="108" description="Factor on the ballast damping C_b of defect 4 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="wheel[1].polygon[1].order" valueReference="109" description="Order n of polygon 1 on the front wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="wheel[1].polygon[1].amplitude" valueReference="110" description="Amplitude a of polygon 1 on the front wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="wheel[1].polygon[1].phase" valueReference="111" description="Phase of polygon 1 on the front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="wheel[1].polygon[2].order" valueReference="112" description="Order n of polygon 2 on the front wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="wheel[1].polygon[2].amplitude" valueReference="113" description="Amplitude a of polygon 2 on the front wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="wheel[1].polygon[2].phase" valueReference="114" description="Phase of polygon 2 on the front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="wheel[1].polygon[3].order" valueReference="115" description="Order n of polygon 3 on the front wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="wheel[1].polygon[3].amplitude" valueReference="116" description="Amplitude a of polygon 3 on the front wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="wheel[1].polygon[3].phase" valueReference="117" description="Phase of polygon 3 on the front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="wheel[2].polygon[1].order" valueReference="118" description="Order n of polygon 1 on the rear wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="wheel[2].polygon[1].amplitude" valueReference="119" description="Amplitude a of polygon 1 on the rear wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="wheel[2].polygon[1].phase" valueReference="120" description="Phase of polygon 1 on the rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="wheel[2].polygon[2].order" valueReference="121" description="Order n of polygon 2 on the rear wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="wheel[2].polygon[2].amplitude" valueReference="122" description="Amplitude a of polygon 2 on the rear wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="wheel[2].polygon[2].phase" valueReference="123" description="Phase of polygon 2 on the rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="wheel[2].polygon[3].order" valueReference="124" description="Order n of polygon 3 on the rear wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="wheel[2].polygon[3].amplitude" valueReference="125" description="Amplitude a of polygon 3 on the rear wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="wheel[2].polygon[3].phase" valueReference="126" description="Phase of polygon 3 on the rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="wheel[1].railProfile" valueReference="127" description="Rail-top profile eta(x_j) at the contact point (positive down: a dip), front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="wheel[2].railProfile" valueReference="128" description="Rail-top profile eta(x_j) at the contact point (positive down: a dip), rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="detector.position" valueReference="129" description="Where the detector&apos;s first crib starts on the line: at the sleeper nearest this position (i = round(x / l_s)); crib c spans the bay from sleeper i + c - 1 to i + c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="12"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="detector.cribCount" valueReference="130" description="Number of consecutive cribs (bays between two sleepers) of the wheel impact load detector; 0 = no detector (all detector[c].load read 0 and nothing is computed)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="16" start="0"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="detector.gaugeOffset" valueReference="131" description="Distance of each of a crib&apos;s two shear gauges from its sleeper, as a fraction of the sleeper spacing (strictly between 0 and 0.5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0.25"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="detector[1].load" valueReference="132" description="What crib 1&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="detector[2].load" valueReference="133" description="What crib 2&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="detector[3].load" valueReference="134" description="What crib 3&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="detector[4].load" valueReference="135" description="What crib 4&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="detector[5].load" valueReference="136" description="What crib 5&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="detector[6].load" valueReference="137" description="What crib 6&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="detector[7].load" valueReference="138" description="What crib 7&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="detector[8].load" valueReference="139" description="What crib 8&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="detector[9].load" valueReference="140" description="What crib 9&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="detector[10].load" valueReference="141" description="What crib 10&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="detector[11].load" valueReference="142" description="What crib 11&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 11" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="detector[12].load" valueReference="143" description="What crib 12&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 12" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="detector[13].load" valueReference="144" description="What crib 13&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 13" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="detector[14].load" valueReference="145" description="What crib 14&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 14" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="detector[15].load" valueReference="146" description="What crib 15&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 15" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="detector[16].load" valueReference="147" description="What crib 16&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 16" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
