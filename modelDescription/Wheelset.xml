<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Wheelset" guid="{95e1f1cf-6f37-fb04-6dac-3699f11cabf1}" description="Single railway wheelset on track with a primary suspension to a frame running at the prescribed speed: hunting, stability and curving (conical wheels, knife-edge rails, Kalker creep)" author="railfmu" version="0.1.0" generationTool="railfmu 0.1.0" generationDateAndTime="2026-12-22T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Wheelset" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
      <DisplayUnit name="1/km" factor="1000"/>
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
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="kN.s/m" factor="0.001"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kN/mm" factor="1e-6"/>
      <DisplayUnit name="MN/m" factor="1e-6"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
      <DisplayUnit name="GPa" factor="1e-9"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad"/>
    </SimpleType>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s"/>
    </SimpleType>
    <SimpleType name="Mass">
      <Real quantity="Mass" unit="kg"/>
    </SimpleType>
    <SimpleType name="MomentOfInertia">
      <Real quantity="MomentOfInertia" unit="kg.m2"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N" displayUnit="kN"/>
    </SimpleType>
    <SimpleType name="Torque">
      <Real quantity="Torque" unit="N.m" displayUnit="kN.m"/>
    </SimpleType>
    <SimpleType name="TranslationalStiffness">
      <Real quantity="TranslationalStiffness" unit="N/m" displayUnit="kN/mm"/>
    </SimpleType>
    <SimpleType name="TranslationalDamping">
      <Real quantity="TranslationalDamping" unit="N.s/m" displayUnit="kN.s/m"/>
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
    <SimpleType name="Curvature">
      <Real quantity="Curvature" unit="1/m"/>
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
  <DefaultExperiment startTime="0" stopTime="10" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="speed" valueReference="0" description="Forward speed of the frame along the track" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" displayUnit="km/h" min="0" max="200" start="30"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="traction_torque" valueReference="1" description="Traction (positive) or braking torque on the axle" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" displayUnit="kN.m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="track.irregularity.lateral" valueReference="2" description="Lateral alignment of the track under the wheelset, positive to the left (added to that of track.irregularities)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="wheel.conicity" valueReference="3" description="Conicity γ of the wheel treads" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Ratio" unit="1" min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="wheel.radius" valueReference="4" description="Nominal rolling radius r0" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0.1" max="2" start="0.46"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="contact.semi_distance" valueReference="5" description="Lateral semi-distance e between the contact points" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0.3" max="1.5" start="0.75"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="wheelset.mass" valueReference="6" description="Wheelset mass" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" min="1" max="100000" start="1813"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="wheelset.Ixx" valueReference="7" description="Roll moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" unit="kg.m2" min="0.001" max="100000" start="1120"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="wheelset.Iyy" valueReference="8" description="Spin (axle) moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" unit="kg.m2" min="0.001" max="100000" start="112"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="wheelset.Izz" valueReference="9" description="Yaw moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" unit="kg.m2" min="0.001" max="100000" start="1120"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="wheelset.load" valueReference="10" description="Weight of the frame&apos;s share carried by the axle, without the wheelset (Manchester vehicle 1: a quarter carbody and half a bogie frame); in curves its gravity and centrifugal force act on the axle" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Force" unit="N" displayUnit="kN" min="0" max="1000000" start="91307"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="primary.kx" valueReference="11" description="Longitudinal primary stiffness per axlebox" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalStiffness" unit="N/m" displayUnit="kN/mm" min="0" max="10000000000" start="31391000"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="primary.ky" valueReference="12" description="Lateral primary stiffness per axlebox" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalStiffness" unit="N/m" displayUnit="kN/mm" min="0" max="10000000000" start="3884000"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="primary.cx" valueReference="13" description="Longitudinal primary damping per axlebox" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalDamping" unit="N.s/m" displayUnit="kN.s/m" min="0" max="100000000" start="15000"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="primary.cy" valueReference="14" description="Lateral primary damping per axlebox" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalDamping" unit="N.s/m" displayUnit="kN.s/m" min="0" max="100000000" start="2000"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="primary.semi_spacing" valueReference="15" description="Lateral semi-spacing b of the axleboxes" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="creep.scale" valueReference="16" description="Factor on Kalker&apos;s creep coefficients" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Ratio" unit="1" min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="creep.saturation" valueReference="17" description="Saturate the creep forces at the friction limit (Shen-Hedrick-Elkins)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="material.E" valueReference="18" description="Young&apos;s modulus of wheel and rail steel" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa" min="1000000000" max="1000000000000" start="210000000000"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="material.nu" valueReference="19" description="Poisson&apos;s ratio of wheel and rail steel" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Ratio" unit="1" min="0" max="0.5" start="0.28"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="friction.mu" valueReference="20" description="Coefficient of friction" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Ratio" unit="1" min="0" max="2" start="0.36"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="rail.head_radius" valueReference="21" description="Transverse radius of the rail head at the contact (for the Hertz ellipse)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0.01" max="10" start="0.3"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="track.radius" valueReference="22" description="Curve radius, positive for a left-hand curve; 0 is tangent track" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="track.superelevation" valueReference="23" description="Height of the right rail over the left rail" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.3" max="0.3" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="init.y" valueReference="24" description="Initial lateral displacement" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.05" max="0.05" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="init.yaw" valueReference="25" description="Initial yaw angle" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" unit="rad" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="limit.y" valueReference="26" description="Lateral displacement beyond which the model ends the step with fmi2Discard (flange climb in reality)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0.0001" max="0.1" start="0.02"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="solver.max_step" valueReference="27" description="Largest internal integration step" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" unit="s" min="1e-6" max="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="contact.a" valueReference="28" description="Hertz semi-axis along the rolling direction at the static wheel load" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="contact.b" valueReference="29" description="Hertz semi-axis across the rolling direction at the static wheel load" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="creep.f11" valueReference="30" description="Kalker longitudinal creep coefficient f11 = G a b C11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="CreepCoefficient" unit="N" displayUnit="MN"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="creep.f22" valueReference="31" description="Kalker lateral creep coefficient f22 = G a b C22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="CreepCoefficient" unit="N" displayUnit="MN"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="creep.f23" valueReference="32" description="Kalker lateral/spin creep coefficient f23 = G (ab)^1.5 C23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="CreepMomentCoefficient" unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="track.balance_speed" valueReference="33" description="Balance speed sqrt(g R h / G) of the track at the wheelset, G = 2e (0 on tangent track or against the cant)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="wheelset[1].y" valueReference="34" description="Lateral displacement relative to the track centreline, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="wheelset[1].yaw" valueReference="35" description="Yaw angle relative to the track" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="wheelset[1].vy" valueReference="36" description="Lateral velocity" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="wheelset[1].yaw_rate" valueReference="37" description="Yaw rate relative to the track" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="wheelset[1].roll" valueReference="38" description="Roll angle relative to the track plane, positive left side up" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="wheelset[1].omega" valueReference="39" description="Angular velocity of the wheels about the axle" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="wheelset[1].left.N" valueReference="40" description="Normal force of the rail on the wheel" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="wheelset[1].left.Y" valueReference="41" description="Lateral force of the rail on the wheel, track frame, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="wheelset[1].left.Q" valueReference="42" description="Vertical force of the rail on the wheel, track frame, positive upwards (wheel load)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="wheelset[1].left.Fx" valueReference="43" description="Longitudinal creep force of the rail on the wheel, positive forwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="wheelset[1].left.YQ" valueReference="44" description="Derailment quotient Y/Q, positive when the wheel pushes its rail outwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="wheelset[1].left.r" valueReference="45" description="Rolling radius at the contact point" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="wheelset[1].left.creepage.x" valueReference="46" description="Longitudinal creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="wheelset[1].left.creepage.y" valueReference="47" description="Lateral creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="wheelset[1].left.creepage.spin" valueReference="48" description="Spin creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="SpinCreepage" unit="1/m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="wheelset[1].right.N" valueReference="49" description="Normal force of the rail on the wheel" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="wheelset[1].right.Y" valueReference="50" description="Lateral force of the rail on the wheel, track frame, positive to the left" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="wheelset[1].right.Q" valueReference="51" description="Vertical force of the rail on the wheel, track frame, positive upwards (wheel load)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="wheelset[1].right.Fx" valueReference="52" description="Longitudinal creep force of the rail on the wheel, positive forwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="wheelset[1].right.YQ" valueReference="53" description="Derailment quotient Y/Q, positive when the wheel pushes its rail outwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="wheelset[1].right.r" valueReference="54" description="Rolling radius at the contact point" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="wheelset[1].right.creepage.x" valueReference="55" description="Longitudinal creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="wheelset[1].right.creepage.y" valueReference="56" description="Lateral creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="wheelset[1].right.creepage.spin" valueReference="57" description="Spin creepage" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="SpinCreepage" unit="1/m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="wheelset[1].sumY" valueReference="58" description="Sum of the lateral rail forces on the wheelset (opposite of the track-shifting force)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="wheelset[1].traction_force" valueReference="59" description="Sum of the longitudinal creep forces: the tractive effort passed to the frame" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="distance" valueReference="60" description="Distance travelled along the track" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="track.cant_deficiency" valueReference="61" description="Cant deficiency G V^2/(g R) - h in the direction of the curve (negative: cant excess), G = 2e" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="track.file" valueReference="62" description="Track layout file (CSV s,curvature,superelevation,grade, or the same as JSON when named *.json): an absolute path or a file in the FMU&apos;s resources (tangent.csv, curve_R1200.csv, s_curve.csv); when set, track.radius and track.superelevation are ignored" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="track.s" valueReference="63" description="Station (arc length) of the wheelset along the track" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="track.curvature" valueReference="64" description="Track curvature at the wheelset, positive for a left-hand curve" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Curvature" unit="1/m"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="track.local_superelevation" valueReference="65" description="Superelevation at the wheelset (right rail over left), from track.file or the uniform curve" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="track.grade" valueReference="66" description="Grade at the wheelset (rise over run)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="wheelset[1].position.x" valueReference="67" description="Global position of the wheelset centre (origin at s = 0, x along the initial track direction, z up)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="wheelset[1].position.y" valueReference="68" description="Global position of the wheelset centre (origin at s = 0, x along the initial track direction, z up)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="wheelset[1].position.z" valueReference="69" description="Global position of the wheelset centre (origin at s = 0, x along the initial track direction, z up)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="track.irregularities" valueReference="70" description="Track irregularities: a CSV file s,alignment,vertical,cross_level,gauge (absolute or in the resources), or a spectrum FRA1..FRA6, ERRI-low, ERRI-high with options :seed=N:lmin=L:lmax=L:runin=L [m] (a synthetic record fades in over runin, default 50 m, from the leading wheelset&apos;s start); alignment and cross level act on this model, and the input track.irregularity.lateral adds to the alignment" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="wheel.profile" valueReference="71" description="Wheel profile: &apos;conical&apos; (cones of wheel.conicity on knife-edge rails, closed form), a built-in profile (S1002, conical:&lt;gamma&gt;) or a profile file (SIMPACK .prw, MiniProf .whl, two-column y,z in mm), absolute or in the FMU&apos;s resources" causality="parameter" variability="fixed" initial="exact">
      <String start="conical"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="rail.profile" valueReference="72" description="Rail profile for real wheel profiles: a built-in profile (UIC60 alias 60E1) or a profile file (SIMPACK .prr, MiniProf .ban, two-column y,z in mm)" causality="parameter" variability="fixed" initial="exact">
      <String start="UIC60"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="rail.inclination" valueReference="73" description="Rail inclination towards the track centre, as a slope (0.025 = 1:40, 0.05 = 1:20)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Ratio" unit="1" min="-0.1" max="0.1" start="0.025"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="track.gauge" valueReference="74" description="Track gauge, measured 14 mm below the top of the rails" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0.5" max="2" start="1.435"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="wheelset.flange_back" valueReference="75" description="Distance between the flange backs of the wheelset (the tread datum lies 70 mm outside each)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0.5" max="2" start="1.36"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="contact.formulation" valueReference="76" description="Contact formulation for real profiles: CCF (constraint: contact table over y, no separation), ECF (elastic: Hertz penetration of every contact point, separation allowed; contact table over y and roll, online search beyond it) or ECF-online (elastic, always the online search)" causality="parameter" variability="fixed" initial="exact">
      <String start="CCF"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="creep.law" valueReference="77" description="Creep force law: linear (Kalker), she (Shen-Hedrick-Elkins), polach, fastsim; creep.saturation = false forces linear" causality="parameter" variability="fixed" initial="exact">
      <String start="she"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="wheelset[1].left.contact_angle" valueReference="78" description="Contact angle of the main contact point in the track&apos;s cross-section, positive when the normal force on the wheel points towards the track centre" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="wheelset[1].left.penetration" valueReference="79" description="Normal penetration of the main contact point (ECF), or the Hertz approach under its load (CCF)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="wheelset[1].left.a" valueReference="80" description="Contact ellipse semi-axis along the rolling direction (main point)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="wheelset[1].left.b" valueReference="81" description="Contact ellipse semi-axis across the rolling direction (main point)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="wheelset[1].left.points" valueReference="82" description="Number of contact points of the wheel" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="wheelset[1].left.flange.N" valueReference="83" description="Normal force on a second (flange) contact point, when there is one (ECF)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="wheelset[1].right.contact_angle" valueReference="84" description="Contact angle of the main contact point in the track&apos;s cross-section, positive when the normal force on the wheel points towards the track centre" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="wheelset[1].right.penetration" valueReference="85" description="Normal penetration of the main contact point (ECF), or the Hertz approach under its load (CCF)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="wheelset[1].right.a" valueReference="86" description="Contact ellipse semi-axis along the rolling direction (main point)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="wheelset[1].right.b" valueReference="87" description="Contact ellipse semi-axis across the rolling direction (main point)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="wheelset[1].right.points" valueReference="88" description="Number of contact points of the wheel" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="wheelset[1].right.flange.N" valueReference="89" description="Normal force on a second (flange) contact point, when there is one (ECF)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="limit.lift_time" valueReference="90" description="ECF: a wheel without contact for longer than this ends the step with fmi2Discard (derailment)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" unit="s" min="0.0001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="solver.method" valueReference="91" description="Implicit integrator: TR-BDF2 (two stages per step, L-stable) or BDF2 (variable-step, one implicit stage per step)" causality="parameter" variability="fixed" initial="exact">
      <String start="TR-BDF2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="" dependenciesKind=""/>
      <Unknown index="36" dependencies="" dependenciesKind=""/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
      <Unknown index="39" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="42" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="43" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="44" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="45" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="46" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="47" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="48" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="49" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="50" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="51" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="52" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="53" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="54" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="55" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="56" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="57" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="58" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="59" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="60" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="62" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="64" dependencies="" dependenciesKind=""/>
      <Unknown index="65" dependencies="" dependenciesKind=""/>
      <Unknown index="66" dependencies="" dependenciesKind=""/>
      <Unknown index="67" dependencies="" dependenciesKind=""/>
      <Unknown index="68" dependencies="" dependenciesKind=""/>
      <Unknown index="69" dependencies="" dependenciesKind=""/>
      <Unknown index="70" dependencies="" dependenciesKind=""/>
      <Unknown index="79" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="80" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="81" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="82" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="83" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="84" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="85" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="86" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="87" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="88" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="89" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="90" dependencies="1 3" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35" dependencies="25" dependenciesKind="dependent"/>
      <Unknown index="36" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
      <Unknown index="39"/>
      <Unknown index="40" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="62" dependencies="1 6 23 24 63" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
