<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="WagonTrack" guid="{9bfd8950-359a-5d34-14b1-c16994c138dd}" description="Freight wagon (10-DOF pitch-plane car body on two bogies, four wheels) on a ballasted track with wheel flats: vehicle, track and Hertz contact in one FMU (after Uzzal, Ahmed &amp; Rakheja, &quot;Dynamic analysis of railway vehicle-track interactions due to wheel flat with a pitch-plane vehicle model&quot;)" author="The railvti authors" version="0.1.0" copyright="Copyright (c) 2026 the railvti authors" license="MIT OR Apache-2.0" generationTool="railvti 0.1.0" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="WagonTrack" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"/>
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
    <ScalarVariable name="vehicle.carBodyMass" valueReference="0" description="Car body mass M_c of the wagon, the whole body&apos;s share on the rail (two quarter-car shares by default); each wheel carries (M_c/4 + M_t/2 + M_w) g at rest" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="38800"/>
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
    <ScalarVariable name="vehicle.pivotHeight" valueReference="11" description="Height h_p of the car body&apos;s pivot on the bogie above the axles (longitudinal load transfer; 0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="vehicle.bogieCentreHeight" valueReference="12" description="Height h_t of the bogie&apos;s centre of mass above the axles (longitudinal load transfer)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="vehicle.carBodyPitchInertia" valueReference="13" description="Car body pitch inertia J_c (the whole body&apos;s share on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="828000"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="vehicle.bogieCentreDistance" valueReference="14" description="Distance 2 l_c between the two bogie centres" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="12.2"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="vehicle.carLength" valueReference="15" description="Car length L_car over couplers: the next car&apos;s front wheel is this far behind this car&apos;s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="17.4"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="vehicle.centreOfMassHeight" valueReference="16" description="Height h_c of the car body&apos;s centre of mass above the axles (its pitch moment under an acceleration, -a M_c (h_c - h_p))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="vehicle.initialPosition" valueReference="17" description="Position x_0 of the front wheel along the rail at t = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="30"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="contact.hertzCoefficient" valueReference="18" description="Hertz contact coefficient C_H in P = C_H max(0, compression)^1.5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m1.5" start="87000000000"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="track.railMassPerLength" valueReference="19" description="Rail mass per length m_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="60.64"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="track.railBendingStiffness" valueReference="20" description="Rail bending stiffness EI" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" start="6620000"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="track.sleeperMass" valueReference="21" description="Half sleeper mass M_s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="118.5"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="track.ballastMass" valueReference="22" description="Ballast block mass M_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="739"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="track.padStiffness" valueReference="23" description="Rail pad stiffness K_p" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="MN/m" start="120000000"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="track.padDamping" valueReference="24" description="Rail pad damping C_p" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="75000"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="track.ballastStiffness" valueReference="25" description="Ballast stiffness K_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="MN/m" start="182000000"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="track.ballastDamping" valueReference="26" description="Ballast damping C_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="58800"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="track.ballastShearStiffness" valueReference="27" description="Ballast shear stiffness K_w between neighbouring blocks" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="MN/m" start="147000000"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="track.ballastShearDamping" valueReference="28" description="Ballast shear damping C_w between neighbouring blocks" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="80000"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="track.subgradeStiffness" valueReference="29" description="Subgrade stiffness K_f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="MN/m" start="78400000"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="track.subgradeDamping" valueReference="30" description="Subgrade damping C_f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="31150"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="track.sleeperSpacing" valueReference="31" description="Sleeper spacing l_s (sleeper i at x = i l_s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="track.sleeperCount" valueReference="32" description="Number N of sleepers; the rail is (N + 1) l_s long, simply supported at both ends" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="150"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="track.modeCount" valueReference="33" description="Number K of rail sine modes" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="40000" start="150"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="track.travelling" valueReference="34" description="true: a window of N sleepers travels with the vehicle along an unbounded line (any distance, standstill, reversing); false: the fixed rail of N sleepers, the run ends where a wheel reaches a rail support" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="wheel[1].flat[1].depth" valueReference="35" description="Depth D of flat 1 on the bogie 1 leading wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.001"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="wheel[1].flat[1].length" valueReference="36" description="Length L of flat 1 on the bogie 1 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0528"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="wheel[1].flat[1].position" valueReference="37" description="Rolled distance s_0 at which the leading edge of flat 1 on the bogie 1 leading wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="wheel[1].flat[2].depth" valueReference="38" description="Depth D of flat 2 on the bogie 1 leading wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="wheel[1].flat[2].length" valueReference="39" description="Length L of flat 2 on the bogie 1 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="wheel[1].flat[2].position" valueReference="40" description="Rolled distance s_0 at which the leading edge of flat 2 on the bogie 1 leading wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="wheel[1].flat[3].depth" valueReference="41" description="Depth D of flat 3 on the bogie 1 leading wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="wheel[1].flat[3].length" valueReference="42" description="Length L of flat 3 on the bogie 1 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="wheel[1].flat[3].position" valueReference="43" description="Rolled distance s_0 at which the leading edge of flat 3 on the bogie 1 leading wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="wheel[2].flat[1].depth" valueReference="44" description="Depth D of flat 1 on the bogie 1 trailing wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="wheel[2].flat[1].length" valueReference="45" description="Length L of flat 1 on the bogie 1 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="wheel[2].flat[1].position" valueReference="46" description="Rolled distance s_0 at which the leading edge of flat 1 on the bogie 1 trailing wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="wheel[2].flat[2].depth" valueReference="47" description="Depth D of flat 2 on the bogie 1 trailing wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="wheel[2].flat[2].length" valueReference="48" description="Length L of flat 2 on the bogie 1 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="wheel[2].flat[2].position" valueReference="49" description="Rolled distance s_0 at which the leading edge of flat 2 on the bogie 1 trailing wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="wheel[2].flat[3].depth" valueReference="50" description="Depth D of flat 3 on the bogie 1 trailing wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="wheel[2].flat[3].length" valueReference="51" description="Length L of flat 3 on the bogie 1 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="wheel[2].flat[3].position" valueReference="52" description="Rolled distance s_0 at which the leading edge of flat 3 on the bogie 1 trailing wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="wheel[3].flat[1].depth" valueReference="53" description="Depth D of flat 1 on the bogie 2 leading wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="wheel[3].flat[1].length" valueReference="54" description="Length L of flat 1 on the bogie 2 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="wheel[3].flat[1].position" valueReference="55" description="Rolled distance s_0 at which the leading edge of flat 1 on the bogie 2 leading wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="wheel[3].flat[2].depth" valueReference="56" description="Depth D of flat 2 on the bogie 2 leading wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="wheel[3].flat[2].length" valueReference="57" description="Length L of flat 2 on the bogie 2 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="wheel[3].flat[2].position" valueReference="58" description="Rolled distance s_0 at which the leading edge of flat 2 on the bogie 2 leading wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="wheel[3].flat[3].depth" valueReference="59" description="Depth D of flat 3 on the bogie 2 leading wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="wheel[3].flat[3].length" valueReference="60" description="Length L of flat 3 on the bogie 2 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="wheel[3].flat[3].position" valueReference="61" description="Rolled distance s_0 at which the leading edge of flat 3 on the bogie 2 leading wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="wheel[4].flat[1].depth" valueReference="62" description="Depth D of flat 1 on the bogie 2 trailing wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="wheel[4].flat[1].length" valueReference="63" description="Length L of flat 1 on the bogie 2 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="wheel[4].flat[1].position" valueReference="64" description="Rolled distance s_0 at which the leading edge of flat 1 on the bogie 2 trailing wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="wheel[4].flat[2].depth" valueReference="65" description="Depth D of flat 2 on the bogie 2 trailing wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="wheel[4].flat[2].length" valueReference="66" description="Length L of flat 2 on the bogie 2 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="wheel[4].flat[2].position" valueReference="67" description="Rolled distance s_0 at which the leading edge of flat 2 on the bogie 2 trailing wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="wheel[4].flat[3].depth" valueReference="68" description="Depth D of flat 3 on the bogie 2 trailing wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="wheel[4].flat[3].length" valueReference="69" description="Length L of flat 3 on the bogie 2 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="wheel[4].flat[3].position" valueReference="70" description="Rolled distance s_0 at which the leading edge of flat 3 on the bogie 2 trailing wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="monitor.sleeper" valueReference="71" description="Sleeper i of the line (at x = i l_s, any integer) reported by the monitor.* outputs; they are 0 while the travelling window does not hold it (on a fixed rail: 1..N)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="22"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="solver.maxStep" valueReference="72" description="Largest integration step inside a communication step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.000078"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="solver.method" valueReference="73" description="Integration scheme: rk4 (1) classical Runge-Kutta, its step bounded by the stiffest rail mode; exponential (2) exact propagation of the linear track, any mode count at any step" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SolverMethod" start="1"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="wheel[1].staticLoad" valueReference="74" description="Static wheel load of wheel 1, bogie 1 leading (M_w g + its bearing force at rest)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="wheel[2].staticLoad" valueReference="75" description="Static wheel load of wheel 2, bogie 1 trailing (M_w g + its bearing force at rest)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="wheel[3].staticLoad" valueReference="76" description="Static wheel load of wheel 3, bogie 2 leading (M_w g + its bearing force at rest)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="wheel[4].staticLoad" valueReference="77" description="Static wheel load of wheel 4, bogie 2 trailing (M_w g + its bearing force at rest)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="speed" valueReference="78" description="Vehicle speed along the rail (pure rolling); 0 = standstill, negative = running backwards" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="7.5"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="acceleration" valueReference="79" description="Forward acceleration of the vehicle (negative when braking) for the longitudinal load transfer, pitch moment M_a = -a (M_c h_p + M_t h_t) on the bogie; a derivative of speed is never used in its place" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="wheel[1].slipVelocity" valueReference="80" description="Slip velocity v - omega_j R of wheel 1 (0 rolling, = speed locked): its flat turns through the rolled distance s_j, the integral of speed - slipVelocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="wheel[2].slipVelocity" valueReference="81" description="Slip velocity v - omega_j R of wheel 2 (0 rolling, = speed locked): its flat turns through the rolled distance s_j, the integral of speed - slipVelocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="wheel[3].slipVelocity" valueReference="82" description="Slip velocity v - omega_j R of wheel 3 (0 rolling, = speed locked): its flat turns through the rolled distance s_j, the integral of speed - slipVelocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="wheel[4].slipVelocity" valueReference="83" description="Slip velocity v - omega_j R of wheel 4 (0 rolling, = speed locked): its flat turns through the rolled distance s_j, the integral of speed - slipVelocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="wheel[1].contactForce" valueReference="84" description="Wheel-rail contact force P_j (&gt;= 0), bogie 1 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="wheel[1].bearingForce" valueReference="85" description="Primary suspension (bearing) force, compression positive, bogie 1 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="wheel[1].displacement" valueReference="86" description="Wheel centre displacement w_wj (downward), bogie 1 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="wheel[1].railDisplacement" valueReference="87" description="Rail displacement under the wheel w_r(x_j) (downward), bogie 1 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="wheel[1].flatDepth" valueReference="88" description="Defect depth at the contact point r_j(s), bogie 1 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="wheel[1].position" valueReference="89" description="Position of the wheel along the rail x_j, bogie 1 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="wheel[1].rolledDistance" valueReference="90" description="Rolled distance s_j of the wheel (the integral of speed - slipVelocity), bogie 1 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="wheel[2].contactForce" valueReference="91" description="Wheel-rail contact force P_j (&gt;= 0), bogie 1 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="wheel[2].bearingForce" valueReference="92" description="Primary suspension (bearing) force, compression positive, bogie 1 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="wheel[2].displacement" valueReference="93" description="Wheel centre displacement w_wj (downward), bogie 1 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="wheel[2].railDisplacement" valueReference="94" description="Rail displacement under the wheel w_r(x_j) (downward), bogie 1 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="wheel[2].flatDepth" valueReference="95" description="Defect depth at the contact point r_j(s), bogie 1 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="wheel[2].position" valueReference="96" description="Position of the wheel along the rail x_j, bogie 1 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="wheel[2].rolledDistance" valueReference="97" description="Rolled distance s_j of the wheel (the integral of speed - slipVelocity), bogie 1 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="wheel[3].contactForce" valueReference="98" description="Wheel-rail contact force P_j (&gt;= 0), bogie 2 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="wheel[3].bearingForce" valueReference="99" description="Primary suspension (bearing) force, compression positive, bogie 2 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="wheel[3].displacement" valueReference="100" description="Wheel centre displacement w_wj (downward), bogie 2 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="wheel[3].railDisplacement" valueReference="101" description="Rail displacement under the wheel w_r(x_j) (downward), bogie 2 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="wheel[3].flatDepth" valueReference="102" description="Defect depth at the contact point r_j(s), bogie 2 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="wheel[3].position" valueReference="103" description="Position of the wheel along the rail x_j, bogie 2 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="wheel[3].rolledDistance" valueReference="104" description="Rolled distance s_j of the wheel (the integral of speed - slipVelocity), bogie 2 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="wheel[4].contactForce" valueReference="105" description="Wheel-rail contact force P_j (&gt;= 0), bogie 2 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="wheel[4].bearingForce" valueReference="106" description="Primary suspension (bearing) force, compression positive, bogie 2 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="wheel[4].displacement" valueReference="107" description="Wheel centre displacement w_wj (downward), bogie 2 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="wheel[4].railDisplacement" valueReference="108" description="Rail displacement under the wheel w_r(x_j) (downward), bogie 2 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="wheel[4].flatDepth" valueReference="109" description="Defect depth at the contact point r_j(s), bogie 2 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="wheel[4].position" valueReference="110" description="Position of the wheel along the rail x_j, bogie 2 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="wheel[4].rolledDistance" valueReference="111" description="Rolled distance s_j of the wheel (the integral of speed - slipVelocity), bogie 2 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="carBody.displacement" valueReference="112" description="Car body displacement w_c at its centre (downward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="carBody.pitch" valueReference="113" description="Car body pitch angle beta (positive lowers the front)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="bogie[1].displacement" valueReference="114" description="Displacement w_t of bogie 1 (downward), the leading bogie" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="bogie[1].pitch" valueReference="115" description="Pitch angle psi of bogie 1 (positive lowers the front), the leading bogie" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="bogie[2].displacement" valueReference="116" description="Displacement w_t of bogie 2 (downward), the trailing bogie" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="bogie[2].pitch" valueReference="117" description="Pitch angle psi of bogie 2 (positive lowers the front), the trailing bogie" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="monitor.padForce" valueReference="118" description="Rail pad force F_p,i at the monitored sleeper (eq. 7 of the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="monitor.ballastForce" valueReference="119" description="Ballast force F_b + S at the monitored sleeper (eq. 10 of the documentation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="monitor.railDisplacement" valueReference="120" description="Rail displacement above the monitored sleeper" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="monitor.sleeperDisplacement" valueReference="121" description="Displacement of the monitored sleeper" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="monitor.ballastDisplacement" valueReference="122" description="Displacement of the ballast block under the monitored sleeper" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="track.profile.spectrum" valueReference="123" description="Spectrum the rail-top profile eta(x) is generated from, by seed, for any distance (none = 0, fra1..fra6 = 1..6, germanLow = 7, germanHigh = 8)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ProfileSpectrum" start="0"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="track.profile.seed" valueReference="124" description="Seed of the generated rail-top profile: eta depends on x and the seed alone" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="track.profile.minWavelength" valueReference="125" description="Shortest wavelength of the generated profile (0 = the spectrum&apos;s band)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="track.profile.maxWavelength" valueReference="126" description="Longest wavelength of the generated profile (0 = the spectrum&apos;s band)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="track.profile.scale" valueReference="127" description="Factor on the rail-top profile eta (measured and generated alike; 0 = a perfect rail)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="track.defect[1].sleeper" valueReference="128" description="Sleeper i of the line (at x = i l_s) with support defect 1; 0 = unused, and a slot with nominal values has no effect" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="track.defect[1].gap" valueReference="129" description="Gap under the sleeper of defect 1 (&gt;= 0; a hanging sleeper: its ballast acts only once the gap is closed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="track.defect[1].padStiffnessFactor" valueReference="130" description="Factor on the rail pad stiffness K_p of defect 1 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="track.defect[1].padDampingFactor" valueReference="131" description="Factor on the rail pad damping C_p of defect 1 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="track.defect[1].ballastStiffnessFactor" valueReference="132" description="Factor on the ballast stiffness K_b of defect 1 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="track.defect[1].ballastDampingFactor" valueReference="133" description="Factor on the ballast damping C_b of defect 1 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="track.defect[2].sleeper" valueReference="134" description="Sleeper i of the line (at x = i l_s) with support defect 2; 0 = unused, and a slot with nominal values has no effect" causality="parameter" variability="fixed" initial="exact">
      <Integer start="-1"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="track.defect[2].gap" valueReference="135" description="Gap under the sleeper of defect 2 (&gt;= 0; a hanging sleeper: its ballast acts only once the gap is closed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="track.defect[2].padStiffnessFactor" valueReference="136" description="Factor on the rail pad stiffness K_p of defect 2 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="track.defect[2].padDampingFactor" valueReference="137" description="Factor on the rail pad damping C_p of defect 2 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="track.defect[2].ballastStiffnessFactor" valueReference="138" description="Factor on the ballast stiffness K_b of defect 2 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="track.defect[2].ballastDampingFactor" valueReference="139" description="Factor on the ballast damping C_b of defect 2 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="track.defect[3].sleeper" valueReference="140" description="Sleeper i of the line (at x = i l_s) with support defect 3; 0 = unused, and a slot with nominal values has no effect" causality="parameter" variability="fixed" initial="exact">
      <Integer start="-2"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="track.defect[3].gap" valueReference="141" description="Gap under the sleeper of defect 3 (&gt;= 0; a hanging sleeper: its ballast acts only once the gap is closed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="track.defect[3].padStiffnessFactor" valueReference="142" description="Factor on the rail pad stiffness K_p of defect 3 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="track.defect[3].padDampingFactor" valueReference="143" description="Factor on the rail pad damping C_p of defect 3 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="track.defect[3].ballastStiffnessFactor" valueReference="144" description="Factor on the ballast stiffness K_b of defect 3 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="track.defect[3].ballastDampingFactor" valueReference="145" description="Factor on the ballast damping C_b of defect 3 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="track.defect[4].sleeper" valueReference="146" description="Sleeper i of the line (at x = i l_s) with support defect 4; 0 = unused, and a slot with nominal values has no effect" causality="parameter" variability="fixed" initial="exact">
      <Integer start="-3"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="track.defect[4].gap" valueReference="147" description="Gap under the sleeper of defect 4 (&gt;= 0; a hanging sleeper: its ballast acts only once the gap is closed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="track.defect[4].padStiffnessFactor" valueReference="148" description="Factor on the rail pad stiffness K_p of defect 4 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="track.defect[4].padDampingFactor" valueReference="149" description="Factor on the rail pad damping C_p of defect 4 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="track.defect[4].ballastStiffnessFactor" valueReference="150" description="Factor on the ballast stiffness K_b of defect 4 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="track.defect[4].ballastDampingFactor" valueReference="151" description="Factor on the ballast damping C_b of defect 4 (1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="wheel[1].polygon[1].order" valueReference="152" description="Order n of polygon 1 on the bogie 1 leading wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="wheel[1].polygon[1].amplitude" valueReference="153" description="Amplitude a of polygon 1 on the bogie 1 leading wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="wheel[1].polygon[1].phase" valueReference="154" description="Phase of polygon 1 on the bogie 1 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="wheel[1].polygon[2].order" valueReference="155" description="Order n of polygon 2 on the bogie 1 leading wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="wheel[1].polygon[2].amplitude" valueReference="156" description="Amplitude a of polygon 2 on the bogie 1 leading wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="wheel[1].polygon[2].phase" valueReference="157" description="Phase of polygon 2 on the bogie 1 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="wheel[1].polygon[3].order" valueReference="158" description="Order n of polygon 3 on the bogie 1 leading wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="wheel[1].polygon[3].amplitude" valueReference="159" description="Amplitude a of polygon 3 on the bogie 1 leading wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="wheel[1].polygon[3].phase" valueReference="160" description="Phase of polygon 3 on the bogie 1 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="wheel[2].polygon[1].order" valueReference="161" description="Order n of polygon 1 on the bogie 1 trailing wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="wheel[2].polygon[1].amplitude" valueReference="162" description="Amplitude a of polygon 1 on the bogie 1 trailing wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="wheel[2].polygon[1].phase" valueReference="163" description="Phase of polygon 1 on the bogie 1 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="wheel[2].polygon[2].order" valueReference="164" description="Order n of polygon 2 on the bogie 1 trailing wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="wheel[2].polygon[2].amplitude" valueReference="165" description="Amplitude a of polygon 2 on the bogie 1 trailing wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="wheel[2].polygon[2].phase" valueReference="166" description="Phase of polygon 2 on the bogie 1 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="wheel[2].polygon[3].order" valueReference="167" description="Order n of polygon 3 on the bogie 1 trailing wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="wheel[2].polygon[3].amplitude" valueReference="168" description="Amplitude a of polygon 3 on the bogie 1 trailing wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="wheel[2].polygon[3].phase" valueReference="169" description="Phase of polygon 3 on the bogie 1 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="wheel[3].polygon[1].order" valueReference="170" description="Order n of polygon 1 on the bogie 2 leading wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="wheel[3].polygon[1].amplitude" valueReference="171" description="Amplitude a of polygon 1 on the bogie 2 leading wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="wheel[3].polygon[1].phase" valueReference="172" description="Phase of polygon 1 on the bogie 2 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="wheel[3].polygon[2].order" valueReference="173" description="Order n of polygon 2 on the bogie 2 leading wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="wheel[3].polygon[2].amplitude" valueReference="174" description="Amplitude a of polygon 2 on the bogie 2 leading wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="wheel[3].polygon[2].phase" valueReference="175" description="Phase of polygon 2 on the bogie 2 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="wheel[3].polygon[3].order" valueReference="176" description="Order n of polygon 3 on the bogie 2 leading wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="wheel[3].polygon[3].amplitude" valueReference="177" description="Amplitude a of polygon 3 on the bogie 2 leading wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="wheel[3].polygon[3].phase" valueReference="178" description="Phase of polygon 3 on the bogie 2 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="wheel[4].polygon[1].order" valueReference="179" description="Order n of polygon 1 on the bogie 2 trailing wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="wheel[4].polygon[1].amplitude" valueReference="180" description="Amplitude a of polygon 1 on the bogie 2 trailing wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="wheel[4].polygon[1].phase" valueReference="181" description="Phase of polygon 1 on the bogie 2 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="wheel[4].polygon[2].order" valueReference="182" description="Order n of polygon 2 on the bogie 2 trailing wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="wheel[4].polygon[2].amplitude" valueReference="183" description="Amplitude a of polygon 2 on the bogie 2 trailing wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="wheel[4].polygon[2].phase" valueReference="184" description="Phase of polygon 2 on the bogie 2 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="wheel[4].polygon[3].order" valueReference="185" description="Order n of polygon 3 on the bogie 2 trailing wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="wheel[4].polygon[3].amplitude" valueReference="186" description="Amplitude a of polygon 3 on the bogie 2 trailing wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="wheel[4].polygon[3].phase" valueReference="187" description="Phase of polygon 3 on the bogie 2 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="wheel[1].railProfile" valueReference="188" description="Rail-top profile eta(x_j) at the contact point (positive down: a dip), bogie 1 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="wheel[2].railProfile" valueReference="189" description="Rail-top profile eta(x_j) at the contact point (positive down: a dip), bogie 1 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="wheel[3].railProfile" valueReference="190" description="Rail-top profile eta(x_j) at the contact point (positive down: a dip), bogie 2 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="wheel[4].railProfile" valueReference="191" description="Rail-top profile eta(x_j) at the contact point (positive down: a dip), bogie 2 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="detector.position" valueReference="192" description="Where the detector&apos;s first crib starts on the line: at the sleeper nearest this position (i = round(x / l_s)); crib c spans the bay from sleeper i + c - 1 to i + c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="12"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="detector.cribCount" valueReference="193" description="Number of consecutive cribs (bays between two sleepers) of the wheel impact load detector; 0 = no detector (all detector[c].load read 0 and nothing is computed)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="16" start="0"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="detector.gaugeOffset" valueReference="194" description="Distance of each of a crib&apos;s two shear gauges from its sleeper, as a fraction of the sleeper spacing (strictly between 0 and 0.5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0.25"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="detector[1].load" valueReference="195" description="What crib 1&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="detector[2].load" valueReference="196" description="What crib 2&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="detector[3].load" valueReference="197" description="What crib 3&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="detector[4].load" valueReference="198" description="What crib 4&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="detector[5].load" valueReference="199" description="What crib 5&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="detector[6].load" valueReference="200" description="What crib 6&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="detector[7].load" valueReference="201" description="What crib 7&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="detector[8].load" valueReference="202" description="What crib 8&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="detector[9].load" valueReference="203" description="What crib 9&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="detector[10].load" valueReference="204" description="What crib 10&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="detector[11].load" valueReference="205" description="What crib 11&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 11" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="detector[12].load" valueReference="206" description="What crib 12&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 12" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="detector[13].load" valueReference="207" description="What crib 13&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 13" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="detector[14].load" valueReference="208" description="What crib 14&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 14" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="detector[15].load" valueReference="209" description="What crib 15&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 15" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="detector[16].load" valueReference="210" description="What crib 16&apos;s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: the wheel loads between them less the inertia of the rail there; 0 while the track window does not hold the crib or when detector.cribCount &lt; 16" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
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
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
