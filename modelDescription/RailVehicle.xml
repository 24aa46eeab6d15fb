<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RailVehicle" guid="{971e71e0-c456-c59d-83d2-b0a5cb7e7307}" description="Full railway vehicle (carbody, bogies, wheelsets, suspensions from a vehicle file; Manchester benchmark vehicle 1 by default) on real wheel/rail profiles, in trajectory coordinates by the embedding technique (Shabana)" author="railfmu" version="0.1.0" generationTool="railfmu 0.1.0" generationDateAndTime="2026-12-22T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RailVehicle" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
      <DisplayUnit name="MN" factor="1e-6"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
      <DisplayUnit name="GPa" factor="1e-9"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
      <DisplayUnit name="km" factor="0.001"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="mrad" factor="1000"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m" displayUnit="mm"/>
    </SimpleType>
    <SimpleType name="Velocity">
      <Real quantity="Velocity" unit="m/s" displayUnit="km/h"/>
    </SimpleType>
    <SimpleType name="Acceleration">
      <Real quantity="Acceleration" unit="m/s2"/>
    </SimpleType>
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad"/>
    </SimpleType>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N" displayUnit="kN"/>
    </SimpleType>
    <SimpleType name="Torque">
      <Real quantity="Torque" unit="N.m" displayUnit="kN.m"/>
    </SimpleType>
    <SimpleType name="Pressure">
      <Real quantity="Pressure" unit="Pa" displayUnit="MPa"/>
    </SimpleType>
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="CreepCoefficient">
      <Real quantity="CreepCoefficient" unit="N" displayUnit="MN"/>
    </SimpleType>
    <SimpleType name="CreepMomentCoefficient">
      <Real quantity="CreepMomentCoefficient" unit="N.m" displayUnit="kN.m"/>
    </SimpleType>
    <SimpleType name="SpinCreepage">
      <Real quantity="SpinCreepage" unit="1/m"/>
    </SimpleType>
    <SimpleType name="Ratio">
      <Real quantity="Ratio" unit="1"/>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events: initialization, terminations, discarded steps, state restores"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always logged)"/>
    <Category name="logAll" description="All messages, including every FMI call"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" tolerance="1e-5" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="speed" valueReference="0" description="Prescribed forward speed of the vehicle along the track" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" displayUnit="km/h" min="0" max="150" start="30"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="traction_torque[1]" valueReference="1" description="Traction (positive) or braking torque on the axle of the wheelset" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" displayUnit="kN.m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="traction_torque[2]" valueReference="2" description="Traction (positive) or braking torque on the axle of the wheelset" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" displayUnit="kN.m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="traction_torque[3]" valueReference="3" description="Traction (positive) or braking torque on the axle of the wheelset" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" displayUnit="kN.m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="traction_torque[4]" valueReference="4" description="Traction (positive) or braking torque on the axle of the wheelset" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" displayUnit="kN.m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="pantograph.force" valueReference="5" description="Force of the pantograph on its base, pressing the roof down (the PantographCatenary FMU&apos;s pantograph.base_force)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" displayUnit="kN" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="track.irregularity.lateral" valueReference="6" description="Lateral alignment of the track at the leading wheelset, positive to the left; every other wheelset meets it when it reaches the same station (added to track.irregularities)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="track.irregularity.vertical" valueReference="7" description="Vertical alignment of the track at the leading wheelset, positive upwards, delayed to the others as the lateral one" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="coupler.front.force" valueReference="8" description="Longitudinal force of the coupler on the carbody, positive forwards (with longitudinal = free)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" displayUnit="kN" min="-2000000" max="2000000" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="coupler.rear.force" valueReference="9" description="Longitudinal force of the coupler on the carbody, positive forwards (with longitudinal = free)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" displayUnit="kN" min="-2000000" max="2000000" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="wheelset[1].left.rail.dy" valueReference="10" description="Lateral displacement of the rail under the wheel from an external track model, positive to the left" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="wheelset[1].left.rail.dz" valueReference="11" description="Vertical displacement of the rail under the wheel from an external track model, positive upwards" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="wheelset[1].right.rail.dy" valueReference="12" description="Lateral displacement of the rail under the wheel from an external track model, positive to the left" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="wheelset[1].right.rail.dz" valueReference="13" description="Vertical displacement of the rail under the wheel from an external track model, positive upwards" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="wheelset[2].left.rail.dy" valueReference="14" description="Lateral displacement of the rail under the wheel from an external track model, positive to the left" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="wheelset[2].left.rail.dz" valueReference="15" description="Vertical displacement of the rail under the wheel from an external track model, positive upwards" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="wheelset[2].right.rail.dy" valueReference="16" description="Lateral displacement of the rail under the wheel from an external track model, positive to the left" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="wheelset[2].right.rail.dz" valueReference="17" description="Vertical displacement of the rail under the wheel from an external track model, positive upwards" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="wheelset[3].left.rail.dy" valueReference="18" description="Lateral displacement of the rail under the wheel from an external track model, positive to the left" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="wheelset[3].left.rail.dz" valueReference="19" description="Vertical displacement of the rail under the wheel from an external track model, positive upwards" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="wheelset[3].right.rail.dy" valueReference="20" description="Lateral displacement of the rail under the wheel from an external track model, positive to the left" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="wheelset[3].right.rail.dz" valueReference="21" description="Vertical displacement of the rail under the wheel from an external track model, positive upwards" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="wheelset[4].left.rail.dy" valueReference="22" description="Lateral displacement of the rail under the wheel from an external track model, positive to the left" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="wheelset[4].left.rail.dz" valueReference="23" description="Vertical displacement of the rail under the wheel from an external track model, positive upwards" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="wheelset[4].right.rail.dy" valueReference="24" description="Lateral displacement of the rail under the wheel from an external track model, positive to the left" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="wheelset[4].right.rail.dz" valueReference="25" description="Vertical displacement of the rail under the wheel from an external track model, positive upwards" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="vehicle.file" valueReference="26" description="Vehicle file (JSON): an absolute path or a file in the FMU&apos;s resources (vehicles/manchester.json, the Manchester benchmark vehicle 1; vehicles/two_axle_wagon.json)" causality="parameter" variability="fixed" initial="exact">
      <String start="vehicles/manchester.json"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="longitudinal" valueReference="27" description="Forward motion: prescribed (every body at the input speed) or free (every body&apos;s arc length a degree of freedom, driven by traction_torque through the creep forces, against running resistance, grade and the couplers; speed is then the initial speed)" causality="parameter" variability="fixed" initial="exact">
      <String start="prescribed"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="formulation" valueReference="28" description="Equations of motion: embedding (trajectory coordinates less those the contact constraints fix, Shabana 6.4) or augmented (absolute coordinates with Euler parameters, the prescribed motion and the contact as constraints with Lagrange multipliers and Baumgarte stabilisation, the saddle-point system solved by its Schur complement on the multipliers; with longitudinal = free each body&apos;s station is the foot of its centre of gravity on the track)" causality="parameter" variability="fixed" initial="exact">
      <String start="embedding"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="track.file" valueReference="29" description="Track layout file (CSV s,curvature,superelevation,grade): an absolute path or a file in the FMU&apos;s resources; when set, track.radius and track.superelevation are ignored" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="track.radius" valueReference="30" description="Curve radius, positive for a left-hand curve; 0 is tangent track" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="track.superelevation" valueReference="31" description="Height of the right rail over the left rail" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.3" max="0.3" start="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="track.irregularities" valueReference="32" description="Track irregularities: a CSV file s,alignment,vertical,cross_level,gauge (absolute or in the resources), or a spectrum FRA1..FRA6, ERRI-low, ERRI-high with options :seed=N:lmin=L:lmax=L:runin=L [m] (a synthetic record fades in over runin, default 50 m, from the leading wheelset&apos;s start); alignment, vertical and cross level act on the wheelsets" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="wheel.profile" valueReference="33" description="Wheel profile: empty for the vehicle file&apos;s, &apos;conical&apos; (cones of wheel.conicity on knife-edge rails), a built-in profile (S1002) or a profile file" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="rail.profile" valueReference="34" description="Rail profile: empty for the vehicle file&apos;s, a built-in profile (UIC60) or a profile file" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="rail.inclination" valueReference="35" description="Rail inclination as a slope (0.025 = 1:40); -1 takes the vehicle file&apos;s" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Ratio" unit="1" min="-1" max="0.1" start="-1"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="track.gauge" valueReference="36" description="Track gauge; -1 takes the vehicle file&apos;s" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-1" max="2" start="-1"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="wheelset.flange_back" valueReference="37" description="Distance between the flange backs; -1 takes the vehicle file&apos;s" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-1" max="2" start="-1"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="wheel.radius" valueReference="38" description="Nominal rolling radius; -1 takes the vehicle file&apos;s" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-1" max="1.5" start="-1"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="wheel.conicity" valueReference="39" description="Conicity of conical wheels (wheel.profile = conical)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Ratio" unit="1" min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="contact.formulation" valueReference="40" description="Wheel/rail contact of real profiles: CCF (constraint: the contact table over y, z and roll of each wheelset fixed by it), ECF (elastic: z and roll free, Hertz penetration of every contact point with Hunt-Crossley damping, separation allowed; the ECF table over y and roll, the online search beyond it) or ECF-online (elastic, always the online search)" causality="parameter" variability="fixed" initial="exact">
      <String start="CCF"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="creep.law" valueReference="41" description="Creep force law: linear (Kalker), she (Shen-Hedrick-Elkins), polach, fastsim" causality="parameter" variability="fixed" initial="exact">
      <String start="polach"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="friction.mu" valueReference="42" description="Coefficient of friction" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Ratio" unit="1" min="0" max="2" start="0.36"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="material.E" valueReference="43" description="Young&apos;s modulus of wheel and rail steel" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa" min="1000000000" max="10000000000000" start="210000000000"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="material.nu" valueReference="44" description="Poisson&apos;s ratio of wheel and rail steel" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Ratio" unit="1" min="0" max="0.5" start="0.28"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="init.y" valueReference="45" description="Initial lateral displacement of every wheelset and bogie (a disturbed start)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.02" max="0.02" start="0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="init.yaw" valueReference="46" description="Initial yaw of every wheelset" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" unit="rad" min="-0.05" max="0.05" start="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="init.s" valueReference="47" description="Initial station of the vehicle&apos;s reference point along the track" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0" max="10000000" start="20"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="limit.y" valueReference="48" description="Half range of the contact table in lateral displacement; beyond it the flange climbs and the step ends with fmi2Discard" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0.002" max="0.05" start="0.015"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="limit.lift_time" valueReference="49" description="A wheel whose normal force stays non-positive (lifting) for longer than this ends the step with fmi2Discard (derailment)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" unit="s" min="0.0001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="solver.max_step" valueReference="50" description="Largest internal integration step" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" unit="s" min="1e-6" max="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="solver.method" valueReference="51" description="Implicit integrator: BDF2 (variable-step, one implicit stage per step: one evaluation of the equations per step once Newton&apos;s rate is known) or TR-BDF2 (two stages per step, L-stable)" causality="parameter" variability="fixed" initial="exact">
      <String start="BDF2"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="derailment.flange_angle" valueReference="52" description="Flange angle of the wheel profile on its rail (largest contact angle of the contact table), for Nadal&apos;s limit" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="contact.a" valueReference="53" description="Contact ellipse semi-axis along the rolling direction of the centred wheelset 1 under its static load" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="contact.b" valueReference="54" description="Contact ellipse semi-axis across the rolling direction, as contact.a" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="creep.f11" valueReference="55" description="Kalker&apos;s longitudinal creep coefficient G a b C11 of that ellipse" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="CreepCoefficient" unit="N" displayUnit="MN"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="creep.f22" valueReference="56" description="Kalker&apos;s lateral creep coefficient G a b C22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="CreepCoefficient" unit="N" displayUnit="MN"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="creep.f23" valueReference="57" description="Kalker&apos;s lateral/spin creep coefficient G (ab)^1.5 C23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="CreepMomentCoefficient" unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="creep.f33" valueReference="58" description="Kalker&apos;s spin creep coefficient G (ab)^2 C33 [N m^2]" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="CreepMomentCoefficient" unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="vehicle.wheelsets" valueReference="59" description="Number of wheelsets of the vehicle (outputs of further wheelsets stay zero)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="wheelset[1].y" valueReference="60" description="Lateral displacement relative to the track centreline, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="wheelset[1].yaw" valueReference="61" description="Yaw angle relative to the track (the angle of attack)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="wheelset[1].roll" valueReference="62" description="Roll angle relative to the track plane, positive left side up" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="wheelset[1].omega" valueReference="63" description="Angular velocity of the wheels about the axle (for a traction model)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="wheelset[1].sumY" valueReference="64" description="Sum of the lateral rail forces on the wheelset (the track-shifting force, opposite sign)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="wheelset[1].prudhomme_limit" valueReference="65" description="Prud&apos;homme&apos;s limit of the track-shifting force, 10 kN + P0/3 with P0 the static axle load" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="wheelset[1].prudhomme_margin" valueReference="66" description="Prud&apos;homme&apos;s limit minus |sumY|" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="wheelset[1].left.N" valueReference="67" description="Normal force of the rail on the wheel" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="wheelset[1].left.Y" valueReference="68" description="Lateral force of the rail on the wheel, track frame, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="wheelset[1].left.Q" valueReference="69" description="Vertical force of the rail on the wheel, track frame, positive upwards (wheel load)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="wheelset[1].left.Fx" valueReference="70" description="Longitudinal creep force of the rail on the wheel, positive forwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="wheelset[1].left.YQ" valueReference="71" description="Derailment quotient Y/Q, positive when the wheel pushes its rail outwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="wheelset[1].left.contact_angle" valueReference="72" description="Contact angle, positive when the normal force on the wheel points towards the track centre" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="wheelset[1].left.r" valueReference="73" description="Rolling radius at the contact point" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="wheelset[1].left.flange.N" valueReference="74" description="Normal force of a second (flange) contact point (zero with the constraint contact, which keeps one point per wheel)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="wheelset[1].left.points" valueReference="75" description="Number of contact points of the wheel within 0.1 mm of touching" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="wheelset[1].left.creepage.x" valueReference="76" description="Longitudinal creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="wheelset[1].left.creepage.y" valueReference="77" description="Lateral creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="wheelset[1].left.creepage.spin" valueReference="78" description="Spin creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="SpinCreepage" unit="1/m"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="wheelset[1].left.dQQ" valueReference="79" description="Wheel unloading (Q0 - Q)/Q0, Q0 the static wheel load" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="wheelset[1].left.nadal_limit" valueReference="80" description="Nadal&apos;s limit (tan d - mu)/(1 + mu tan d) at the current contact angle d" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="wheelset[1].left.YQ_2m" valueReference="81" description="Y/Q as its sliding mean over the last 2 m travelled (EN 14363)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="wheelset[1].right.N" valueReference="82" description="Normal force of the rail on the wheel" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="wheelset[1].right.Y" valueReference="83" description="Lateral force of the rail on the wheel, track frame, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="wheelset[1].right.Q" valueReference="84" description="Vertical force of the rail on the wheel, track frame, positive upwards (wheel load)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="wheelset[1].right.Fx" valueReference="85" description="Longitudinal creep force of the rail on the wheel, positive forwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="wheelset[1].right.YQ" valueReference="86" description="Derailment quotient Y/Q, positive when the wheel pushes its rail outwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="wheelset[1].right.contact_angle" valueReference="87" description="Contact angle, positive when the normal force on the wheel points towards the track centre" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="wheelset[1].right.r" valueReference="88" description="Rolling radius at the contact point" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="wheelset[1].right.flange.N" valueReference="89" description="Normal force of a second (flange) contact point (zero with the constraint contact, which keeps one point per wheel)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="wheelset[1].right.points" valueReference="90" description="Number of contact points of the wheel within 0.1 mm of touching" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="wheelset[1].right.creepage.x" valueReference="91" description="Longitudinal creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="wheelset[1].right.creepage.y" valueReference="92" description="Lateral creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="wheelset[1].right.creepage.spin" valueReference="93" description="Spin creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="SpinCreepage" unit="1/m"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="wheelset[1].right.dQQ" valueReference="94" description="Wheel unloading (Q0 - Q)/Q0, Q0 the static wheel load" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="wheelset[1].right.nadal_limit" valueReference="95" description="Nadal&apos;s limit (tan d - mu)/(1 + mu tan d) at the current contact angle d" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="wheelset[1].right.YQ_2m" valueReference="96" description="Y/Q as its sliding mean over the last 2 m travelled (EN 14363)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="wheelset[2].y" valueReference="97" description="Lateral displacement relative to the track centreline, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="wheelset[2].yaw" valueReference="98" description="Yaw angle relative to the track (the angle of attack)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="wheelset[2].roll" valueReference="99" description="Roll angle relative to the track plane, positive left side up" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="wheelset[2].omega" valueReference="100" description="Angular velocity of the wheels about the axle (for a traction model)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="wheelset[2].sumY" valueReference="101" description="Sum of the lateral rail forces on the wheelset (the track-shifting force, opposite sign)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="wheelset[2].prudhomme_limit" valueReference="102" description="Prud&apos;homme&apos;s limit of the track-shifting force, 10 kN + P0/3 with P0 the static axle load" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="wheelset[2].prudhomme_margin" valueReference="103" description="Prud&apos;homme&apos;s limit minus |sumY|" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="wheelset[2].left.N" valueReference="104" description="Normal force of the rail on the wheel" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="wheelset[2].left.Y" valueReference="105" description="Lateral force of the rail on the wheel, track frame, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="wheelset[2].left.Q" valueReference="106" description="Vertical force of the rail on the wheel, track frame, positive upwards (wheel load)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="wheelset[2].left.Fx" valueReference="107" description="Longitudinal creep force of the rail on the wheel, positive forwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="wheelset[2].left.YQ" valueReference="108" description="Derailment quotient Y/Q, positive when the wheel pushes its rail outwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="wheelset[2].left.contact_angle" valueReference="109" description="Contact angle, positive when the normal force on the wheel points towards the track centre" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="wheelset[2].left.r" valueReference="110" description="Rolling radius at the contact point" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="wheelset[2].left.flange.N" valueReference="111" description="Normal force of a second (flange) contact point (zero with the constraint contact, which keeps one point per wheel)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="wheelset[2].left.points" valueReference="112" description="Number of contact points of the wheel within 0.1 mm of touching" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="wheelset[2].left.creepage.x" valueReference="113" description="Longitudinal creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="wheelset[2].left.creepage.y" valueReference="114" description="Lateral creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="wheelset[2].left.creepage.spin" valueReference="115" description="Spin creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="SpinCreepage" unit="1/m"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="wheelset[2].left.dQQ" valueReference="116" description="Wheel unloading (Q0 - Q)/Q0, Q0 the static wheel load" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="wheelset[2].left.nadal_limit" valueReference="117" description="Nadal&apos;s limit (tan d - mu)/(1 + mu tan d) at the current contact angle d" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="wheelset[2].left.YQ_2m" valueReference="118" description="Y/Q as its sliding mean over the last 2 m travelled (EN 14363)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="wheelset[2].right.N" valueReference="119" description="Normal force of the rail on the wheel" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="wheelset[2].right.Y" valueReference="120" description="Lateral force of the rail on the wheel, track frame, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="wheelset[2].right.Q" valueReference="121" description="Vertical force of the rail on the wheel, track frame, positive upwards (wheel load)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="wheelset[2].right.Fx" valueReference="122" description="Longitudinal creep force of the rail on the wheel, positive forwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="wheelset[2].right.YQ" valueReference="123" description="Derailment quotient Y/Q, positive when the wheel pushes its rail outwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="wheelset[2].right.contact_angle" valueReference="124" description="Contact angle, positive when the normal force on the wheel points towards the track centre" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="wheelset[2].right.r" valueReference="125" description="Rolling radius at the contact point" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="wheelset[2].right.flange.N" valueReference="126" description="Normal force of a second (flange) contact point (zero with the constraint contact, which keeps one point per wheel)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="wheelset[2].right.points" valueReference="127" description="Number of contact points of the wheel within 0.1 mm of touching" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="wheelset[2].right.creepage.x" valueReference="128" description="Longitudinal creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="wheelset[2].right.creepage.y" valueReference="129" description="Lateral creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="wheelset[2].right.creepage.spin" valueReference="130" description="Spin creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="SpinCreepage" unit="1/m"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="wheelset[2].right.dQQ" valueReference="131" description="Wheel unloading (Q0 - Q)/Q0, Q0 the static wheel load" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="wheelset[2].right.nadal_limit" valueReference="132" description="Nadal&apos;s limit (tan d - mu)/(1 + mu tan d) at the current contact angle d" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="wheelset[2].right.YQ_2m" valueReference="133" description="Y/Q as its sliding mean over the last 2 m travelled (EN 14363)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="wheelset[3].y" valueReference="134" description="Lateral displacement relative to the track centreline, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="wheelset[3].yaw" valueReference="135" description="Yaw angle relative to the track (the angle of attack)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="wheelset[3].roll" valueReference="136" description="Roll angle relative to the track plane, positive left side up" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="wheelset[3].omega" valueReference="137" description="Angular velocity of the wheels about the axle (for a traction model)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="wheelset[3].sumY" valueReference="138" description="Sum of the lateral rail forces on the wheelset (the track-shifting force, opposite sign)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="wheelset[3].prudhomme_limit" valueReference="139" description="Prud&apos;homme&apos;s limit of the track-shifting force, 10 kN + P0/3 with P0 the static axle load" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="wheelset[3].prudhomme_margin" valueReference="140" description="Prud&apos;homme&apos;s limit minus |sumY|" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="wheelset[3].left.N" valueReference="141" description="Normal force of the rail on the wheel" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="wheelset[3].left.Y" valueReference="142" description="Lateral force of the rail on the wheel, track frame, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="wheelset[3].left.Q" valueReference="143" description="Vertical force of the rail on the wheel, track frame, positive upwards (wheel load)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="wheelset[3].left.Fx" valueReference="144" description="Longitudinal creep force of the rail on the wheel, positive forwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="wheelset[3].left.YQ" valueReference="145" description="Derailment quotient Y/Q, positive when the wheel pushes its rail outwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="wheelset[3].left.contact_angle" valueReference="146" description="Contact angle, positive when the normal force on the wheel points towards the track centre" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="wheelset[3].left.r" valueReference="147" description="Rolling radius at the contact point" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="wheelset[3].left.flange.N" valueReference="148" description="Normal force of a second (flange) contact point (zero with the constraint contact, which keeps one point per wheel)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="wheelset[3].left.points" valueReference="149" description="Number of contact points of the wheel within 0.1 mm of touching" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="wheelset[3].left.creepage.x" valueReference="150" description="Longitudinal creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="wheelset[3].left.creepage.y" valueReference="151" description="Lateral creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="wheelset[3].left.creepage.spin" valueReference="152" description="Spin creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="SpinCreepage" unit="1/m"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="wheelset[3].left.dQQ" valueReference="153" description="Wheel unloading (Q0 - Q)/Q0, Q0 the static wheel load" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="wheelset[3].left.nadal_limit" valueReference="154" description="Nadal&apos;s limit (tan d - mu)/(1 + mu tan d) at the current contact angle d" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="wheelset[3].left.YQ_2m" valueReference="155" description="Y/Q as its sliding mean over the last 2 m travelled (EN 14363)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="wheelset[3].right.N" valueReference="156" description="Normal force of the rail on the wheel" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="wheelset[3].right.Y" valueReference="157" description="Lateral force of the rail on the wheel, track frame, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="wheelset[3].right.Q" valueReference="158" description="Vertical force of the rail on the wheel, track frame, positive upwards (wheel load)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="wheelset[3].right.Fx" valueReference="159" description="Longitudinal creep force of the rail on the wheel, positive forwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="wheelset[3].right.YQ" valueReference="160" description="Derailment quotient Y/Q, positive when the wheel pushes its rail outwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="wheelset[3].right.contact_angle" valueReference="161" description="Contact angle, positive when the normal force on the wheel points towards the track centre" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="wheelset[3].right.r" valueReference="162" description="Rolling radius at the contact point" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="wheelset[3].right.flange.N" valueReference="163" description="Normal force of a second (flange) contact point (zero with the constraint contact, which keeps one point per wheel)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="wheelset[3].right.points" valueReference="164" description="Number of contact points of the wheel within 0.1 mm of touching" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="wheelset[3].right.creepage.x" valueReference="165" description="Longitudinal creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="wheelset[3].right.creepage.y" valueReference="166" description="Lateral creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="wheelset[3].right.creepage.spin" valueReference="167" description="Spin creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="SpinCreepage" unit="1/m"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="wheelset[3].right.dQQ" valueReference="168" description="Wheel unloading (Q0 - Q)/Q0, Q0 the static wheel load" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="wheelset[3].right.nadal_limit" valueReference="169" description="Nadal&apos;s limit (tan d - mu)/(1 + mu tan d) at the current contact angle d" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="wheelset[3].right.YQ_2m" valueReference="170" description="Y/Q as its sliding mean over the last 2 m travelled (EN 14363)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="wheelset[4].y" valueReference="171" description="Lateral displacement relative to the track centreline, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="wheelset[4].yaw" valueReference="172" description="Yaw angle relative to the track (the angle of attack)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="wheelset[4].roll" valueReference="173" description="Roll angle relative to the track plane, positive left side up" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="wheelset[4].omega" valueReference="174" description="Angular velocity of the wheels about the axle (for a traction model)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="wheelset[4].sumY" valueReference="175" description="Sum of the lateral rail forces on the wheelset (the track-shifting force, opposite sign)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="wheelset[4].prudhomme_limit" valueReference="176" description="Prud&apos;homme&apos;s limit of the track-shifting force, 10 kN + P0/3 with P0 the static axle load" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="wheelset[4].prudhomme_margin" valueReference="177" description="Prud&apos;homme&apos;s limit minus |sumY|" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="wheelset[4].left.N" valueReference="178" description="Normal force of the rail on the wheel" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="wheelset[4].left.Y" valueReference="179" description="Lateral force of the rail on the wheel, track frame, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="wheelset[4].left.Q" valueReference="180" description="Vertical force of the rail on the wheel, track frame, positive upwards (wheel load)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="wheelset[4].left.Fx" valueReference="181" description="Longitudinal creep force of the rail on the wheel, positive forwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="wheelset[4].left.YQ" valueReference="182" description="Derailment quotient Y/Q, positive when the wheel pushes its rail outwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="wheelset[4].left.contact_angle" valueReference="183" description="Contact angle, positive when the normal force on the wheel points towards the track centre" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="wheelset[4].left.r" valueReference="184" description="Rolling radius at the contact point" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="wheelset[4].left.flange.N" valueReference="185" description="Normal force of a second (flange) contact point (zero with the constraint contact, which keeps one point per wheel)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="wheelset[4].left.points" valueReference="186" description="Number of contact points of the wheel within 0.1 mm of touching" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="wheelset[4].left.creepage.x" valueReference="187" description="Longitudinal creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="wheelset[4].left.creepage.y" valueReference="188" description="Lateral creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="wheelset[4].left.creepage.spin" valueReference="189" description="Spin creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="SpinCreepage" unit="1/m"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="wheelset[4].left.dQQ" valueReference="190" description="Wheel unloading (Q0 - Q)/Q0, Q0 the static wheel load" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="wheelset[4].left.nadal_limit" valueReference="191" description="Nadal&apos;s limit (tan d - mu)/(1 + mu tan d) at the current contact angle d" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="wheelset[4].left.YQ_2m" valueReference="192" description="Y/Q as its sliding mean over the last 2 m travelled (EN 14363)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="wheelset[4].right.N" valueReference="193" description="Normal force of the rail on the wheel" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="wheelset[4].right.Y" valueReference="194" description="Lateral force of the rail on the wheel, track frame, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="wheelset[4].right.Q" valueReference="195" description="Vertical force of the rail on the wheel, track frame, positive upwards (wheel load)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="wheelset[4].right.Fx" valueReference="196" description="Longitudinal creep force of the rail on the wheel, positive forwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="wheelset[4].right.YQ" valueReference="197" description="Derailment quotient Y/Q, positive when the wheel pushes its rail outwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="wheelset[4].right.contact_angle" valueReference="198" description="Contact angle, positive when the normal force on the wheel points towards the track centre" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="wheelset[4].right.r" valueReference="199" description="Rolling radius at the contact point" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="wheelset[4].right.flange.N" valueReference="200" description="Normal force of a second (flange) contact point (zero with the constraint contact, which keeps one point per wheel)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="wheelset[4].right.points" valueReference="201" description="Number of contact points of the wheel within 0.1 mm of touching" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="wheelset[4].right.creepage.x" valueReference="202" description="Longitudinal creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="wheelset[4].right.creepage.y" valueReference="203" description="Lateral creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="wheelset[4].right.creepage.spin" valueReference="204" description="Spin creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="SpinCreepage" unit="1/m"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="wheelset[4].right.dQQ" valueReference="205" description="Wheel unloading (Q0 - Q)/Q0, Q0 the static wheel load" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="wheelset[4].right.nadal_limit" valueReference="206" description="Nadal&apos;s limit (tan d - mu)/(1 + mu tan d) at the current contact angle d" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="wheelset[4].right.YQ_2m" valueReference="207" description="Y/Q as its sliding mean over the last 2 m travelled (EN 14363)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="derailment.nadal_margin" valueReference="208" description="Smallest margin of any wheel to Nadal&apos;s limit at the flange angle, limit - Y/Q (negative: flange climb possible)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="derailment.YQ_2m" valueReference="209" description="Largest 2 m sliding mean of Y/Q of any wheel (EN 14363: at most 0.8 on curves of radius 250 m and more)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="derailment.prudhomme_margin" valueReference="210" description="Smallest margin of any wheelset to Prud&apos;homme&apos;s limit" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="bogie[1].acc_y" valueReference="211" description="Lateral acceleration of the bogie frame&apos;s centre of gravity in the track frame (the instability criterion)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="bogie[2].acc_y" valueReference="212" description="Lateral acceleration of the bogie frame&apos;s centre of gravity in the track frame (the instability criterion)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="joint[1].force" valueReference="213" description="Force in the vehicle file&apos;s joint (a traction rod), tension positive; formulation = augmented (zero where the vehicle has fewer joints)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="joint[2].force" valueReference="214" description="Force in the vehicle file&apos;s joint (a traction rod), tension positive; formulation = augmented (zero where the vehicle has fewer joints)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="joint[3].force" valueReference="215" description="Force in the vehicle file&apos;s joint (a traction rod), tension positive; formulation = augmented (zero where the vehicle has fewer joints)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="joint[4].force" valueReference="216" description="Force in the vehicle file&apos;s joint (a traction rod), tension positive; formulation = augmented (zero where the vehicle has fewer joints)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="carbody.acc_y.front" valueReference="217" description="Lateral acceleration of the carbody floor (over the front bogie, at the centre, over the rear bogie) in the track frame" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="carbody.acc_z.front" valueReference="218" description="Vertical acceleration of the carbody floor in the track frame" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="carbody.acc_y.centre" valueReference="219" description="Lateral acceleration of the carbody floor (over the front bogie, at the centre, over the rear bogie) in the track frame" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="carbody.acc_z.centre" valueReference="220" description="Vertical acceleration of the carbody floor in the track frame" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="carbody.acc_y.rear" valueReference="221" description="Lateral acceleration of the carbody floor (over the front bogie, at the centre, over the rear bogie) in the track frame" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="carbody.acc_z.rear" valueReference="222" description="Vertical acceleration of the carbody floor in the track frame" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="carbody.y" valueReference="223" description="Lateral displacement of the carbody&apos;s centre of gravity relative to the track" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="carbody.z" valueReference="224" description="Vertical displacement of the carbody&apos;s centre of gravity from its static position" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="carbody.roll" valueReference="225" description="Roll of the carbody relative to the track" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="carbody.pitch" valueReference="226" description="Pitch of the carbody relative to the track" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="carbody.yaw" valueReference="227" description="Yaw of the carbody relative to the track" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="pantograph.base_z" valueReference="228" description="Vertical displacement of the pantograph base on the roof from its static position, track frame (for the PantographCatenary FMU)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="pantograph.base_vz" valueReference="229" description="Vertical velocity of the pantograph base, track frame" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="vehicle.s" valueReference="230" description="Station of the vehicle&apos;s reference point along the track" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="vehicle.speed" valueReference="231" description="Forward speed of the vehicle" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="vehicle.position.x" valueReference="232" description="Global position of the carbody&apos;s centre of gravity (origin at s = 0, x along the initial track direction, z up)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="vehicle.position.y" valueReference="233" description="Global position of the carbody&apos;s centre of gravity (origin at s = 0, x along the initial track direction, z up)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="vehicle.position.z" valueReference="234" description="Global position of the carbody&apos;s centre of gravity (origin at s = 0, x along the initial track direction, z up)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="62" dependencies="" dependenciesKind=""/>
      <Unknown index="63" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="" dependenciesKind=""/>
      <Unknown index="65" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="" dependenciesKind=""/>
      <Unknown index="83" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="1 2 7 8 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="" dependenciesKind=""/>
      <Unknown index="98" dependencies="" dependenciesKind=""/>
      <Unknown index="99" dependencies="" dependenciesKind=""/>
      <Unknown index="100" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="101" dependencies="" dependenciesKind=""/>
      <Unknown index="102" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="110" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="111" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="112" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="113" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="114" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="116" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="" dependenciesKind=""/>
      <Unknown index="120" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="1 3 7 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="" dependenciesKind=""/>
      <Unknown index="135" dependencies="" dependenciesKind=""/>
      <Unknown index="136" dependencies="" dependenciesKind=""/>
      <Unknown index="137" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="" dependenciesKind=""/>
      <Unknown index="139" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="" dependenciesKind=""/>
      <Unknown index="157" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="163" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="164" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="166" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="167" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="169" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="170" dependencies="1 4 7 8 19 20 21 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="171" dependencies="" dependenciesKind=""/>
      <Unknown index="172" dependencies="" dependenciesKind=""/>
      <Unknown index="173" dependencies="" dependenciesKind=""/>
      <Unknown index="174" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies="" dependenciesKind=""/>
      <Unknown index="176" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="178" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="179" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="180" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="181" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="182" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="183" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="184" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="185" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="186" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="187" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="188" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="189" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="190" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="191" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="192" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="193" dependencies="" dependenciesKind=""/>
      <Unknown index="194" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="195" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="196" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="197" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="198" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="199" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="200" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="201" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="202" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="203" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="204" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="205" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="206" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="207" dependencies="1 5 7 8 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="208" dependencies="" dependenciesKind=""/>
      <Unknown index="209" dependencies="1 2 3 4 5 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="210" dependencies="" dependenciesKind=""/>
      <Unknown index="211" dependencies="1 2 3 4 5 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="213" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="217" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="218" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="219" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="220" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="221" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="222" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="223" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="224" dependencies="" dependenciesKind=""/>
      <Unknown index="225" dependencies="" dependenciesKind=""/>
      <Unknown index="226" dependencies="" dependenciesKind=""/>
      <Unknown index="227" dependencies="" dependenciesKind=""/>
      <Unknown index="228" dependencies="" dependenciesKind=""/>
      <Unknown index="229" dependencies="" dependenciesKind=""/>
      <Unknown index="230" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="231" dependencies="" dependenciesKind=""/>
      <Unknown index="232" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="233" dependencies="" dependenciesKind=""/>
      <Unknown index="234" dependencies="" dependenciesKind=""/>
      <Unknown index="235" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
