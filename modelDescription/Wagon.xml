<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Wagon" guid="{8785d406-4819-30fd-d505-836291f68a64}" description="Freight wagon (10-DOF pitch-plane car body on two bogies, four wheels) with wheel flats on its own: takes contact forces and speed, gives tread displacements and wheel positions (after Uzzal, Ahmed &amp; Rakheja, &quot;Dynamic analysis of railway vehicle-track interactions due to wheel flat with a pitch-plane vehicle model&quot;)" author="The railvti authors" version="0.1.0" copyright="Copyright (c) 2026 the railvti authors" license="MIT OR Apache-2.0" generationTool="railvti 0.1.0" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Wagon" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"/>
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
    <ScalarVariable name="wheel[1].flat[1].depth" valueReference="18" description="Depth D of flat 1 on the bogie 1 leading wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.001"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="wheel[1].flat[1].length" valueReference="19" description="Length L of flat 1 on the bogie 1 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0528"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="wheel[1].flat[1].position" valueReference="20" description="Rolled distance s_0 at which the leading edge of flat 1 on the bogie 1 leading wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="wheel[1].flat[2].depth" valueReference="21" description="Depth D of flat 2 on the bogie 1 leading wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="wheel[1].flat[2].length" valueReference="22" description="Length L of flat 2 on the bogie 1 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="wheel[1].flat[2].position" valueReference="23" description="Rolled distance s_0 at which the leading edge of flat 2 on the bogie 1 leading wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="wheel[1].flat[3].depth" valueReference="24" description="Depth D of flat 3 on the bogie 1 leading wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="wheel[1].flat[3].length" valueReference="25" description="Length L of flat 3 on the bogie 1 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="wheel[1].flat[3].position" valueReference="26" description="Rolled distance s_0 at which the leading edge of flat 3 on the bogie 1 leading wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="wheel[2].flat[1].depth" valueReference="27" description="Depth D of flat 1 on the bogie 1 trailing wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="wheel[2].flat[1].length" valueReference="28" description="Length L of flat 1 on the bogie 1 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="wheel[2].flat[1].position" valueReference="29" description="Rolled distance s_0 at which the leading edge of flat 1 on the bogie 1 trailing wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="wheel[2].flat[2].depth" valueReference="30" description="Depth D of flat 2 on the bogie 1 trailing wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="wheel[2].flat[2].length" valueReference="31" description="Length L of flat 2 on the bogie 1 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="wheel[2].flat[2].position" valueReference="32" description="Rolled distance s_0 at which the leading edge of flat 2 on the bogie 1 trailing wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="wheel[2].flat[3].depth" valueReference="33" description="Depth D of flat 3 on the bogie 1 trailing wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="wheel[2].flat[3].length" valueReference="34" description="Length L of flat 3 on the bogie 1 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="wheel[2].flat[3].position" valueReference="35" description="Rolled distance s_0 at which the leading edge of flat 3 on the bogie 1 trailing wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="wheel[3].flat[1].depth" valueReference="36" description="Depth D of flat 1 on the bogie 2 leading wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="wheel[3].flat[1].length" valueReference="37" description="Length L of flat 1 on the bogie 2 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="wheel[3].flat[1].position" valueReference="38" description="Rolled distance s_0 at which the leading edge of flat 1 on the bogie 2 leading wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="wheel[3].flat[2].depth" valueReference="39" description="Depth D of flat 2 on the bogie 2 leading wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="wheel[3].flat[2].length" valueReference="40" description="Length L of flat 2 on the bogie 2 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="wheel[3].flat[2].position" valueReference="41" description="Rolled distance s_0 at which the leading edge of flat 2 on the bogie 2 leading wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="wheel[3].flat[3].depth" valueReference="42" description="Depth D of flat 3 on the bogie 2 leading wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="wheel[3].flat[3].length" valueReference="43" description="Length L of flat 3 on the bogie 2 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="wheel[3].flat[3].position" valueReference="44" description="Rolled distance s_0 at which the leading edge of flat 3 on the bogie 2 leading wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="wheel[4].flat[1].depth" valueReference="45" description="Depth D of flat 1 on the bogie 2 trailing wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="wheel[4].flat[1].length" valueReference="46" description="Length L of flat 1 on the bogie 2 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="wheel[4].flat[1].position" valueReference="47" description="Rolled distance s_0 at which the leading edge of flat 1 on the bogie 2 trailing wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="wheel[4].flat[2].depth" valueReference="48" description="Depth D of flat 2 on the bogie 2 trailing wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="wheel[4].flat[2].length" valueReference="49" description="Length L of flat 2 on the bogie 2 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="wheel[4].flat[2].position" valueReference="50" description="Rolled distance s_0 at which the leading edge of flat 2 on the bogie 2 trailing wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="wheel[4].flat[3].depth" valueReference="51" description="Depth D of flat 3 on the bogie 2 trailing wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="wheel[4].flat[3].length" valueReference="52" description="Length L of flat 3 on the bogie 2 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="wheel[4].flat[3].position" valueReference="53" description="Rolled distance s_0 at which the leading edge of flat 3 on the bogie 2 trailing wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="solver.maxStep" valueReference="54" description="Largest integration step inside a communication step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.000078"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="wheel[1].staticLoad" valueReference="55" description="Static wheel load of wheel 1, bogie 1 leading (M_w g + its bearing force at rest)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="wheel[2].staticLoad" valueReference="56" description="Static wheel load of wheel 2, bogie 1 trailing (M_w g + its bearing force at rest)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="wheel[3].staticLoad" valueReference="57" description="Static wheel load of wheel 3, bogie 2 leading (M_w g + its bearing force at rest)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="wheel[4].staticLoad" valueReference="58" description="Static wheel load of wheel 4, bogie 2 trailing (M_w g + its bearing force at rest)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="wheel[1].contactForce" valueReference="59" description="Total wheel-rail contact force on wheel 1, static part included" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="102514.5"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="wheel[2].contactForce" valueReference="60" description="Total wheel-rail contact force on wheel 2, static part included" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="102514.5"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="wheel[3].contactForce" valueReference="61" description="Total wheel-rail contact force on wheel 3, static part included" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="102514.5"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="wheel[4].contactForce" valueReference="62" description="Total wheel-rail contact force on wheel 4, static part included" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="102514.5"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="speed" valueReference="63" description="Vehicle speed along the rail (pure rolling); 0 = standstill, negative = running backwards" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="7.5"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="acceleration" valueReference="64" description="Forward acceleration of the vehicle (negative when braking) for the longitudinal load transfer, pitch moment M_a = -a (M_c h_p + M_t h_t) on the bogie; a derivative of speed is never used in its place" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="wheel[1].slipVelocity" valueReference="65" description="Slip velocity v - omega_j R of wheel 1 (0 rolling, = speed locked): its flat turns through the rolled distance s_j, the integral of speed - slipVelocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="wheel[2].slipVelocity" valueReference="66" description="Slip velocity v - omega_j R of wheel 2 (0 rolling, = speed locked): its flat turns through the rolled distance s_j, the integral of speed - slipVelocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="wheel[3].slipVelocity" valueReference="67" description="Slip velocity v - omega_j R of wheel 3 (0 rolling, = speed locked): its flat turns through the rolled distance s_j, the integral of speed - slipVelocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="wheel[4].slipVelocity" valueReference="68" description="Slip velocity v - omega_j R of wheel 4 (0 rolling, = speed locked): its flat turns through the rolled distance s_j, the integral of speed - slipVelocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="wheel[1].treadDisplacement" valueReference="69" description="Tread displacement: wheel centre minus defect depth at the contact point (downward), 0 in the static equilibrium at t = 0, bogie 1 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="wheel[1].position" valueReference="70" description="Position of the wheel along the rail x_j, bogie 1 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="wheel[1].displacement" valueReference="71" description="Wheel centre displacement (downward), in the vehicle datum where the treads are 0 in the static equilibrium at t = 0, bogie 1 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="wheel[1].flatDepth" valueReference="72" description="Defect depth at the contact point r_j(s), bogie 1 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="wheel[1].bearingForce" valueReference="73" description="Primary suspension (bearing) force, compression positive, bogie 1 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="wheel[1].rolledDistance" valueReference="74" description="Rolled distance s_j of the wheel (the integral of speed - slipVelocity), bogie 1 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="wheel[2].treadDisplacement" valueReference="75" description="Tread displacement: wheel centre minus defect depth at the contact point (downward), 0 in the static equilibrium at t = 0, bogie 1 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="wheel[2].position" valueReference="76" description="Position of the wheel along the rail x_j, bogie 1 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="wheel[2].displacement" valueReference="77" description="Wheel centre displacement (downward), in the vehicle datum where the treads are 0 in the static equilibrium at t = 0, bogie 1 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="wheel[2].flatDepth" valueReference="78" description="Defect depth at the contact point r_j(s), bogie 1 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="wheel[2].bearingForce" valueReference="79" description="Primary suspension (bearing) force, compression positive, bogie 1 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="wheel[2].rolledDistance" valueReference="80" description="Rolled distance s_j of the wheel (the integral of speed - slipVelocity), bogie 1 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="wheel[3].treadDisplacement" valueReference="81" description="Tread displacement: wheel centre minus defect depth at the contact point (downward), 0 in the static equilibrium at t = 0, bogie 2 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="wheel[3].position" valueReference="82" description="Position of the wheel along the rail x_j, bogie 2 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="wheel[3].displacement" valueReference="83" description="Wheel centre displacement (downward), in the vehicle datum where the treads are 0 in the static equilibrium at t = 0, bogie 2 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="wheel[3].flatDepth" valueReference="84" description="Defect depth at the contact point r_j(s), bogie 2 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="wheel[3].bearingForce" valueReference="85" description="Primary suspension (bearing) force, compression positive, bogie 2 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="wheel[3].rolledDistance" valueReference="86" description="Rolled distance s_j of the wheel (the integral of speed - slipVelocity), bogie 2 leading wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="wheel[4].treadDisplacement" valueReference="87" description="Tread displacement: wheel centre minus defect depth at the contact point (downward), 0 in the static equilibrium at t = 0, bogie 2 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="wheel[4].position" valueReference="88" description="Position of the wheel along the rail x_j, bogie 2 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="wheel[4].displacement" valueReference="89" description="Wheel centre displacement (downward), in the vehicle datum where the treads are 0 in the static equilibrium at t = 0, bogie 2 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="wheel[4].flatDepth" valueReference="90" description="Defect depth at the contact point r_j(s), bogie 2 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="wheel[4].bearingForce" valueReference="91" description="Primary suspension (bearing) force, compression positive, bogie 2 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="wheel[4].rolledDistance" valueReference="92" description="Rolled distance s_j of the wheel (the integral of speed - slipVelocity), bogie 2 trailing wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="carBody.displacement" valueReference="93" description="Car body displacement w_c at its centre (downward), in the vehicle datum" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="carBody.pitch" valueReference="94" description="Car body pitch angle beta (positive lowers the front)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="bogie[1].displacement" valueReference="95" description="Displacement w_t of bogie 1 (downward), the leading bogie, in the vehicle datum" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="bogie[1].pitch" valueReference="96" description="Pitch angle psi of bogie 1 (positive lowers the front), the leading bogie" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="bogie[2].displacement" valueReference="97" description="Displacement w_t of bogie 2 (downward), the trailing bogie, in the vehicle datum" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="bogie[2].pitch" valueReference="98" description="Pitch angle psi of bogie 2 (positive lowers the front), the trailing bogie" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="wheel[1].polygon[1].order" valueReference="99" description="Order n of polygon 1 on the bogie 1 leading wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="wheel[1].polygon[1].amplitude" valueReference="100" description="Amplitude a of polygon 1 on the bogie 1 leading wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="wheel[1].polygon[1].phase" valueReference="101" description="Phase of polygon 1 on the bogie 1 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="wheel[1].polygon[2].order" valueReference="102" description="Order n of polygon 2 on the bogie 1 leading wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="wheel[1].polygon[2].amplitude" valueReference="103" description="Amplitude a of polygon 2 on the bogie 1 leading wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="wheel[1].polygon[2].phase" valueReference="104" description="Phase of polygon 2 on the bogie 1 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="wheel[1].polygon[3].order" valueReference="105" description="Order n of polygon 3 on the bogie 1 leading wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="wheel[1].polygon[3].amplitude" valueReference="106" description="Amplitude a of polygon 3 on the bogie 1 leading wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="wheel[1].polygon[3].phase" valueReference="107" description="Phase of polygon 3 on the bogie 1 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="wheel[2].polygon[1].order" valueReference="108" description="Order n of polygon 1 on the bogie 1 trailing wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="wheel[2].polygon[1].amplitude" valueReference="109" description="Amplitude a of polygon 1 on the bogie 1 trailing wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="wheel[2].polygon[1].phase" valueReference="110" description="Phase of polygon 1 on the bogie 1 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="wheel[2].polygon[2].order" valueReference="111" description="Order n of polygon 2 on the bogie 1 trailing wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="wheel[2].polygon[2].amplitude" valueReference="112" description="Amplitude a of polygon 2 on the bogie 1 trailing wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="wheel[2].polygon[2].phase" valueReference="113" description="Phase of polygon 2 on the bogie 1 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="wheel[2].polygon[3].order" valueReference="114" description="Order n of polygon 3 on the bogie 1 trailing wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="wheel[2].polygon[3].amplitude" valueReference="115" description="Amplitude a of polygon 3 on the bogie 1 trailing wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="wheel[2].polygon[3].phase" valueReference="116" description="Phase of polygon 3 on the bogie 1 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="wheel[3].polygon[1].order" valueReference="117" description="Order n of polygon 1 on the bogie 2 leading wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="wheel[3].polygon[1].amplitude" valueReference="118" description="Amplitude a of polygon 1 on the bogie 2 leading wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="wheel[3].polygon[1].phase" valueReference="119" description="Phase of polygon 1 on the bogie 2 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="wheel[3].polygon[2].order" valueReference="120" description="Order n of polygon 2 on the bogie 2 leading wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="wheel[3].polygon[2].amplitude" valueReference="121" description="Amplitude a of polygon 2 on the bogie 2 leading wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="wheel[3].polygon[2].phase" valueReference="122" description="Phase of polygon 2 on the bogie 2 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="wheel[3].polygon[3].order" valueReference="123" description="Order n of polygon 3 on the bogie 2 leading wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="wheel[3].polygon[3].amplitude" valueReference="124" description="Amplitude a of polygon 3 on the bogie 2 leading wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="wheel[3].polygon[3].phase" valueReference="125" description="Phase of polygon 3 on the bogie 2 leading wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="wheel[4].polygon[1].order" valueReference="126" description="Order n of polygon 1 on the bogie 2 trailing wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="wheel[4].polygon[1].amplitude" valueReference="127" description="Amplitude a of polygon 1 on the bogie 2 trailing wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="wheel[4].polygon[1].phase" valueReference="128" description="Phase of polygon 1 on the bogie 2 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="wheel[4].polygon[2].order" valueReference="129" description="Order n of polygon 2 on the bogie 2 trailing wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="wheel[4].polygon[2].amplitude" valueReference="130" description="Amplitude a of polygon 2 on the bogie 2 trailing wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="wheel[4].polygon[2].phase" valueReference="131" description="Phase of polygon 2 on the bogie 2 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="wheel[4].polygon[3].order" valueReference="132" description="Order n of polygon 3 on the bogie 2 trailing wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="wheel[4].polygon[3].amplitude" valueReference="133" description="Amplitude a of polygon 3 on the bogie 2 trailing wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="wheel[4].polygon[3].phase" valueReference="134" description="Phase of polygon 3 on the bogie 2 trailing wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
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
      <Unknown index="99" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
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
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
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
      <Unknown index="99" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
