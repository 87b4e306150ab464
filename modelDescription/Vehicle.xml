<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Vehicle" guid="{11a21f60-252d-13fd-9bf7-88519b18f902}" description="Freight car, 5-DOF pitch-plane quarter car with wheel flats: takes contact forces and speed, gives tread displacements and wheel positions (after Uzzal, Ahmed &amp; Rakheja, &quot;Dynamic analysis of railway vehicle-track interactions due to wheel flat with a pitch-plane vehicle model&quot;)" author="The railvti authors" version="0.1.0" copyright="Copyright (c) 2026 the railvti authors" license="MIT OR Apache-2.0" generationTool="railvti 0.1.0" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Vehicle" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"/>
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
    <ScalarVariable name="wheel[1].flat[1].depth" valueReference="14" description="Depth D of flat 1 on the front wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="wheel[1].flat[1].length" valueReference="15" description="Length L of flat 1 on the front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="wheel[1].flat[1].position" valueReference="16" description="Rolled distance s_0 at which the leading edge of flat 1 on the front wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="wheel[1].flat[2].depth" valueReference="17" description="Depth D of flat 2 on the front wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="wheel[1].flat[2].length" valueReference="18" description="Length L of flat 2 on the front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="wheel[1].flat[2].position" valueReference="19" description="Rolled distance s_0 at which the leading edge of flat 2 on the front wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="wheel[1].flat[3].depth" valueReference="20" description="Depth D of flat 3 on the front wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="wheel[1].flat[3].length" valueReference="21" description="Length L of flat 3 on the front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="wheel[1].flat[3].position" valueReference="22" description="Rolled distance s_0 at which the leading edge of flat 3 on the front wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="wheel[2].flat[1].depth" valueReference="23" description="Depth D of flat 1 on the rear wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0004"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="wheel[2].flat[1].length" valueReference="24" description="Length L of flat 1 on the rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.052"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="wheel[2].flat[1].position" valueReference="25" description="Rolled distance s_0 at which the leading edge of flat 1 on the rear wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.7850621709845735"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="wheel[2].flat[2].depth" valueReference="26" description="Depth D of flat 2 on the rear wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="wheel[2].flat[2].length" valueReference="27" description="Length L of flat 2 on the rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="wheel[2].flat[2].position" valueReference="28" description="Rolled distance s_0 at which the leading edge of flat 2 on the rear wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="wheel[2].flat[3].depth" valueReference="29" description="Depth D of flat 3 on the rear wheel (0 = no flat)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="wheel[2].flat[3].length" valueReference="30" description="Length L of flat 3 on the rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="wheel[2].flat[3].position" valueReference="31" description="Rolled distance s_0 at which the leading edge of flat 3 on the rear wheel first reaches the rail (it returns every 2 pi R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="solver.maxStep" valueReference="32" description="Largest integration step inside a communication step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.000078"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="wheel[1].staticLoad" valueReference="33" description="Static wheel load of wheel 1 (M_w g + its bearing force at rest)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="wheel[2].staticLoad" valueReference="34" description="Static wheel load of wheel 2 (M_w g + its bearing force at rest)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="wheel[1].contactForce" valueReference="35" description="Total wheel-rail contact force on wheel 1, static part included" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="102514.5"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="wheel[2].contactForce" valueReference="36" description="Total wheel-rail contact force on wheel 2, static part included" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="102514.5"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="speed" valueReference="37" description="Vehicle speed along the rail (pure rolling); 0 = standstill, negative = running backwards" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="19.444444444444446"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="acceleration" valueReference="38" description="Forward acceleration of the vehicle (negative when braking) for the longitudinal load transfer, pitch moment M_a = -a (M_c h_p + M_t h_t) on the bogie; a derivative of speed is never used in its place" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="wheel[1].slipVelocity" valueReference="39" description="Slip velocity v - omega_j R of wheel 1 (0 rolling, = speed locked): its flat turns through the rolled distance s_j, the integral of speed - slipVelocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="wheel[2].slipVelocity" valueReference="40" description="Slip velocity v - omega_j R of wheel 2 (0 rolling, = speed locked): its flat turns through the rolled distance s_j, the integral of speed - slipVelocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="wheel[1].treadDisplacement" valueReference="41" description="Tread displacement: wheel centre minus defect depth at the contact point (downward), 0 in the static equilibrium at t = 0, front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="wheel[1].position" valueReference="42" description="Position of the wheel along the rail x_j, front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="wheel[1].displacement" valueReference="43" description="Wheel centre displacement (downward), in the vehicle datum where the treads are 0 in the static equilibrium at t = 0, front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="wheel[1].flatDepth" valueReference="44" description="Defect depth at the contact point r_j(s), front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="wheel[1].bearingForce" valueReference="45" description="Primary suspension (bearing) force, compression positive, front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="wheel[1].rolledDistance" valueReference="46" description="Rolled distance s_j of the wheel (the integral of speed - slipVelocity), front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="wheel[2].treadDisplacement" valueReference="47" description="Tread displacement: wheel centre minus defect depth at the contact point (downward), 0 in the static equilibrium at t = 0, rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="wheel[2].position" valueReference="48" description="Position of the wheel along the rail x_j, rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="wheel[2].displacement" valueReference="49" description="Wheel centre displacement (downward), in the vehicle datum where the treads are 0 in the static equilibrium at t = 0, rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="wheel[2].flatDepth" valueReference="50" description="Defect depth at the contact point r_j(s), rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="wheel[2].bearingForce" valueReference="51" description="Primary suspension (bearing) force, compression positive, rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="wheel[2].rolledDistance" valueReference="52" description="Rolled distance s_j of the wheel (the integral of speed - slipVelocity), rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="carBody.displacement" valueReference="53" description="Car body displacement w_c (downward), in the vehicle datum" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="bogie.displacement" valueReference="54" description="Bogie displacement w_t (downward), in the vehicle datum" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="bogie.pitch" valueReference="55" description="Bogie pitch angle psi (positive lowers the front)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="wheel[1].polygon[1].order" valueReference="56" description="Order n of polygon 1 on the front wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="wheel[1].polygon[1].amplitude" valueReference="57" description="Amplitude a of polygon 1 on the front wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="wheel[1].polygon[1].phase" valueReference="58" description="Phase of polygon 1 on the front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="wheel[1].polygon[2].order" valueReference="59" description="Order n of polygon 2 on the front wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="wheel[1].polygon[2].amplitude" valueReference="60" description="Amplitude a of polygon 2 on the front wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="wheel[1].polygon[2].phase" valueReference="61" description="Phase of polygon 2 on the front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="wheel[1].polygon[3].order" valueReference="62" description="Order n of polygon 3 on the front wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="wheel[1].polygon[3].amplitude" valueReference="63" description="Amplitude a of polygon 3 on the front wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="wheel[1].polygon[3].phase" valueReference="64" description="Phase of polygon 3 on the front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="wheel[2].polygon[1].order" valueReference="65" description="Order n of polygon 1 on the rear wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="wheel[2].polygon[1].amplitude" valueReference="66" description="Amplitude a of polygon 1 on the rear wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="wheel[2].polygon[1].phase" valueReference="67" description="Phase of polygon 1 on the rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="wheel[2].polygon[2].order" valueReference="68" description="Order n of polygon 2 on the rear wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="wheel[2].polygon[2].amplitude" valueReference="69" description="Amplitude a of polygon 2 on the rear wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="wheel[2].polygon[2].phase" valueReference="70" description="Phase of polygon 2 on the rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="wheel[2].polygon[3].order" valueReference="71" description="Order n of polygon 3 on the rear wheel (&gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="wheel[2].polygon[3].amplitude" valueReference="72" description="Amplitude a of polygon 3 on the rear wheel: r_j += a sin(n s_j / R + phase) (0 = unused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="wheel[2].polygon[3].phase" valueReference="73" description="Phase of polygon 3 on the rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
